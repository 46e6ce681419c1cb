#version 450 core
// splat (pyramid): how many coarse splats of kind u_sourceKind each contrast would keep apart. A
// splat brighter than u_mergeContrast times its block's mean luminance counts in the bucket of
// how far past it (quarter octaves, the last one open), so apart_threshold.comp can raise the
// contrast until those kept apart fit the budget; the splat's bucket is kept for the gather.
#include "include/splat_list.glsl"
#include "include/splat_dispatch.glsl"
#include "splat/pyramid.glsl"
#include "splat/flat_background.glsl"
#include "splat/coarse_source.glsl"
#include "splat/coarse_dispatch.glsl"

uniform float u_mergeContrast;

void main() {
  uint i;
  if (!coarseSplat(i)) return;
  CoarseSource c;
  if (!coarseSource(splats[i], c) || c.kind != u_sourceKind) return;
  float past = contrastPast(c, u_mergeContrast);
  if (past <= 1.0) return;
  int bucket = contrastBucket(past);
  atomicAdd(apartHistogram[bucket], 1u);
  setApartBucket(i, bucket);
}
