#version 450 core
// normalize: C / alpha (eq. 7) behind and in the focus plane, where no splat reached the
// background, never NaN; then the near field over it: its own C / alpha, with its summed
// weight as coverage (each splat's weights sum to one, so a foreground that covers a pixel
// wholly brings weight one there). Where nothing behind a partly covering near field arrived
// (no hidden node there: under the occlusion threshold), the near field fills the pixel, as
// one normalization of both would.
layout(binding = 0) uniform sampler2D u_accum;
layout(binding = 1) uniform sampler2D u_nearAccum;
uniform vec3 u_background;
uniform float u_minAlpha;
layout(location = 0) out vec4 o_color;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 c = texelFetch(u_accum, p, 0);
  vec3 color = c.a > u_minAlpha ? c.rgb / c.a : u_background;
  vec4 near = texelFetch(u_nearAccum, p, 0);
  if (near.a > u_minAlpha) {
    float coverage = min(near.a, 1.0);
    float behind = c.a > u_minAlpha ? 1.0 - coverage : 0.0;  // the share left to what is behind
    color = mix(near.rgb / near.a, color, behind);
  }
  o_color = vec4(color, 1.0);
}
