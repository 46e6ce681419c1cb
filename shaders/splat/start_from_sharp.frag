#version 450 core
// splat: the in-focus layer (or, mixed, the sums) starts from the nodes ppll_sort resolved in
// their own pixel. With SPREAD the sharper part of a parted pixel (forward's parts) spreads
// by its own CoC, under a pixel, over the eight neighbours: a neighbour gets the PSF (a box of
// the disc's variance along each axis) integrated over the box the part fills and over the
// neighbour. Kept in its pixel, a cube's edge at CoC 0.98 px in builtin:rows at f/1.4 had no
// fringe at all (docs/edge_parts.md). A pixel not parted stays in place: where its light lies
// in it is not known, and spread evenly from an edge it sends the other side light it does
// not have (builtin:rows at f/11, CoC up to 0.8: 44.0 dB kept in place, 36.0 spread evenly).
// Without SPREAD, texel for texel.
layout(binding = 0) uniform sampler2D u_source;
layout(location = 0) out vec4 o_color;

#ifndef SPREAD
void main() { o_color = texelFetch(u_source, ivec2(gl_FragCoord.xy), 0); }
#else
layout(binding = 6) uniform usampler2D u_partIndex;
#define PIXEL_PARTS_BINDING 0
#include "include/pixel_parts.glsl"

// Where what pixel p holds in focus lies in it (mean position from the centre, sides of its
// box) and its CoC (pixels, at most one): a parted pixel's sharper part's; false where the
// pixel is not parted.
bool sharpShape(ivec2 p, out vec4 shape, out float coc) {
  PixelParts parts;
  if (!pixelPartsAt(u_partIndex, p, parts)) return false;
  bool near = abs(parts.cocs.x) <= abs(parts.cocs.y);
  coc = min(abs(near ? parts.cocs.x : parts.cocs.y), 1.0);
  shape = near ? parts.nearShape : parts.farShape;
  // The shape's sides count the receiving pixel's own (one, in variance): the part's alone.
  shape.zw = sqrt(max(shape.zw * shape.zw - 1.0, vec2(1e-4)));
  return true;
}

float ramp2(float u) { return 0.5 * max(u, 0.0) * max(u, 0.0); }

// Along one axis: the share of a source spread evenly over [x0, x1] that a box of width w about
// each of its points gives the pixel [p, p + 1]. The overlap of [x − w/2, x + w/2] with [p, q]
// is a sum of four ramps, so its integral over x is a sum of four half squares.
float shareOnAxis(float x0, float x1, float w, float p) {
  float q = p + 1.0;
  float s = ramp2(x1 + 0.5 * w - p) - ramp2(x0 + 0.5 * w - p) - ramp2(x1 - 0.5 * w - p) +
            ramp2(x0 - 0.5 * w - p) - ramp2(x1 + 0.5 * w - q) + ramp2(x0 + 0.5 * w - q) +
            ramp2(x1 - 0.5 * w - q) - ramp2(x0 - 0.5 * w - q);
  return s / ((x1 - x0) * w);
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(u_source, 0);
  vec4 sum = vec4(0.0);
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      ivec2 q = p + ivec2(dx, dy);
      if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
      vec4 s = texelFetch(u_source, q, 0);
      if (s.a <= 0.0) continue;
      vec4 shape;
      float coc = 0.0;
      if (!sharpShape(q, shape, coc)) coc = 0.0;
      // The disc of diameter c has the variance of a box c·√3/2 wide along each axis.
      float w = 0.8660254 * coc;
      if (w < 1e-3) {
        if (dx == 0 && dy == 0) sum += s;
        continue;
      }
      // Coordinates from the source pixel's centre: this pixel, the receiver, starts at
      // −(dx, dy) − ½.
      // A part's box of its samples' variance can stand out of its pixel: it is cut to it.
      vec2 lo = max(shape.xy - 0.5 * shape.zw, vec2(-0.5));
      vec2 hi = max(min(shape.xy + 0.5 * shape.zw, vec2(0.5)), lo + 1e-3);
      vec2 from = -vec2(dx, dy) - 0.5;
      sum += s * shareOnAxis(lo.x, hi.x, w, from.x) * shareOnAxis(lo.y, hi.y, w, from.y);
    }
  o_color = sum;
}
#endif
