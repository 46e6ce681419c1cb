#version 450 core
// normalize: C / alpha (eq. 7); where no splat reached, the background, never NaN.
layout(binding = 0) uniform sampler2D u_accum;
uniform vec3 u_background;
uniform float u_minAlpha;
layout(location = 0) out vec4 o_color;

void main() {
  vec4 c = texelFetch(u_accum, ivec2(gl_FragCoord.xy), 0);
  o_color = c.a > u_minAlpha ? vec4(c.rgb / c.a, 1.0) : vec4(u_background, 1.0);
}
