// The splat list: what the splat pass draws, one quad a splat. Written by ppll_sort and
// image_splats. Its head is laid out as a DrawArraysIndirectCommand {6, count, 0, 0}, then
// the largest |CoC| of the list (float bits: for positive floats uint order is float order) and
// the pixels ppll_sort found resolved in place, with no list.
// An entry: pixel (x | y << 15 | part << 29 | behind << 31), half-float rgb and weight, signed
// CoC in pixels. `behind`: the node is not its pixel's nearest (a hidden one, seen through a
// blurred foreground), so it never joins the near-field layer. `part`: 0, or which part of a
// parted pixel the splat is (kNearPart, kFarPart: forward's parts say where it lies).
layout(std430, binding = 1) buffer SplatList {
  uvec4 splatHeader;
  uvec4 splatStats;
  uvec4 splats[];
};
uniform uint u_splatCapacity;

const uint kWholePixel = 0u, kNearPart = 1u, kFarPart = 2u;

// Appends a splat of `part` of its pixel; returns false where the list is full (counted by the
// caller).
bool appendPartSplat(ivec2 pixel, vec3 color, float weight, float coc, bool behind, uint part) {
  uint i = atomicAdd(splatHeader.y, 1u);
  if (i >= u_splatCapacity) {
    atomicAdd(splatHeader.y, 0xFFFFFFFFu);  // undo: the count stays the number stored
    return false;
  }
  atomicMax(splatStats.x, floatBitsToUint(abs(coc)));
  splats[i] = uvec4(uint(pixel.x) | (uint(pixel.y) << 15) | (part << 29) |
                        (behind ? 0x80000000u : 0u),
                    packHalf2x16(color.rg),
                    packHalf2x16(vec2(color.b, weight)), floatBitsToUint(coc));
  return true;
}

bool appendSplat(ivec2 pixel, vec3 color, float weight, float coc, bool behind) {
  return appendPartSplat(pixel, color, weight, coc, behind, kWholePixel);
}

// An entry read back, as appendSplat wrote it.
ivec2 splatPixel(uvec4 s) { return ivec2(s.x & 0x7FFFu, (s.x >> 15) & 0x3FFFu); }
uint splatPart(uvec4 s) { return (s.x >> 29) & 3u; }
bool splatBehind(uvec4 s) { return (s.x >> 31) != 0u; }
vec4 splatColorWeight(uvec4 s) { return vec4(unpackHalf2x16(s.y), unpackHalf2x16(s.z)); }
float splatCoc(uvec4 s) { return uintBitsToFloat(s.w); }
