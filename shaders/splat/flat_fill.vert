#version 450 core
// splat (flat background), last: one quad a flat tile, over every pixel its left-out splats
// would have reached (the tile widened by its background reach), adding the background's
// colour with weight one: those pixels sum nothing else, so their C / alpha is that colour.
#include "include/splat_list.glsl"
#include "splat/pyramid.glsl"
#include "splat/flat_background.glsl"
#include "splat/sprite_quad.glsl"

uniform vec2 u_viewport;

void main() {
  int tile = gl_VertexID / 6;
  if (flatTiles[2 * u_flatTileCount + tile] == 0u) {
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);  // outside the clip volume: no fragment
    return;
  }
  // Whole pixels: a splat reaches the pixels within its reach of its own.
  float reach = floor(uintBitsToFloat(flatTiles[u_flatTileCount + tile]));
  vec2 center = (vec2(tile % u_flatTilesX, tile / u_flatTilesX) + 0.5) * float(kFlatTilePx);
  emitSprite(center, float(kFlatTilePx) + 2.0 * reach, u_viewport);
}
