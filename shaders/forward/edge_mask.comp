#version 450 core
// forward (edge_supersample): which pixels of the multisampled box show an edge that stays
// sharp, to be drawn again finer: those beside or on a surface whose CoC is under u_sharpCocPx
// (the planar depth of the pixel and its eight neighbours, where there is one: a blur that wide
// hides the edge's aliasing), where the supersampled texels (each its multisamples' mean) of the pixel
// and of its neighbours next to each side stand more than u_contrast apart in colour
// (display-encoded, so a step near black counts as the eye and sRGB PSNR see it). The
// neighbours' texels count because an edge can pass between a pixel's samples and its side:
// builtin:rows at f/64 had whole columns covered 3 % where the lens gives 0.03, or 94 %, drawn
// as nothing or all. Each pixel of u_box gets 1 or 0 in u_edges (the tile's, from u_tileLo);
// each fine tile of the tile gets the count of its edge pixels and their box (one atomic a work
// group each).
#include "include/lens.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0) uniform sampler2D u_color;  // the tile's supersampled render, resolved
layout(binding = 1) uniform sampler2D u_linearDepth;
layout(binding = 0, r32ui) uniform writeonly uimage2D u_edges;
layout(std430, binding = 0) buffer FineTiles {
  uint fineCounts[64];
  ivec4 fineBoxes[64];  // least x, y, greatest x, y of the edge pixels
};
uniform ivec4 u_box;           // output pixels: lo x, y, hi x, y (hi excluded)
uniform ivec4 u_drawn;         // the pixels of the tile drawn
uniform int u_supersample;
uniform ivec2 u_sampleOrigin;  // the supersampled texel the tile bound starts at
uniform ivec2 u_tileLo;        // the tile's first pixel
uniform ivec2 u_fineTilePx;    // the sides of a fine tile, pixels
uniform ivec2 u_fineTiles;     // fine tiles along each side of the tile
uniform float u_contrast;
uniform bool u_limitToSharp;  // false: every edge is sharp (no depth)
uniform float u_sharpCocPx;

shared uint groupCounts[64];
shared ivec4 groupBoxes[64];

vec3 encoded(ivec2 texel) {
  return sqrt(clamp(texelFetch(u_color, texel - u_sampleOrigin, 0).rgb, 0.0, 1.0));
}

void main() {
  uint n = uint(u_fineTiles.x * u_fineTiles.y);
  for (uint i = gl_LocalInvocationIndex; i < n; i += 64u) {
    groupCounts[i] = 0u;
    groupBoxes[i] = ivec4(1 << 30, 1 << 30, -1, -1);
  }
  barrier();
  ivec2 p = u_box.xy + ivec2(gl_GlobalInvocationID.xy);
  bool inside = all(lessThan(p, u_box.zw));
  // The sharpest surface at the pixel or beside it.
  float sharpest = u_limitToSharp ? 1e30 : -1.0;
  ivec2 size = textureSize(u_linearDepth, 0);
  for (int dy = -1; dy <= 1 && inside && u_limitToSharp; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      ivec2 q = clamp(p + ivec2(dx, dy), ivec2(0), size - 1);
      sharpest = min(sharpest, abs(signedCoc(texelFetch(u_linearDepth, q, 0).r)));
    }
  if (inside && sharpest >= u_sharpCocPx) imageStore(u_edges, p - u_tileLo, uvec4(0u));
  if (inside && sharpest < u_sharpCocPx) {
    // The pixel's texels, and a ring of one more where the neighbour was drawn.
    ivec2 lo = p * u_supersample - ivec2(greaterThan(p, u_drawn.xy));
    ivec2 hi = (p + 1) * u_supersample - 1 + ivec2(lessThan(p + 1, u_drawn.zw));
    vec3 least = vec3(1e30), largest = vec3(-1e30);
    for (int y = lo.y; y <= hi.y; ++y)
      for (int x = lo.x; x <= hi.x; ++x) {
        // Not the ring's corners: those are the diagonal neighbours'.
        bool ringX = x < p.x * u_supersample || x >= (p.x + 1) * u_supersample;
        bool ringY = y < p.y * u_supersample || y >= (p.y + 1) * u_supersample;
        if (ringX && ringY) continue;
        vec3 c = encoded(ivec2(x, y));
        least = min(least, c);
        largest = max(largest, c);
      }
    bool edge = any(greaterThan(largest - least, vec3(u_contrast)));
    imageStore(u_edges, p - u_tileLo, uvec4(edge ? 1u : 0u));
    if (edge) {
      ivec2 fine = (p - u_tileLo) / u_fineTilePx;
      uint i = uint(fine.y * u_fineTiles.x + fine.x);
      atomicAdd(groupCounts[i], 1u);
      atomicMin(groupBoxes[i].x, p.x);
      atomicMin(groupBoxes[i].y, p.y);
      atomicMax(groupBoxes[i].z, p.x);
      atomicMax(groupBoxes[i].w, p.y);
    }
  }
  barrier();
  for (uint i = gl_LocalInvocationIndex; i < n; i += 64u) {
    if (groupCounts[i] == 0u) continue;
    atomicAdd(fineCounts[i], groupCounts[i]);
    atomicMin(fineBoxes[i].x, groupBoxes[i].x);
    atomicMin(fineBoxes[i].y, groupBoxes[i].y);
    atomicMax(fineBoxes[i].z, groupBoxes[i].z);
    atomicMax(fineBoxes[i].w, groupBoxes[i].w);
  }
}
