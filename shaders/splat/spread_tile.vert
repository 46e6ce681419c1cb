#version 450 core
// splat (sharp_spread): a quad an 8-px tile of the image, over those spread_tiles.comp marked
// (the others outside the clip volume: no fragment), for start_from_sharp.frag.
#include "splat/sprite_quad.glsl"

layout(binding = 5) uniform usampler2D u_spreadTiles;
uniform vec2 u_viewport;
const float kTilePx = 8.0;

void main() {
  int tile = spriteIndex(), tilesX = textureSize(u_spreadTiles, 0).x;
  ivec2 t = ivec2(tile % tilesX, tile / tilesX);
  if (texelFetch(u_spreadTiles, t, 0).r == 0u) {
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
    return;
  }
  emitSprite((vec2(t) + 0.5) * kTilePx, kTilePx, u_viewport);
}
