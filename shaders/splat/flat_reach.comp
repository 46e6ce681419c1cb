#version 450 core
// splat (flat background), first: each splat widens its tile's reach, the background's or the
// rest's, to its own.
#include "include/splat_list.glsl"
#include "include/splat_dispatch.glsl"
#include "splat/pyramid.glsl"
#include "splat/flat_background.glsl"

uniform uint u_splatCount;

void main() {
  uint i = splatInvocation();
  if (i >= u_splatCount) return;
  uvec4 s = splats[i];
  float coc = splatCoc(s);
  if (!flatCounts(coc, splatBehind(s))) return;
  bool background = flatColor(splatColorWeight(s).rgb);
  int tile = flatTileOf(splatPixel(s));
  uint reach = floatBitsToUint(flatReach(abs(coc)));
  atomicMax(flatTiles[(background ? u_flatTileCount : 0) + tile], reach);
}
