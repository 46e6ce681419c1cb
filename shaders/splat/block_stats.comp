#version 450 core
// splat (pyramid): each coarse splat of kind u_sourceKind adds its weight and luminance × weight
// into its block's cell, so apart_histogram.comp can tell the sources that do not agree with
// their block.
#extension GL_NV_shader_atomic_float : require
#include "include/splat_list.glsl"
#include "include/splat_dispatch.glsl"
#include "splat/pyramid.glsl"
#include "splat/flat_background.glsl"
#include "splat/coarse_source.glsl"
#include "splat/coarse_dispatch.glsl"


void main() {
  uint i;
  if (!coarseSplat(i)) return;
  CoarseSource c;
  if (!coarseSource(splats[i], c) || c.kind != u_sourceKind) return;
  uint at = blockStatsOffset(c.level, c.cell);
  float w = c.colorWeight.a;
  atomicAdd(blockStats[at], w);
  atomicAdd(blockStats[at + 1u], luminance(c.colorWeight.rgb) * w);
}
