#version 450 core
// occlusion: the occlusion factor Phi of eq. (1). 1 beyond the near limit and where the CoC is
// under the threshold; else the fraction of the CoC-sized square around the pixel whose depth
// lies within eps·z of the pixel's, over the samples the square really has inside the image.
// A square wider than u_taps pixels is counted on u_taps × u_taps stratum centres, so the cost
// stops growing with the CoC (u_taps 0: every pixel, the thesis' exact count).
#include "include/lens.glsl"

layout(binding = 0) uniform sampler2D u_linearDepth;
uniform float u_thresholdPx;
uniform float u_epsilon;
uniform int u_taps;

layout(location = 0) out float o_occlusion;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(u_linearDepth, 0);
  float z = texelFetch(u_linearDepth, p, 0).r;
  float coc = abs(signedCoc(z));
  if (z > u_lensNearLimit || coc < u_thresholdPx) {
    o_occlusion = 1.0;
    return;
  }
  int r = int(round(coc * 0.5));
  ivec2 lo = max(p - r, ivec2(0));
  ivec2 hi = min(p + r, size - 1);
  ivec2 extent = hi - lo + 1;
  // Per axis: every pixel, or u_taps strata of the window with a tap at each one's centre.
  ivec2 taps = u_taps > 0 ? min(extent, ivec2(u_taps)) : extent;
  vec2 stride = vec2(extent) / vec2(taps);
  float same = 0.0;
  for (int j = 0; j < taps.y; ++j)
    for (int i = 0; i < taps.x; ++i) {
      ivec2 q = lo + ivec2((vec2(i, j) + 0.5) * stride);
      same += abs(texelFetch(u_linearDepth, q, 0).r - z) < u_epsilon * z ? 1.0 : 0.0;
    }
  o_occlusion = same / float(taps.x * taps.y);
}
