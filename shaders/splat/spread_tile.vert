#version 450 core
// splat (sharp_spread): a quad an 8-px tile of the image, over those spread_tiles.comp marked
// (the others outside the clip volume: no fragment), for start_from_sharp.frag.
layout(binding = 5) uniform usampler2D u_spreadTiles;
uniform vec2 u_viewport;
const float kTilePx = 8.0;

void main() {
  ivec2 tiles = textureSize(u_spreadTiles, 0);
  int tile = gl_VertexID / 6;
  ivec2 t = ivec2(tile % tiles.x, tile / tiles.x);
  // Two triangles over the corners 0 (lo, lo), 1 (hi, lo), 2 (lo, hi), 3 (hi, hi).
  const int kCorner[6] = int[6](0, 1, 2, 2, 1, 3);
  int corner = kCorner[gl_VertexID % 6];
  vec2 c = min(vec2(t + ivec2(corner & 1, corner >> 1)) * kTilePx, u_viewport);
  bool marked = texelFetch(u_spreadTiles, t, 0).r != 0u;
  gl_Position = marked ? vec4(c / u_viewport * 2.0 - 1.0, 0.0, 1.0) : vec4(2.0, 2.0, 2.0, 1.0);
}
