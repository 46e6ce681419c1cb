#version 450 core
// The environment at infinity behind a pinhole render; with FOCUS_OUTPUT also into the
// in-focus target where the sky is in focus (shaders/forward/shade.frag).
#include "include/environment.glsl"

in vec2 v_ndc;

uniform float u_exposure;
layout(binding = 0) uniform sampler2D u_environment;

layout(location = 0) out vec4 o_color;
#ifdef FOCUS_OUTPUT
uniform bool u_skyInFocus;
layout(location = 1) out vec4 o_focus;
#endif

void main() {
  o_color = vec4(environmentAt(u_environment, v_ndc) * u_exposure, 1.0);
#ifdef FOCUS_OUTPUT
  o_focus = u_skyInFocus ? o_color : vec4(0.0);
#endif
}
