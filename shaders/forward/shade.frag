#version 450 core
// forward: the pinhole render, shaded (opaque surfaces, then translucent ones far to near).
#include "include/scene.glsl"
#include "include/edges_only.glsl"

in vec3 v_worldPosition;
in vec3 v_normal;
in vec2 v_uv;
in vec4 v_tangent;

uniform float u_ambient;

// Blended as dst · transmittance + radiance (dual-source: GL_ONE, GL_SRC1_COLOR), so a
// translucent surface drawn after what is behind it lets that through; opaque ones replace it.
layout(location = 0, index = 0) out vec4 o_color;
layout(location = 0, index = 1) out vec4 o_transmittance;

void main() {
#ifdef EDGES_ONLY
  if (outsideEdges()) discard;
#endif
  vec4 base = baseColorAt(v_uv);
  if (!alphaKeeps(base.a)) discard;
  vec3 n = shadingNormal(v_normal, v_tangent, v_uv, gl_FrontFacing);
  Shaded s = shadeMaterial(v_worldPosition, n, base, v_uv, u_ambient);
  o_color = vec4(s.radiance, 1.0);
  o_transmittance = vec4(s.transmittance, 0.0);
}
