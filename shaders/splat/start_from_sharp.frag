#version 450 core
// splat: the in-focus layer (or, mixed, the sums) starts from the nodes ppll_sort resolved in
// their own pixel, its light spread by its own CoC, under a pixel, over
// the eight neighbours: a neighbour gets the PSF (a box of the disc's variance along each axis)
// integrated over the box the light fills and over the neighbour. A parted pixel's sharper part
// (forward's parts) spreads from the box it fills; kept in its pixel, a cube's edge at CoC
// 0.98 px in builtin:rows at f/1.4 had no fringe at all (docs/edge_parts.md). A pixel not
// parted is one surface over the whole pixel, and spreads only into a neighbour on another
// surface (parted, or a CoC a pixel or more apart): between two pixels of one surface the
// exchange is even, and where the surface ends on the pixel grid its light crosses onto the
// other (a cube's edge there at CoC 0.9 px gave the sky beside it none of the 0.09 the lens
// does). Spread evenly into every neighbour, an edge pixel that is not parted sends the other
// side light it does not have (builtin:rows at f/11, CoC up to 0.8: 44.0 dB kept in place,
// 36.0 spread evenly). A frame that parts no pixel starts from a copy instead (splat_pass.cpp).
layout(binding = 0) uniform sampler2D u_source;
layout(location = 0) out vec4 o_color;

layout(binding = 6) uniform usampler2D u_partIndex;
layout(binding = 7) uniform sampler2D u_coc;  // coc's, signed pixels
#define PIXEL_PARTS_BINDING 0
#include "include/pixel_parts.glsl"

// Two neighbours whose CoCs lie this far apart are two surfaces (forward parts a pixel's
// samples by the same span).
const float kApartCocPx = 1.0;

struct SharpSource {
  vec4 light;   // what the pixel holds in focus, Σ colour × weight, Σ weight
  vec4 spread;  // the share of it that spreads: the sharper part of a parted pixel, or all
  vec4 box;     // where that lies in the pixel: lo x, y, hi x, y, pixels from its centre
  float width;  // of the box of the PSF's variance along each axis, pixels
  bool parted;
  float coc;    // the pixel's own, signed
};

// The disc of diameter c has the variance of a box c·√3/2 wide along each axis.
float boxWidth(float coc) { return 0.8660254 * min(abs(coc), 1.0); }

// A pixel as a source: its in-focus light, its CoC and its parts index.
SharpSource sourceOf(vec4 light, float coc, uint index) {
  SharpSource q;
  q.light = light;
  q.coc = coc;
  q.spread = light;
  q.box = vec4(-0.5, -0.5, 0.5, 0.5);
  q.width = boxWidth(coc);
  q.parted = namesParts(index);
  if (!q.parted) return q;
  PixelParts parts = loadPixelParts(index - 1u);
  bool near = abs(parts.cocs.x) <= abs(parts.cocs.y);
  q.width = boxWidth(near ? parts.cocs.x : parts.cocs.y);
  vec4 shape = near ? parts.nearShape : parts.farShape;
  // The shape's sides count the receiving pixel's own (one, in variance): the part's alone.
  shape.zw = sqrt(max(shape.zw * shape.zw - 1.0, vec2(1e-4)));
  // A part's box of its samples' variance can stand out of its pixel: it is cut to it.
  vec2 lo = max(shape.xy - 0.5 * shape.zw, vec2(-0.5));
  q.box = vec4(lo, max(min(shape.xy + 0.5 * shape.zw, vec2(0.5)), lo + 1e-3));
  // Where the pixel holds more than that part (one with no list keeps the pinhole's whole
  // colour: the part and the sky beside it), the rest stays in place.
  float coverage = near ? parts.nearPart.a : 1.0 - parts.nearPart.a;
  if (light.a > coverage + 1e-3)
    q.spread = near ? parts.nearPart
                    : vec4(max(light.rgb - parts.nearPart.rgb, vec3(0.0)), coverage);
  return q;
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

// The share of source q's spreading light that the pixel `offset` from it receives. Where the
// box does not reach the pixel the ramps cancel to ±1e-6, not zero: a pixel with no light in
// focus took that for a layer of its own in normalize, and a dot 1.5 % darker came and went as
// the focus moved by a micron (builtin:cubes). Under 1e-5 a share is none.
float shareAt(SharpSource q, ivec2 offset) {
  if (q.width < 1e-3) return all(equal(offset, ivec2(0))) ? 1.0 : 0.0;
  vec2 from = vec2(offset) - 0.5;
  float share = shareOnAxis(q.box.x, q.box.z, q.width, from.x) *
                shareOnAxis(q.box.y, q.box.w, q.width, from.y);
  return share > 1e-5 ? share : 0.0;
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(u_source, 0);
  SharpSource own = sourceOf(texelFetch(u_source, p, 0), texelFetch(u_coc, p, 0).r,
                             texelFetch(u_partIndex, p, 0).r);
  vec4 sum = own.parted ? own.light - own.spread + own.spread * shareAt(own, ivec2(0)) : vec4(0.0);
  float kept = 1.0;  // of a whole pixel's light: what it sends its neighbours is not kept
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      ivec2 q = p + ivec2(dx, dy);
      if ((dx == 0 && dy == 0) || any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size)))
        continue;
      // Light crosses only between two surfaces: within one the exchange is even. Most
      // neighbours are one surface with the pixel, and their parts are not read.
      uint index = texelFetch(u_partIndex, q, 0).r;
      float coc = texelFetch(u_coc, q, 0).r;
      if (!own.parted && !namesParts(index) && abs(coc - own.coc) < kApartCocPx) continue;
      if (!own.parted) kept -= shareAt(own, ivec2(dx, dy));
      vec4 light = texelFetch(u_source, q, 0);
      if (light.a <= 0.0) continue;
      SharpSource from = sourceOf(light, coc, index);
      sum += from.spread * shareAt(from, -ivec2(dx, dy));
    }
  if (!own.parted) sum += own.light * kept;
  o_color = sum;
}
