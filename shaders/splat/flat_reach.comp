#version 450 core
// splat (flat background), first: each splat widens its tile's reach, the background's or the
// rest's, to its own.
#include "include/splat_list.glsl"
#include "splat/pyramid.glsl"
#include "splat/flat_background.glsl"

layout(local_size_x = 64) in;
uniform uint u_splatCount;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= u_splatCount) return;
  uvec4 s = splats[i];
  float coc = uintBitsToFloat(s.w);
  if (!flatCounts(coc, (s.x >> 31) != 0u)) return;
  ivec2 pixel = ivec2(s.x & 0xFFFFu, (s.x >> 16) & 0x7FFFu);
  bool background = flatColor(vec3(unpackHalf2x16(s.y), unpackHalf2x16(s.z).x));
  int tile = flatTileOf(pixel);
  uint reach = floatBitsToUint(flatReach(abs(coc)));
  atomicMax(flatTiles[(background ? u_flatTileCount : 0) + tile], reach);
}
