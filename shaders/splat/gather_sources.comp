#version 450 core
// splat (pyramid): each splat too wide for level 0 adds itself into its block's cell at the
// level its CoC picks: weight, colour × weight, and position and |CoC| × weight, the moments
// one merged sprite keeps. Float atomics (GL_NV_shader_atomic_float: Mesa and NVIDIA), as
// points blended into a float target cost llvmpipe ~0.6 µs each. With KEEP_APART a source
// brighter than u_mergeContrast times its block's mean luminance (block_stats.comp's sums) is
// listed to be drawn on its own: merged, a highlight would lose its position, shape and rim to
// its dim neighbours.
#extension GL_NV_shader_atomic_float : require
#include "include/splat_list.glsl"
#include "splat/pyramid.glsl"
#include "splat/flat_background.glsl"
#include "splat/coarse_source.glsl"

layout(local_size_x = 64) in;

layout(std430, binding = 2) buffer Cells { float cells[]; };  // at cellOffset
uniform uint u_splatCount;
uniform float u_mergeContrast;
const float kPlacingFloor = 1e-3;  // a luminance that counts as dark

bool keptApart(CoarseSource c) {
  uint at = cellIndex(c.texel) * 2u;
  return luminance(c.colorWeight.rgb) * blockStats[at] > u_mergeContrast * blockStats[at + 1u];
}

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= u_splatCount) return;
  CoarseSource c;
  if (!coarseSource(splats[i], c)) return;
#ifdef KEEP_APART
  if (keptApart(c)) {
    unmerged[atomicAdd(unmergedCount, 1u)] = i;  // room for every splat of the list
    return;
  }
#endif
  float w = c.colorWeight.a;
  // The sprite stands where the block's light is (its first moment: a light pixel beside a dark
  // one moves no rim), not where its weight is, as wide as the light's CoC and spread as far as
  // the light is (its second moments); a dark block by its weight.
  float placing = w * (luminance(c.colorWeight.rgb) + kPlacingFloor);
  vec2 center = vec2(c.pixel) + 0.5;
  uint at = cellOffset(c.texel);
  atomicAdd(cells[at + 0u], c.colorWeight.r * w);
  atomicAdd(cells[at + 1u], c.colorWeight.g * w);
  atomicAdd(cells[at + 2u], c.colorWeight.b * w);
  atomicAdd(cells[at + 3u], w);
  atomicAdd(cells[at + 4u], center.x * placing);
  atomicAdd(cells[at + 5u], center.y * placing);
  atomicAdd(cells[at + 6u], c.absCoc * placing);
  atomicAdd(cells[at + 7u], placing);
  atomicAdd(cells[at + 8u], center.x * center.x * placing);
  atomicAdd(cells[at + 9u], center.y * center.y * placing);
}
