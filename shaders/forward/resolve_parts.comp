#version 450 core
// forward (part_coc_px): each pixel's samples parted in two by their CoC, as an A-buffer parts
// an edge pixel. Where the samples' CoCs span at least u_partCocPx, those under the span's
// middle are the pixel's near part, the others its far part: `near_part` takes the near part's
// colour × coverage and its coverage, `part_cocs` the mean signed CoC of each part (the CoC is
// linear in 1/z, so that is the CoC of the part's mean inverse depth), `near_shape` and `far_shape` where in the
// pixel each part lies: the mean of its samples' positions (pixels from the pixel's centre) and
// the sides of the box of the same variance (a part of n of the N samples, each standing for
// 1/N of the pixel: 12·variance + 1/N per axis; a whole pixel's is one). Elsewhere the coverage is
// zero: nothing to part. `parted` counts the pixels parted (what ppll_sort may add to its splat
// list: one splat a parted pixel). A pixel's samples are its supersample block's (u_supersample² texels of
// the supersampled render) × u_samples multisamples each.
#include "include/lens.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
#ifdef MULTISAMPLED
layout(binding = 0) uniform sampler2DMS u_color;
layout(binding = 1) uniform sampler2DMS u_depth;
#else
layout(binding = 0) uniform sampler2D u_color;
layout(binding = 1) uniform sampler2D u_depth;
#endif
layout(binding = 0, rgba16f) uniform writeonly image2D u_nearPart;
layout(binding = 1, rg32f) uniform writeonly image2D u_partCocs;
layout(binding = 2, rgba16f) uniform writeonly image2D u_nearShape;  // mean position, box sides
layout(binding = 3, rgba16f) uniform writeonly image2D u_farShape;
uniform ivec4 u_box;  // output pixels: lo x, y, hi x, y (hi excluded)
uniform int u_samples;
uniform int u_supersample;
uniform ivec2 u_sampleOrigin;  // the supersampled texel the tile bound starts at
uniform vec2 u_windowToDepth;  // a, b of the reversed-Z depth: z = b / (window + a)
uniform float u_partCocPx;
uniform vec2 u_samplePositions[16];  // each multisample's, in its texel ([0, 1]²)
layout(std430, binding = 0) buffer Parted { uint parted; };

// Pixels of this work group parted: one atomic a group on the count, not one a pixel.
shared uint groupParted;

// Where sample s of supersample texel (x, y) lies in its pixel, pixels from the centre.
vec2 positionOf(int x, int y, int s) {
  return (vec2(x, y) + u_samplePositions[s]) / float(u_supersample) - 0.5;
}

// The mean position and the box sides of a part's `count` samples of `total`, from the sums of
// their positions and squares.
vec4 shapeOf(vec2 sum, vec2 squares, int count, int total) {
  vec2 mean = sum / float(count);
  vec2 variance = max(squares / float(count) - mean * mean, vec2(0.0));
  return vec4(mean, sqrt(1.0 + 12.0 * variance + 1.0 / float(total)));
}

// A supersampled texel's sample, in the tile bound.
vec4 colorAt(ivec2 texel, int s) {
#ifdef MULTISAMPLED
  return texelFetch(u_color, texel - u_sampleOrigin, s);
#else
  return texelFetch(u_color, texel - u_sampleOrigin, 0);
#endif
}

float cocAt(ivec2 texel, int s) {
#ifdef MULTISAMPLED
  float window = texelFetch(u_depth, texel - u_sampleOrigin, s).r;
#else
  float window = texelFetch(u_depth, texel - u_sampleOrigin, 0).r;
#endif
  // Window depth 0 is the far plane's, where the sky is drawn: the sky at infinity.
  return signedCoc(window > 0.0 ? u_windowToDepth.y / (window + u_windowToDepth.x) : kSkyDepth);
}

bool resolve(ivec2 p);

void main() {
  if (gl_LocalInvocationIndex == 0u) groupParted = 0u;
  barrier();
  ivec2 p = u_box.xy + ivec2(gl_GlobalInvocationID.xy);
  if (all(lessThan(p, u_box.zw)) && resolve(p)) atomicAdd(groupParted, 1u);
  barrier();
  if (gl_LocalInvocationIndex == 0u && groupParted > 0u) atomicAdd(parted, groupParted);
}

// Parts pixel p's samples; false where they are not parted.
bool resolve(ivec2 p) {
  // Most pixels are not parted: their depths are read once, the parted pixels' twice (an
  // array of the samples' CoCs instead measured slower on llvmpipe).
  float least = 1e30, largest = -1e30;
  for (int y = 0; y < u_supersample; ++y)
    for (int x = 0; x < u_supersample; ++x)
      for (int s = 0; s < u_samples; ++s) {
        float coc = cocAt(p * u_supersample + ivec2(x, y), s);
        least = min(least, coc);
        largest = max(largest, coc);
      }
  if (largest - least < u_partCocPx) {
    imageStore(u_nearPart, p, vec4(0.0));
    imageStore(u_partCocs, p, vec4(0.0));
    imageStore(u_nearShape, p, vec4(0.0));
    imageStore(u_farShape, p, vec4(0.0));
    return false;
  }
  float middle = 0.5 * (least + largest);
  vec3 nearColor = vec3(0.0);
  vec2 cocSum = vec2(0.0);
  vec2 positions[2] = vec2[2](vec2(0.0), vec2(0.0)), squares[2] = positions;
  int nearCount = 0, n = 0;
  for (int y = 0; y < u_supersample; ++y)
    for (int x = 0; x < u_supersample; ++x)
      for (int s = 0; s < u_samples; ++s, ++n) {
        ivec2 texel = p * u_supersample + ivec2(x, y);
        float coc = cocAt(texel, s);
        int part = coc < middle ? 0 : 1;
        vec2 at = positionOf(x, y, s);
        positions[part] += at;
        squares[part] += at * at;
        if (part == 0) {
          nearColor += colorAt(texel, s).rgb;
          cocSum.x += coc;
          ++nearCount;
        } else {
          cocSum.y += coc;
        }
      }
  imageStore(u_nearPart, p, vec4(nearColor, float(nearCount)) / float(n));
  imageStore(u_partCocs, p, vec4(cocSum / vec2(nearCount, n - nearCount), 0.0, 0.0));
  imageStore(u_nearShape, p, shapeOf(positions[0], squares[0], nearCount, n));
  imageStore(u_farShape, p, shapeOf(positions[1], squares[1], n - nearCount, n));
  return true;
}
