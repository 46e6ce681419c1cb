#version 450 core
// splat: each pixel gets the PSF integrated over its own square, from the PSF's summed-area
// table. The integrals of neighbouring pixels share corners exactly, so a sprite's weights sum
// to the PSF's whole integral, one, for any sub-pixel size and position. A merged sprite whose
// sources fill a box wider than a texel (v_footprint) takes the PSF's mean over that box about
// the pixel: the sum of its sources' own sprites where they fill it evenly.
flat in vec4 v_colorWeight;
flat in vec2 v_origin;
flat in float v_size;
flat in float v_coc;
flat in float v_mirror;
flat in int v_fold;
flat in vec2 v_footprint;
flat in vec4 v_ends;

layout(binding = 0) uniform sampler2D u_psfSat;  // (n+1)², texel i holds ∫ over [0, i/n]
uniform vec2 u_viewport;      // the image, or the pyramid level drawn, in its texels
uniform vec2 u_regionOrigin;  // where that lies in the target (a level's region of an atlas)
// The CoC in pixels of each texel's nearest surface on the level drawn, behind the focus plane
// (passes/splat/splat_receivers.h).
layout(binding = 1) uniform usampler2D u_receivers;
uniform bool u_limitReach;
uniform float u_receiverTexelPx;
uniform ivec4 u_receiverBox;  // the level's region of u_receivers: origin, size
layout(location = 0) out vec4 o_accum;

#include "splat/receivers.glsl"

vec4 sat(vec2 uv) {
  if (v_mirror > 0.5) uv = 1.0 - uv;
  float n = float(textureSize(u_psfSat, 0).x - 1);
  return texture(u_psfSat, (clamp(uv, 0.0, 1.0) * n + 0.5) / (n + 1.0));
}

// The PSF integrated over the square [lo, hi] (pixels), by its four corners.
vec4 rect(vec2 lo, vec2 hi) {
  vec2 a = (lo - v_origin) / v_size, b = (hi - v_origin) / v_size;
  // Mirrored, the square [a, b] maps to [1 − b, 1 − a]; the four-corner sum has the same signs
  // at the same corners, so one formula serves both.
  return sat(b) - sat(vec2(a.x, b.y)) - sat(vec2(b.x, a.y)) + sat(a);
}

// The PSF integrated over the pixel square [lo, hi]; with a footprint, its mean over the square
// widened to the footprint, times the pixel's area.
vec4 integral(vec2 lo, vec2 hi) {
  vec2 past = 0.5 * (v_footprint - 1.0);
  return rect(lo - past, hi + past) / (v_footprint.x * v_footprint.y);
}

// What a whole pixel's light crossing an edge of it from its box (v_ends) changes in the
// weight of the pixel [lo, lo + 1]. Along an axis whose side is an edge, a pixel past it takes
// the PSF's mean over the source's box (3-point Gauss-Legendre over the shift), less the
// centre's; the source's own column or row gives up what the pixels past the edge gain in
// that row or column. Where the surface goes on, light crosses as from the centre, as the
// neighbour's comes back. The two axes add.
const float kGaussShift = 0.3872983;  // √(3/5) / 2: the nodes 0, ±this over [−1/2, 1/2]
const float kGaussSide = 5.0 / 18.0;  // the side nodes' weight (the centre's 4/9)

vec4 edgeChange(vec2 lo) {
  vec2 centre = floor(v_origin + 0.5 * v_size) + 0.5;  // the source pixel's, its light within
  vec2 offset = lo + 0.5 - centre;                     // whole pixels from it
  vec4 change = vec4(0.0);
  for (int axis = 0; axis < 2; ++axis) {
    vec2 sides = axis == 0 ? v_ends.xy : v_ends.zw;  // the lower side's, the upper's
    if (sides == vec2(0.0)) continue;
    vec2 along = axis == 0 ? vec2(1.0, 0.0) : vec2(0.0, 1.0);
    vec2 shift = kGaussShift * along;
    float d = axis == 0 ? offset.x : offset.y;
    if (abs(d) > 0.5) {
      change += (d > 0.0 ? sides.y : sides.x) * kGaussSide *
                (rect(lo - shift, lo + 1.0 - shift) + rect(lo + shift, lo + 1.0 + shift) -
                 2.0 * rect(lo, lo + 1.0));
    } else if (abs(d) < 0.5) {
      // What the row (or column) past each ending side holds, as the box and as the centre.
      vec2 across = vec2(1.0) - along;  // the band this pixel spans along the other axis
      vec2 bandLo = lo * across - 1e4 * along, bandHi = (lo + 1.0) * across + 1e4 * along;
      for (int side = 0; side < 2; ++side) {
        if (sides[side] == 0.0) continue;
        float edge = dot(centre, along) + (side == 1 ? 0.5 : -0.5);
        vec2 pastLo = side == 1 ? bandLo * across + edge * along : bandLo;
        vec2 pastHi = side == 1 ? bandHi : bandHi * across + edge * along;
        change -= sides[side] * kGaussSide *
                  (rect(pastLo - shift, pastHi - shift) + rect(pastLo + shift, pastHi + shift) -
                   2.0 * rect(pastLo, pastHi));
      }
    }
  }
  return change;
}

