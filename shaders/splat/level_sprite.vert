#version 450 core
// splat (pyramid): one sprite (a point or a quad: passes/splat/sprite_draw.h) a merged source of
// level u_level and kind u_firstKind (the cells gathered last), in the texels of the level it is drawn on: its weighted mean position and CoC
// (drawn narrower by the level's blur), its mean colour and summed weight. Drawn with the
// viewport and scissor on that level's region of the sum atlas (or on the image), so the sprite
// is clipped to the level. Its centre, the mean of its sources', lies in its own cell, inside
// the level (a point there is not dropped). With UNMERGED, one sprite a source kept apart from
// its block, drawn where it is drawn on u_drawnLevel and of the kinds u_firstKind on, u_kinds
// of them: its own pixel's centre, CoC, colour and weight.
#include "splat/pyramid.glsl"
#include "splat/sprite_quad.glsl"
#ifdef UNMERGED
#include "include/splat_list.glsl"
#include "splat/flat_background.glsl"
#include "splat/coarse_source.glsl"
uniform int u_drawnLevel;
uniform int u_kinds;
#endif

layout(std430, binding = 2) readonly buffer Cells { float cells[]; };  // gather_sources.comp
uniform int u_level;
uniform int u_firstKind;

layout(std430, binding = 4) readonly buffer PsfSpread { float psfVariance; };  // psf_spread.comp

// The diameter (texels of the level drawn) a merged sprite of CoC `coc` (those texels) is drawn
// with so that it spreads as far as the exact sprite. Drawn on a coarser level than the image it
// is blurred by the level's texel (a box: a variance of 1/12 texel² along each axis) and by the
// bilinear upsampling (a tent: 1/6), where the exact sprite has only its pixel's box (1/12 px²);
// the PSF spreads psfVariance × its diameter². Drawn that much narrower, the blurred sprite
// keeps the exact one's variance (on the image itself nothing is added, and nothing taken).
float drawnDiameter(float coc, int drawn) {
  if (drawn == 0) return coc;
  float added = 0.25 - 1.0 / (12.0 * float(1 << (2 * drawn)));
  return sqrt(max(coc * coc - added / psfVariance, 1.0));
}

#ifdef UNMERGED
void main() {
  CoarseSource c;
  coarseSource(splats[unmerged[spriteIndex()]], c);
  int drawn = unmergedLevel(c.absCoc, c.level);
  if (drawn != u_drawnLevel || c.kind < u_firstKind || c.kind >= u_firstKind + u_kinds) {
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);  // drawn by another draw
    return;
  }
  float scale = 1.0 / float(1 << drawn);
  v_colorWeight = c.colorWeight;
  v_mirror = c.kind == kKindBehind ? 0.0 : 1.0;
  float coc = c.absCoc * scale;
  // At its own diameter: a highlight's rim is what it is kept apart for.
  emitSprite((vec2(c.pixel) + 0.5) * scale, coc, vec2(u_levelSize[drawn]));
}
#else
void main() {
  ivec2 size = u_levelSize[u_level];
  int kind = u_firstKind;  // the cells hold the kind gathered last
  int cell = spriteIndex();
  uint at = cellOffset(u_level, ivec2(cell % size.x, cell / size.x));
  vec4 cw = vec4(cells[at], cells[at + 1u], cells[at + 2u], cells[at + 3u]);
  vec3 m = vec3(cells[at + 4u], cells[at + 5u], cells[at + 6u]);
  if (cw.a <= 0.0) {
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);  // an empty cell: no fragment
    return;
  }
  int drawn = drawLevel(u_level);
  float scale = 1.0 / float(1 << drawn);
  v_colorWeight = vec4(cw.rgb / cw.a, cw.a);
  v_mirror = kind == kKindBehind ? 0.0 : 1.0;
  float placing = cells[at + 7u];
  float coc = m.z / (drawn == 0 ? placing : cw.a) * scale;  // gather_sources.comp's sizing
  vec2 center = m.xy / placing;  // from the block's corner
  // Drawn on the image its sources fill a box, as wide along each axis as their light spreads
  // (a variance of (n² − 1) / 12 over n pixels), that no texel blurs for them; on a coarser
  // level the texel and the upsampling spread it instead.
  vec2 footprint = vec2(1.0);
  if (drawn == 0) {
    vec2 variance = vec2(cells[at + 8u], cells[at + 9u]) / placing - center * center;
    footprint = sqrt(12.0 * max(variance, vec2(0.0)) + 1.0);
  }
  vec2 corner = vec2(ivec2(cell % size.x, cell / size.x) << u_level);
  emitSprite((corner + center) * scale, drawnDiameter(coc, drawn), vec2(u_levelSize[drawn]),
             footprint);
  v_coc = coc;
}
#endif
