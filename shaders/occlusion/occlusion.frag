#version 450 core
// occlusion: the occlusion factor Phi of eq. (1). 1 beyond the near limit and where the CoC is
// under the threshold; else the fraction of the CoC-sized square around the pixel whose depth
// lies within eps·z of the pixel's, over the samples the square really has inside the image.
#include "include/lens.glsl"

layout(binding = 0) uniform sampler2D u_linearDepth;
uniform float u_thresholdPx;
uniform float u_epsilon;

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
  float same = 0.0;
  for (int y = lo.y; y <= hi.y; ++y)
    for (int x = lo.x; x <= hi.x; ++x)
      same += abs(texelFetch(u_linearDepth, ivec2(x, y), 0).r - z) < u_epsilon * z ? 1.0 : 0.0;
  o_occlusion = same / float((hi.x - lo.x + 1) * (hi.y - lo.y + 1));
}
