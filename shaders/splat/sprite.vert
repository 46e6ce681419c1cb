#version 450 core
// splat: one sprite a splat, a point or a quad of six vertices (passes/splat/sprite_draw.h; one
// draw, not instances: llvmpipe pays per instance), covering every pixel its CoC-wide square
// touches. A splat's centre is its own pixel's: never off-screen, so a point is never dropped.
// With LAYER_NEAR only the near field's splats are drawn (a pixel's nearest node, in front of
// the focus plane), with LAYER_FAR only the others, without either every splat. Splats the
// sprite pyramid merges at a coarser level are left to it, and those of a flat background out.
#include "include/splat_list.glsl"
#include "splat/pyramid.glsl"
#include "splat/flat_background.glsl"
#include "splat/sprite_quad.glsl"

uniform vec2 u_viewport;

void main() {
  uvec4 s = splats[spriteIndex()];
  vec2 center = vec2(splatPixel(s)) + 0.5;
  bool behind = splatBehind(s);
  float coc = splatCoc(s);
  v_colorWeight = splatColorWeight(s);
  v_mirror = coc < 0.0 ? 1.0 : 0.0;
  emitSprite(center, max(abs(coc), 1e-3), u_viewport);
  bool near = coc < 0.0 && !behind;
  if (pyramidLevel(abs(coc)) != 0 || flatLeftOut(s)) gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
#if defined(LAYER_NEAR)
  if (!near) gl_Position = vec4(2.0, 2.0, 2.0, 1.0);  // outside the clip volume: no fragment
#elif defined(LAYER_FAR)
  if (near) gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
#endif
}
