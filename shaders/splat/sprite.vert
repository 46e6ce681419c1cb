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
// light over its whole box. Where that surface ends on the pixel's side, the light crosses the
// edge as from the box (sprite.frag's v_ends); where it goes on, as from the centre, as the
// neighbour's comes back (the colour already the pixel's mean: a box there would blur it
// twice). Drawn from the centre alone, a cube's edge on the pixel grid at CoC 1.24 px in
// builtin:rows gave the sky beside it 0.024 where the lens gives 0.054.
uniform bool u_surfaceEnds;
layout(binding = 7) uniform sampler2D u_coc;
const float kApartCocPx = 1.0;  // two surfaces, as forward parts a pixel's samples
// Past 2 px of CoC a pixel's box is lost in the blur: there the light crosses as from the
// centre (builtin:rows at f/1.4: 49.33 dB with the ends under 2 px, 49.14 under 3, 49.01 under
// 4, 49.30 at every CoC; the sprites on cubes f/1 at 512²: 204 ms under 2.5, 298 at every CoC).
const float kEndsCocPx = 2.0;

// How far the surface of a pixel of CoC `coc` ends on its side toward q, 0 to 1: by how far
// q's CoC lies from this one's past the span forward parts at (a pixel), and where q is parted
// (it holds the edge, its part's light crossing back from its box), at least by how far its
// parts' CoCs lie apart past it; none where no sample saw q (it may hold either). None at the
// span, all a pixel past it, so that a pixel parted or not as the focus moves by a micron
// changes nothing at once (a step there left a dot 9 % darker that came and went on
// builtin:cubes).
float endsToward(ivec2 q, float coc) {
  if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, ivec2(u_viewport)))) return 0.0;
  uint i = texelFetch(u_partIndex, q, 0).r;
  bool parted = namesParts(i);
  if (!parted && !sampledWhole(i)) return 0.0;
  float apart = abs(texelFetch(u_coc, q, 0).r - coc);
  if (parted) {
    vec2 cocs = loadPixelParts(i - 1u).cocs;
    apart = max(apart, abs(cocs.y - cocs.x));
  }
  return clamp(apart - kApartCocPx, 0.0, 1.0);
}

// How far whole pixel p's surface ends at each side: left, right, bottom, top.
vec4 endingSides(ivec2 p) {
  if (!sampledWhole(texelFetch(u_partIndex, p, 0).r)) return vec4(0.0);
  float coc = texelFetch(u_coc, p, 0).r;
  return vec4(endsToward(p - ivec2(1, 0), coc), endsToward(p + ivec2(1, 0), coc),
              endsToward(p - ivec2(0, 1), coc), endsToward(p + ivec2(0, 1), coc));
}

void main() {
  uvec4 s = splats[spriteIndex()];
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
    if (abs(coc) < kEndsCocPx) ends = endingSides(splatPixel(s));
#endif
  }
  emitSprite(center + shape.xy, max(abs(coc), 1e-3), u_viewport, shape.zw, ends);
#ifdef ENDS_ONLY
  if (ends == vec4(0.0)) gl_Position = vec4(2.0, 2.0, 2.0, 1.0);  // nothing crosses from its box
#endif
  bool near = coc < 0.0 && !behind;
  if (pyramidLevel(abs(coc)) != 0 || flatLeftOut(s)) gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
#if defined(LAYER_NEAR)
  if (!near) gl_Position = vec4(2.0, 2.0, 2.0, 1.0);  // outside the clip volume: no fragment
#elif defined(LAYER_FAR)
  if (near) gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
#endif
}
