#version 450 core
// splat (pyramid): adds every coarse level's sums of one row into the image, each bilinearly
// upsampled and divided by the 4^L pixels a texel of level L stands for. Bilinear weights of
// a texel over the pixels sum to 4^L (clamped at the edges too), so no energy is made or lost.
#include "splat/pyramid.glsl"

layout(binding = 0) uniform sampler2D u_levels;
uniform int u_row;
layout(location = 0) out vec4 o_accum;

void main() {
  vec2 p = floor(gl_FragCoord.xy) + 0.5;
  vec4 sum = vec4(0.0);
  for (int level = 1; level <= drawLevel(u_pyramidLevels - 1); ++level) {
    float texelPx = float(1 << level);
    vec2 u = p / texelPx - 0.5;
    vec2 f = u - floor(u);
    ivec2 last = u_levelSize[level] - 1;
    ivec2 a = clamp(ivec2(floor(u)), ivec2(0), last), b = clamp(ivec2(floor(u)) + 1, ivec2(0), last);
    ivec2 o = regionOrigin(level, u_row);
    vec4 v = mix(mix(texelFetch(u_levels, o + a, 0), texelFetch(u_levels, o + ivec2(b.x, a.y), 0), f.x),
                 mix(texelFetch(u_levels, o + ivec2(a.x, b.y), 0), texelFetch(u_levels, o + b, 0), f.x),
                 f.y);
    sum += v / (texelPx * texelPx);
  }
  o_accum = sum;
}
