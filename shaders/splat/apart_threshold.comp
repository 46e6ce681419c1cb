#version 450 core
// splat (pyramid): the lowest contrast, of u_mergeContrast and the buckets past it, whose
// splats kept apart number no more than u_apartBudget (apart_histogram.comp's counts): the
// brightest highlights are kept apart first, and the kept-apart sprites cost at most the budget
// times unmerged_px² fragments however many sources would qualify.
#include "include/splat_list.glsl"
#include "splat/pyramid.glsl"
#include "splat/flat_background.glsl"
#include "splat/coarse_source.glsl"

layout(local_size_x = 1) in;
uniform uint u_apartBudget;

void main() {
  uint kept = 0u;
  int lowest = kContrastBuckets;  // none past the last one: nothing kept apart
  for (int b = kContrastBuckets - 1; b >= 0; --b) {
    kept += apartHistogram[b];
    if (kept > u_apartBudget) break;
    lowest = b;
  }
  apartFrom = lowest;
}
