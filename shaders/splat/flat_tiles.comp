#version 450 core
// splat (flat background), third: a tile's background splats are left out where nothing else
// reaches any pixel they reach (two reaches apart, tile to tile, either axis), so each such
// pixel would sum the background's colour alone. Past 16 tiles of reach it is not tried (the
// pyramid merges such blurs cheaply anyway).
#include "include/splat_list.glsl"
#include "splat/pyramid.glsl"
#include "splat/flat_background.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0, offset = 0) uniform atomic_uint u_flatCount;
uniform ivec2 u_flatTiles;

const int kMostTiles = 16;

void main() {
  ivec2 t = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(t, u_flatTiles))) return;
  int tile = t.y * u_flatTilesX + t.x;
  uint own = flatTiles[u_flatTileCount + tile];
  bool clear = own != 0u && flatTiles[tile] == 0u;
  float reach = uintBitsToFloat(own);
  int k = int(ceil((reach + flatReach(u_largestCoc)) / float(kFlatTilePx))) + 1;
  clear = clear && k <= kMostTiles;
  for (int dy = -k; dy <= k && clear; ++dy)
    for (int dx = -k; dx <= k && clear; ++dx) {
      ivec2 x = t + ivec2(dx, dy);
      if (any(lessThan(x, ivec2(0))) || any(greaterThanEqual(x, u_flatTiles))) continue;
      uint other = flatTiles[x.y * u_flatTilesX + x.x];
      if (other == 0u) continue;
      // The nearest two pixels of the two tiles, either axis.
      ivec2 gap = max(abs(ivec2(dx, dy)) * kFlatTilePx - (kFlatTilePx - 1), ivec2(0));
      clear = float(max(gap.x, gap.y)) > uintBitsToFloat(other) + reach;
    }
  flatTiles[2 * u_flatTileCount + tile] = clear ? 1u : 0u;
  if (clear) atomicCounterIncrement(u_flatCount);
}
