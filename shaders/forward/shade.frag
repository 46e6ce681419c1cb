#version 450 core
// forward: the pinhole render, shaded (opaque surfaces, then translucent ones far to near).
// With FOCUS_OUTPUT (opaque surfaces only) a second target takes what is in focus: radiance
// and 1 where the surface's CoC is under u_focusCocPx, 0 elsewhere, so a multisampled render
// resolves to each pixel's in-focus colour × coverage and that coverage.
#include "include/scene.glsl"

in vec3 v_worldPosition;
in vec3 v_normal;
in vec2 v_uv;
in vec4 v_tangent;

uniform float u_ambient;

#ifdef FOCUS_OUTPUT
#include "include/lens.glsl"
in float v_viewDepth;
uniform float u_focusCocPx;
layout(location = 0) out vec4 o_color;
layout(location = 1) out vec4 o_focus;
#else
// Blended as dst · transmittance + radiance (dual-source: GL_ONE, GL_SRC1_COLOR), so a
// translucent surface drawn after what is behind it lets that through; opaque ones replace it.
layout(location = 0, index = 0) out vec4 o_color;
layout(location = 0, index = 1) out vec4 o_transmittance;
#endif

void main() {
  vec4 base = baseColorAt(v_uv);
  if (!alphaKeeps(base.a)) discard;
  vec3 n = shadingNormal(v_normal, v_tangent, v_uv, gl_FrontFacing);
  Shaded s = shadeMaterial(v_worldPosition, n, base, v_uv, u_ambient);
  o_color = vec4(s.radiance, 1.0);
#ifdef FOCUS_OUTPUT
  o_focus = abs(signedCoc(v_viewDepth)) < u_focusCocPx ? vec4(s.radiance, 1.0) : vec4(0.0);
#else
  o_transmittance = vec4(s.transmittance, 0.0);
#endif
}
