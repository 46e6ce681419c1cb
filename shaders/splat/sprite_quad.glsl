// A sprite as one quad (six vertices a sprite, gl_VertexID % 6 the corner) or, with
// SPRITE_POINTS, one point (passes/splat/sprite_draw.h), over every texel its square touches,
// and the varyings shaders/splat/sprite.frag reads. Shared by the exact sprites (sprite.vert)
// and the pyramid's merged ones (level_sprite.vert).
flat out vec4 v_colorWeight;
flat out vec2 v_origin;   // sprite square's lower-left corner, texels of the level drawn
flat out float v_size;    // its side, the CoC's diameter in those texels
flat out float v_coc;     // the splat's CoC there, which says its depth (a merged sprite is drawn
                          // narrower: level_sprite.vert)
flat out float v_mirror;  // 1 in front of the focus plane: the bokeh is point-reflected
flat out int v_fold;      // the level's edges the sprite crosses: 1 left, 2 right, 4 bottom, 8 top
flat out vec2 v_footprint;  // the sides of the box its sources fill, texels (one source: 1)
flat out vec4 v_ends;  // how far a whole pixel's surface ends at each side, 0 to 1 (sprite.vert):
                       // left, right, bottom, top; its light crosses them so far from its box

#ifdef SPRITE_POINTS
const int kSpriteVertices = 1;
#else
const int kSpriteVertices = 6;
#endif

// Which sprite this vertex is of.
int spriteIndex() { return gl_VertexID / kSpriteVertices; }

// Sets v_origin, v_size, v_coc, v_fold, v_footprint, v_ends and gl_Position (and
// gl_PointSize) for the square of side `size` at `center` on a target `extent` texels large, its
// sources filling a box `footprint` texels wide along each axis about its centre (the square
// reaches half of that further), the light of a whole pixel crossing its sides from its box as
// far as `ends` says (half a texel further there).
void emitSprite(vec2 center, float size, vec2 extent, vec2 footprint, vec4 ends) {
  v_origin = center - 0.5 * size;
  v_size = size;
  v_coc = size;
  v_footprint = footprint;
  v_ends = ends;
  vec2 past = 0.5 * (footprint - 1.0) + 0.5 * vec2(max(ends.x, ends.y) > 0.0 ? 1.0 : 0.0,
                                                   max(ends.z, ends.w) > 0.0 ? 1.0 : 0.0);
  vec2 lo = floor(v_origin - past), hi = ceil(v_origin + size + past);  // the texels it touches
#ifdef SPRITE_POINTS
  // A point's square about the box's centre, as wide as its wider side: it covers the box's
  // texels (the narrower side's one more row, where the PSF gives nothing, or not: its centres
  // lie on the square's edge). A sprite's centre is in the target, so the box's lies at most on
  // its edge, where a point may be clipped away: there one texel wider, half a texel in.
  vec2 mid = 0.5 * (lo + hi);
  float side = max(hi.x - lo.x, hi.y - lo.y);
  if (any(lessThanEqual(mid, vec2(0.0))) || any(greaterThanEqual(mid, extent))) {
    mid = clamp(mid, vec2(0.5), extent - 0.5);
    side += 1.0;
  }
  gl_Position = vec4(mid / extent * 2.0 - 1.0, 0.0, 1.0);
  gl_PointSize = side;
#else
  // Two triangles over the corners 0 (lo, lo), 1 (hi, lo), 2 (lo, hi), 3 (hi, hi).
  const int kCorner[6] = int[6](0, 1, 2, 2, 1, 3);
  int corner = kCorner[gl_VertexID % 6];
  vec2 c = vec2((corner & 1) != 0 ? hi.x : lo.x, (corner & 2) != 0 ? hi.y : lo.y);
  gl_Position = vec4(c / extent * 2.0 - 1.0, 0.0, 1.0);
#endif
  v_fold = (lo.x < 0.0 ? 1 : 0) | (hi.x > extent.x ? 2 : 0) | (lo.y < 0.0 ? 4 : 0) |
           (hi.y > extent.y ? 8 : 0);
}

void emitSprite(vec2 center, float size, vec2 extent, vec2 footprint) {
  emitSprite(center, size, extent, footprint, vec4(0.0));
}

void emitSprite(vec2 center, float size, vec2 extent) { emitSprite(center, size, extent, vec2(1.0)); }
