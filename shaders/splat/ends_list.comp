#version 450 core
// splat (sharp_spread): the splats whose whole pixel's surface ends at a side of it
// (surface_ends.glsl), listed for sprite.vert's ENDS_ONLY draw, which over every splat spent
// most of its time finding them (builtin:cubes at f/1, 512²: 24 ms of its two layers' draws).
// Counted past u_endsCapacity, stored up to it: the pass grows the list and lists again.
#include "include/splat_list.glsl"
#include "include/splat_dispatch.glsl"

uniform vec2 u_viewport;
layout(binding = 6) uniform usampler2D u_partIndex;
#define PIXEL_PARTS_BINDING 0
#include "include/pixel_parts.glsl"
#include "splat/surface_ends.glsl"

uniform uint u_splatCount;
uniform uint u_endsCapacity;

void main() {
  uint i = splatInvocation();
  if (i >= u_splatCount || !hasSurfaceEnds(splats[i])) return;
  uint k = atomicAdd(endsCount, 1u);
  if (k < u_endsCapacity) endsSplats[k] = i;
}
