#version 450 core
// splat: one quad a splat (six vertices of one draw, not instances: llvmpipe pays per instance), covering every pixel its CoC-wide square touches (quads, not
// points: a sprite whose centre is off-screen still lands, and no point-size limit applies).
// With LAYER_NEAR only the near field's splats are drawn (a pixel's nearest node, in front of
// the focus plane), with LAYER_FAR only the others, without either every splat. Splats the
// sprite pyramid merges at a coarser level are left to it.
#include "include/splat_list.glsl"
#include "splat/pyramid.glsl"

uniform vec2 u_viewport;

flat out vec4 v_colorWeight;
flat out vec2 v_origin;   // sprite square's lower-left corner, pixels
flat out float v_size;    // its side, the CoC's diameter in pixels
flat out float v_mirror;  // 1 in front of the focus plane: the bokeh is point-reflected
flat out int v_fold;      // the image edges the sprite crosses: 1 left, 2 right, 4 bottom, 8 top

void main() {
  uvec4 s = splats[gl_VertexID / 6];
  vec2 center = vec2(float(s.x & 0xFFFFu), float((s.x >> 16) & 0x7FFFu)) + 0.5;
  bool behind = (s.x >> 31) != 0u;
  float coc = uintBitsToFloat(s.w);
  float size = max(abs(coc), 1e-3);
  v_colorWeight = vec4(unpackHalf2x16(s.y), unpackHalf2x16(s.z));
  v_origin = center - 0.5 * size;
  v_size = size;
  v_mirror = coc < 0.0 ? 1.0 : 0.0;
  vec2 lo = floor(v_origin), hi = ceil(v_origin + size);
  // Two triangles over the corners 0 (lo, lo), 1 (hi, lo), 2 (lo, hi), 3 (hi, hi).
  const int kCorner[6] = int[6](0, 1, 2, 2, 1, 3);
  int corner = kCorner[gl_VertexID % 6];
  vec2 c = vec2((corner & 1) != 0 ? hi.x : lo.x, (corner & 2) != 0 ? hi.y : lo.y);
  gl_Position = vec4(c / u_viewport * 2.0 - 1.0, 0.0, 1.0);
  bool near = coc < 0.0 && !behind;
  v_fold = (v_origin.x < 0.0 ? 1 : 0) | (v_origin.x + size > u_viewport.x ? 2 : 0) |
           (v_origin.y < 0.0 ? 4 : 0) | (v_origin.y + size > u_viewport.y ? 8 : 0);
  if (pyramidLevel(abs(coc)) != 0) gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
#if defined(LAYER_NEAR)
  if (!near) gl_Position = vec4(2.0, 2.0, 2.0, 1.0);  // outside the clip volume: no fragment
#elif defined(LAYER_FAR)
  if (near) gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
#endif
}
