#version 450 core
// splat (pyramid): each splat of kind u_sourceKind too wide for level 0 adds itself into its
// block's cell at the level its CoC picks: weight, colour × weight, and its position's first and second moments
// and |CoC| by its light (main's comment), what one merged sprite keeps. Float atomics (GL_NV_shader_atomic_float: Mesa and NVIDIA), as
// points blended into a float target cost llvmpipe ~0.6 µs each. With KEEP_APART a source
// brighter than u_mergeContrast times its block's mean luminance (apart_histogram.comp's bucket
// of it) is listed to be drawn on its own, the brightest first as far as the budget goes: merged, a
// highlight would lose its position, shape and rim to its dim neighbours.
#extension GL_NV_shader_atomic_float : require
#include "include/splat_list.glsl"
#include "include/splat_dispatch.glsl"
#include "splat/pyramid.glsl"
#include "splat/flat_background.glsl"
#include "splat/coarse_source.glsl"
#include "splat/coarse_dispatch.glsl"

layout(std430, binding = 2) buffer Cells { float cells[]; };  // at cellOffset
const float kPlacingFloor = 1e-3;  // a luminance that counts as dark

// Past the contrast, and in a bucket the budget keeps (apart_threshold.comp).
bool keptApart(uint splat) {
  int bucket = apartBucket(splat);
  return bucket >= 0 && bucket >= apartFrom;
}

void main() {
  uint i;
  if (!coarseSplat(i)) return;
  CoarseSource c;
  if (!coarseSource(splats[i], c) || c.kind != u_sourceKind) return;
#ifdef KEEP_APART
  if (keptApart(i)) {
    unmerged[atomicAdd(unmergedCount, 1u)] = i;  // room for the budget (apart_threshold.comp)
    return;
  }
#endif
  float w = c.colorWeight.a;
  // The sprite stands where the block's light is (its first moment: a light pixel beside a dark
  // one moves no rim), not where its weight is, and spreads as far as the light does (its
  // second moments); a dark block by its weight. Drawn on the image, where its rim is seen as
  // it is, it is as wide as its light's CoC (the sky beside a light widened it); on a coarser
  // level as its weight's, as a highlight's CoC stood for a whole block there.
  float placing = w * (luminance(c.colorWeight.rgb) + kPlacingFloor);
  float sizing = drawLevel(c.level) == 0 ? placing : w;
  // From the block's corner: the squares' sums keep their precision (x² of a pixel 4000 px in
  // would leave a block's variance of a quarter to rounding).
  vec2 center = vec2(c.pixel - ((c.pixel >> c.level) << c.level)) + 0.5;
  uint at = cellOffset(c.level, c.cell);
  atomicAdd(cells[at + 0u], c.colorWeight.r * w);
  atomicAdd(cells[at + 1u], c.colorWeight.g * w);
  atomicAdd(cells[at + 2u], c.colorWeight.b * w);
  atomicAdd(cells[at + 3u], w);
  atomicAdd(cells[at + 4u], center.x * placing);
  atomicAdd(cells[at + 5u], center.y * placing);
  atomicAdd(cells[at + 6u], c.absCoc * sizing);
  atomicAdd(cells[at + 7u], placing);
  atomicAdd(cells[at + 8u], center.x * center.x * placing);
  atomicAdd(cells[at + 9u], center.y * center.y * placing);
}