// The near field's coverage must reach one over a foreground that runs past the image's edge,
// though nothing beyond the edge is splatted: there a near sprite folds what falls outside back
// in, as the mirror image of the foreground would have sent it. The pixel and its mirrors across
// the edges the sprite crosses are a loop as long as they are many (one, most sprites): llvmpipe
// runs every branch of a shader for every fragment, but leaves a loop when no fragment goes on,
// so a sprite that folds nothing pays for one integral, not nine (builtin:cubes at f/1, 512²:
// the near layer's sprites ~27 ms faster, the pyramid's ~17).
vec4 foldedIntegral(vec2 pixel) {
  // How many images along x and along y: the pixel's, and its mirror's across each edge crossed.
  ivec2 count = ivec2(1 + (v_fold & 1) + ((v_fold >> 1) & 1),
                      1 + ((v_fold >> 2) & 1) + ((v_fold >> 3) & 1));
  vec4 w = vec4(0.0);
  int k = 0;
  do {  // the pixel itself first: a sprite that folds nothing ends here
    ivec2 at = ivec2(k / count.y, k % count.y);  // the at-th image along each axis, as 0, 1, 2 say
    int i = at.x == 0 ? 0 : at.x == 2 || (v_fold & 1) == 0 ? 2 : 1;
    int j = at.y == 0 ? 0 : at.y == 2 || (v_fold & 4) == 0 ? 2 : 1;
    // The pixel itself, its mirror across the lower edge, and across the upper one.
    vec2 lo = pixel, hi = pixel + 1.0;
    if (i == 1) { lo.x = -pixel.x - 1.0; hi.x = -pixel.x; }
    if (i == 2) { lo.x = 2.0 * u_viewport.x - pixel.x - 1.0; hi.x = 2.0 * u_viewport.x - pixel.x; }
    if (j == 1) { lo.y = -pixel.y - 1.0; hi.y = -pixel.y; }
    if (j == 2) { lo.y = 2.0 * u_viewport.y - pixel.y - 1.0; hi.y = 2.0 * u_viewport.y - pixel.y; }
    vec2 past = 0.5 * (v_footprint - 1.0);
    bool outside = any(greaterThanEqual(lo - past, v_origin + v_size)) ||
                   any(lessThanEqual(hi + past, v_origin));
    if (v_fold == 0 || !outside) w += integral(lo, hi);
  } while (++k < count.x * count.y);
  return w;
}

// The receiver's nearest surface in CoC pixels (behind the focus plane; no limit elsewhere).
float receiverCoc(vec2 texel) {
  return receiverCocAt(u_receivers, u_receiverBox, ivec2(floor(texel)));
}

// How much of this splat the pixel's own nearest surface lets through to it. The ray from the
// pixel through the lens point that sees the splat crosses depth z at Δ · c(z) / c_s of the way
// to the splat's centre (thin lens, behind the focus plane): at the surface's depth it is at q,
// and the surface hides the splat where it lies at q too (or something nearer does): all of it
// where it covers the pixel at q, its share of that pixel where it covers part (a parted
// pixel's own part: the ray meets it as often as it covers).
float passedByReceiver(vec2 pixel) {
  vec2 centre = v_origin + 0.5 * v_size;
  float cs = v_coc * u_receiverTexelPx, cp = receiverCoc(pixel);
  float surface = cp + depthSlack(cp);
  if (cs <= surface) return 1.0;  // the pixel's surface is not in front of the splat
  vec2 q = pixel + 0.5 + (centre - pixel - 0.5) * (cp / cs);
  if (receiverCoc(q) > surface) return 1.0;
  return 1.0 - receiverCoverageAt(u_receivers, u_receiverBox, ivec2(floor(q)));
}

void main() {
  vec2 pixel = floor(gl_FragCoord.xy) - u_regionOrigin;
#if defined(ENDS_ONLY)
  // What a whole pixel's light crossing the ends of its surface from its box adds (in its own
  // column, takes away), in a draw of its own over the sprites that have any: in the one shader,
  // behind a test of v_ends, it made llvmpipe's every sprite 3 times slower (cubes f/1).
  vec4 w = edgeChange(pixel) * v_colorWeight.a;
#else
#ifdef LAYER_NEAR
  vec4 w = foldedIntegral(pixel);
#else
  vec4 w = integral(pixel, pixel + 1.0);
#endif
  // Where the PSF is zero the four corners cancel to ±1 ulp: never let that be a negative weight.
  w = max(w, vec4(0.0)) * v_colorWeight.a;
#endif
#ifndef LAYER_NEAR  // a near sprite is mirrored: nothing behind the focus limits it
  if (u_limitReach && v_mirror < 0.5) w *= passedByReceiver(pixel);
#endif
  o_accum = vec4(v_colorWeight.rgb * w.rgb, w.a);
}
