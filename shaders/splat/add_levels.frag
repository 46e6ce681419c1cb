#version 450 core
// splat (pyramid): adds every coarse level's sums of one row into the image, each bilinearly
// upsampled and divided by the 4^L pixels a texel of level L stands for. Bilinear weights of
// a texel over the pixels sum to 4^L (clamped at the edges too), so no energy is made or lost.
#include "splat/pyramid.glsl"

layout(binding = 0) uniform sampler2D u_levels;
uniform int u_row;
layout(location = 0) out vec4 o_accum;

#ifdef BEHIND_APART
#include "splat/receivers.glsl"
// Each pixel's nearest surface (passes/splat/splat_receivers.h).
layout(binding = 1) uniform usampler2D u_receivers;
uniform int u_behindRow;
// The whole of u_receivers: the pixels' own level.
ivec4 pixels() { return ivec4(ivec2(0), textureSize(u_receivers, 0)); }

// A Vogel disc: points spread evenly over the unit disc (radius sqrt((i + ½) / 32), the golden
// angle apart).
const int kTaps = 32;
const vec2 kTap[kTaps] = vec2[](
    vec2(0.1250, 0.0000), vec2(-0.1596, 0.1462), vec2(0.0244, -0.2784), vec2(0.2012, 0.2625),
    vec2(-0.3693, -0.0653), vec2(0.3498, -0.2225), vec2(-0.1170, 0.4352), vec2(-0.2231, -0.4296),
    vec2(0.4841, 0.1768), vec2(-0.5036, 0.2079), vec2(0.2428, -0.5188), vec2(0.1794, 0.5720),
    vec2(-0.5408, -0.3134), vec2(0.6344, -0.1395), vec2(-0.3871, 0.5507), vec2(-0.0894, -0.6902),
    vec2(0.5491, 0.4628), vec2(-0.7389, 0.0306), vec2(0.5390, -0.5363), vec2(-0.0361, 0.7798),
    vec2(-0.5128, -0.6145), vec2(0.8124, 0.1093), vec2(-0.6883, 0.4789), vec2(0.1881, -0.8361),
    vec2(0.4350, 0.7592), vec2(-0.8504, -0.2713), vec2(0.8261, -0.3817), vec2(-0.3579, 0.8552),
    vec2(-0.3194, -0.8880), vec2(0.8499, 0.4467), vec2(-0.9440, 0.2488), vec2(0.5366, -0.8345));

// A level drawn on is as coarse as its texels: its sprites behind the focus plane are kept from
// a texel only where the texel's farthest pixel hides them, so they leak into a nearer surface as
// far as a texel and the upsampling reach. Where every sprite of a level lies beyond the pixel's
// surface (CoC cp), the pixel does better. The ray from p to a splat s of CoC cs meets that
// surface at q = p + (s − p) · cp / cs (shaders/splat/sprite.frag's passedByReceiver): as s runs
// over its sprite's disc, q runs over the disc of radius cp / 2 about p, and the splat reaches p
// where q is off the surface (or on a parted pixel's own part, by the share of the pixel it
// leaves). Farther splats lie where the surface is not (only a list's hidden nodes lie behind
// it), so those that reach p weigh at most the share of that small disc off the surface: this
// share, of 32 taps.
float seenPastSurface(vec2 p, float cp, float surface) {
  float seen = 0.0;
  for (int i = 0; i < kTaps; ++i) {
    ivec2 q = ivec2(floor(p + 0.5 * cp * kTap[i]));
    // A parted pixel's own part covers its share of that pixel.
    seen += receiverCocAt(u_receivers, pixels(), q) > surface
                ? 1.0
                : 1.0 - receiverCoverageAt(u_receivers, pixels(), q);
  }
  return seen / float(kTaps);
}
#endif

vec4 upsampled(int level, int row, vec2 p) {
  float texelPx = float(1 << level);
  vec2 u = p / texelPx - 0.5;
  vec2 f = u - floor(u);
  ivec2 last = u_levelSize[level] - 1;
  ivec2 a = clamp(ivec2(floor(u)), ivec2(0), last), b = clamp(ivec2(floor(u)) + 1, ivec2(0), last);
  ivec2 o = regionOrigin(level, row);
  vec4 v = mix(mix(texelFetch(u_levels, o + a, 0), texelFetch(u_levels, o + ivec2(b.x, a.y), 0), f.x),
               mix(texelFetch(u_levels, o + ivec2(a.x, b.y), 0), texelFetch(u_levels, o + b, 0), f.x),
               f.y);
  return v / (texelPx * texelPx);
}

void main() {
  vec2 p = floor(gl_FragCoord.xy) + 0.5;
  vec4 sum = vec4(0.0);
#ifdef BEHIND_APART
  float cp = receiverCocAt(u_receivers, pixels(), ivec2(p));
  float surface = cp + depthSlack(cp);
  vec4 beyond = vec4(0.0);  // the levels whose every sprite lies beyond the surface
#endif
  for (int level = 1; level <= drawLevel(u_pyramidLevels - 1); ++level) {
    sum += upsampled(level, u_row, p);
#ifdef BEHIND_APART
    vec4 behind = upsampled(level, u_behindRow, p);
    if (surface < narrowestCoc(level))
      beyond += behind;
    else
      sum += behind;
#endif
  }
#ifdef BEHIND_APART
  // Each splat weighing one, their weight at p is the share of their disc that sources cover.
  if (beyond.a > 0.0) beyond *= min(1.0, seenPastSurface(p, cp, surface) / beyond.a);
  sum += beyond;
#endif
  o_accum = sum;
}
