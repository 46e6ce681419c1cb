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
// Where a part of a parted pixel lies in it (forward's part_index and parts): its mean position
// from the centre, and the box its samples fill.
uniform bool u_partShapes;
layout(binding = 6) uniform usampler2D u_partIndex;
#define PIXEL_PARTS_BINDING 0
#include "include/pixel_parts.glsl"
// With sharp_spread (coc's CoC bound): a pixel whose samples are all its surface holds its
// light over its whole box (splat/surface_ends.glsl). ENDS_ONLY draws the splats listed in
// `endsSplats` alone (ends_list.comp), those whose surface ends at a side.
uniform bool u_surfaceEnds;
#include "splat/surface_ends.glsl"

void main() {
#ifdef ENDS_ONLY
  uvec4 s = splats[endsSplats[spriteIndex()]];
#else
  uvec4 s = splats[spriteIndex()];
#endif
  vec2 center = vec2(splatPixel(s)) + 0.5;
  bool behind = splatBehind(s);
  float coc = splatCoc(s);
  v_colorWeight = splatColorWeight(s);
  v_mirror = coc < 0.0 ? 1.0 : 0.0;
  vec4 shape = vec4(0.0, 0.0, 1.0, 1.0);
  uint part = splatPart(s);
  PixelParts parts;
  if (u_partShapes && part != kWholePixel && pixelPartsAt(u_partIndex, splatPixel(s), parts))
    shape = part == kNearPart ? parts.nearShape : parts.farShape;
  vec4 ends = vec4(0.0);
  if (u_surfaceEnds && part == kWholePixel && !behind) {
    uint i = texelFetch(u_partIndex, splatPixel(s), 0).r;
    if (sampledWhole(i)) shape.xy = wholeLightCentre(i);
#ifdef ENDS_ONLY
    ends = endingSides(splatPixel(s));  // listed: a whole pixel under kEndsCocPx with some
#endif
  }
  emitSprite(center + shape.xy, max(abs(coc), 1e-3), u_viewport, shape.zw, ends);
  bool near = coc < 0.0 && !behind;
  if (pyramidLevel(abs(coc)) != 0 || flatLeftOut(s)) gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
#if defined(LAYER_NEAR)
  if (!near) gl_Position = vec4(2.0, 2.0, 2.0, 1.0);  // outside the clip volume: no fragment
#elif defined(LAYER_FAR)
  if (near) gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
#endif
}
