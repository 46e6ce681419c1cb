// splat (sharp_spread): where a whole pixel's surface ends at a side of it, for sprite.vert's
// ENDS_ONLY draw and for the list of the splats that draw takes (ends_list.comp); the includer
// declares u_viewport, u_partIndex, the parts list (include/pixel_parts.glsl) and the splat
// list (include/splat_list.glsl). A pixel whose samples are all its surface holds its
// light over its whole box. Where that surface ends on the pixel's side, the light crosses the
// edge as from the box (sprite.frag's v_ends); where it goes on, as from the centre, as the
// neighbour's comes back (the colour already the pixel's mean: a box there would blur it
// twice). Drawn from the centre alone, a cube's edge on the pixel grid at CoC 1.24 px in
// builtin:rows gave the sky beside it 0.024 where the lens gives 0.054.
layout(binding = 7) uniform sampler2D u_coc;  // coc's, signed pixels
// The list of those splats (passes/splat/surface_ends_list.h, its kBinding): how many, then each
// one's number in the splat list.
layout(std430, binding = 9) buffer EndsList {
  uint endsCount;
  uint endsSplats[];
};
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

// Whether splat s is a whole pixel whose light crosses an end of its surface from its box.
bool hasSurfaceEnds(uvec4 s) {
  return splatPart(s) == kWholePixel && !splatBehind(s) && abs(splatCoc(s)) < kEndsCocPx &&
         endingSides(splatPixel(s)) != vec4(0.0);
}
