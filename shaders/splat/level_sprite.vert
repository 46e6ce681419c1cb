#version 450 core
// splat (pyramid): one quad a merged source of level u_level, in the texels of the level it is
// drawn on: its weighted mean position and CoC, its mean colour and summed weight. Drawn with
// the viewport and scissor on that level's region of the sum atlas (or on the image), so the
// quad is clipped to the level.
#include "splat/pyramid.glsl"

layout(std430, binding = 2) readonly buffer Cells { float cells[]; };  // gather_sources.comp
uniform int u_atlasWidth;
uniform int u_level;
uniform int u_firstKind;

flat out vec4 v_colorWeight;
flat out vec2 v_origin;
flat out float v_size;
flat out float v_mirror;
flat out int v_fold;

void main() {
  ivec2 size = u_levelSize[u_level];
  int cellCount = size.x * size.y;
  int kind = u_firstKind + (gl_VertexID / 6) / cellCount;
  int cell = (gl_VertexID / 6) % cellCount;
  ivec2 texel = regionOrigin(u_level, kind) + ivec2(cell % size.x, cell / size.x);
  uint at = uint(texel.y * u_atlasWidth + texel.x) * 8u;
  vec4 cw = vec4(cells[at], cells[at + 1u], cells[at + 2u], cells[at + 3u]);
  vec3 m = vec3(cells[at + 4u], cells[at + 5u], cells[at + 6u]);
  if (cw.a <= 0.0) {
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);  // an empty cell: no fragment
    return;
  }
  int drawn = drawLevel(u_level);
  float scale = 1.0 / float(1 << drawn);
  vec2 center = m.xy / cw.a * scale;
  float coc = m.z / cw.a * scale;
  v_colorWeight = vec4(cw.rgb / cw.a, cw.a);
  v_origin = center - 0.5 * coc;
  v_size = coc;
  v_mirror = kind == kKindBehind ? 0.0 : 1.0;
  vec2 lo = floor(v_origin), hi = ceil(v_origin + coc);
  const int kCorner[6] = int[6](0, 1, 2, 2, 1, 3);
  int corner = kCorner[gl_VertexID % 6];
  vec2 c = vec2((corner & 1) != 0 ? hi.x : lo.x, (corner & 2) != 0 ? hi.y : lo.y);
  vec2 extent = vec2(u_levelSize[drawn]);
  gl_Position = vec4(c / extent * 2.0 - 1.0, 0.0, 1.0);
  v_fold = (v_origin.x < 0.0 ? 1 : 0) | (v_origin.x + coc > extent.x ? 2 : 0) |
           (v_origin.y < 0.0 ? 4 : 0) | (v_origin.y + coc > extent.y ? 8 : 0);
}
