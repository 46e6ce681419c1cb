#version 450 core
// forward: the pinhole render, shaded.
#include "include/scene.glsl"

in vec3 v_worldPosition;
in vec3 v_normal;
in vec2 v_uv;
in vec4 v_tangent;

uniform float u_ambient;

layout(location = 0) out vec4 o_color;

void main() {
  vec4 base = baseColorAt(v_uv);
  if (!alphaKeeps(base.a)) discard;
  vec3 n = shadingNormal(v_normal, v_tangent, v_uv, gl_FrontFacing);
  o_color = vec4(shadeSurface(v_worldPosition, n, base, v_uv, u_ambient), 1.0);
}
