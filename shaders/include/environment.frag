#version 450 core
// The environment at infinity behind a pinhole render.
#include "include/environment.glsl"
#include "include/edges_only.glsl"

in vec2 v_ndc;

uniform float u_exposure;
layout(binding = 0) uniform sampler2D u_environment;

layout(location = 0) out vec4 o_color;

void main() {
#ifdef EDGES_ONLY
  if (outsideEdges()) discard;
#endif
  o_color = vec4(environmentAt(u_environment, v_ndc) * u_exposure, 1.0);
}
