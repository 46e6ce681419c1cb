// The flat background's tiles (passes/splat/flat_background.h): a splat of the background's
// colour whose every pixel reached receives nothing but the background's colour is left
// unsplatted, and those pixels take the colour once, by tile. Needs include/splat_list.glsl
// and splat/pyramid.glsl first.
const int kFlatTilePx = 8;
layout(std430, binding = 3) buffer FlatTiles {
  // Per tile: the widest reach (pixels, float bits; 0: none) of what is not the background
  // (splats of another colour, in-focus pixels) and of the background's splats, then whether
  // the tile's background splats are left out (1) or drawn (0).
  uint flatTiles[];
};
uniform bool u_flatCull;        // false: every splat is drawn
uniform vec3 u_flatBackground;  // the background's colour, as the splats carry it
uniform int u_flatTilesX;
uniform int u_flatTileCount;
uniform float u_largestCoc;  // the splat list's largest |CoC|
uniform bool u_flatNearLayer;  // the near field goes to a target of its own: it does not count

int flatTileOf(ivec2 pixel) {
  return (pixel.y / kFlatTilePx) * u_flatTilesX + pixel.x / kFlatTilePx;
}

// How far from its pixel (pixels, either axis) a splat of CoC `absCoc` can add weight: its own
// sprite's half width at level 0; merged at level L, the block (the merged centre's offset), a
// half width of the widest CoC the level takes, and two texels of the level drawn (the quad's
// rounding and the bilinear upsampling).
float flatReach(float absCoc) {
  int level = pyramidLevel(absCoc);
  if (level == 0) return 0.5 * absCoc + 1.0;
  float block = float(1 << level), texel = float(1 << drawLevel(level));
  float widest = level < u_pyramidLevels - 1 ? u_spriteLimitPx * block : u_largestCoc;
  return block + 0.5 * widest + 2.0 * texel + 1.0;
}

// The background's colour, to a thousandth (the splats carry it as half floats).
bool flatColor(vec3 c) {
  vec3 tolerance = 1e-3 * max(u_flatBackground, vec3(1e-3));
  return all(lessThanEqual(abs(c - u_flatBackground), tolerance));
}

// Whether the splat adds into the accum target (not the near field's own).
bool flatCounts(float coc, bool behind) { return !(u_flatNearLayer && coc < 0.0 && !behind); }

// Whether splat `s` is left out: of the background's colour, in a tile found flat.
bool flatLeftOut(uvec4 s) {
  if (!u_flatCull) return false;
  if (!flatCounts(splatCoc(s), splatBehind(s)) || !flatColor(splatColorWeight(s).rgb)) return false;
  return flatTiles[2 * u_flatTileCount + flatTileOf(splatPixel(s))] != 0u;
}
