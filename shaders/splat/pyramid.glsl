// The sprite pyramid's layout, set by passes/splat/sprite_pyramid.cpp. Level 0 is the image;
// a splat whose CoC is wider than u_spriteLimitPx goes to the first level L where CoC / 2^L
// fits, merged there with the splats of its 2^L × 2^L block of the same kind, and the merged
// sprite is drawn u_detail levels finer (drawLevel). The sums of levels L ≥ 1 live side by side
// in an atlas: level L's column starts at u_levelX[L], and each row of sums has regions
// u_rowHeight texels tall. The merged sources' cells hold one kind at a time (gathered and drawn
// before the next), level after level from u_cellBase[L], row by row; before they gather a kind, they hold its
// block stats (sprite_pyramid.cpp's keepApart).
const int kMaxLevels = 16;
uniform float u_spriteLimitPx;
uniform int u_pyramidLevels;  // levels in use, level 0 included: 1 splats every sprite exactly
uniform int u_levelX[kMaxLevels];
uniform ivec2 u_levelSize[kMaxLevels];
uniform int u_rowHeight;
uniform int u_cellBase[kMaxLevels];
uniform int u_detail;
uniform float u_unmergedPx;  // the widest an unmerged source's sprite is drawn, texels

// Source kinds: behind the focus plane; in front but hidden (far sum, point-reflected); the
// near field (a pixel's nearest node in front of the focus plane).
const int kKindBehind = 0;
const int kKindHiddenFront = 1;
const int kKindNear = 2;

int pyramidLevel(float absCoc) {
  if (absCoc <= u_spriteLimitPx) return 0;
  return min(int(ceil(log2(absCoc / u_spriteLimitPx))), u_pyramidLevels - 1);
}

int drawLevel(int mergeLevel) { return max(mergeLevel - u_detail, 0); }

// The level a source kept apart from its block is drawn on, unmerged: the first where its CoC
// is at most u_unmergedPx texels, never coarser than its block's sprite would be drawn.
int unmergedLevel(float absCoc, int mergeLevel) {
  int level = absCoc <= u_unmergedPx ? 0 : int(ceil(log2(absCoc / u_unmergedPx)));
  return min(level, drawLevel(mergeLevel));
}

ivec2 regionOrigin(int level, int row) { return ivec2(u_levelX[level], row * u_rowHeight); }

// Where the cell of block `cell` (the block's pixel >> level) of `level` starts: ten floats a
// cell (weight-summed colour and weight; position from the block's corner summed by light; |CoC|
// summed by light where the cell is drawn on the image, else by weight; the light that placed
// it; x² and y² summed by light).
uint cellIndex(int level, ivec2 cell) {
  return uint(u_cellBase[level] + cell.y * u_levelSize[level].x + cell.x);
}
uint cellOffset(int level, ivec2 cell) { return cellIndex(level, cell) * 10u; }
// A block's stats, of the kind summed: two floats a cell (coarse_source.glsl).
uint blockStatsOffset(int level, ivec2 cell) { return cellIndex(level, cell) * 2u; }

// The narrowest CoC of the sprites drawn on `drawnLevel`: they merged u_detail levels coarser,
// from CoCs wider than this.
float narrowestCoc(int drawnLevel) { return u_spriteLimitPx * float(1 << (drawnLevel + u_detail - 1)); }
