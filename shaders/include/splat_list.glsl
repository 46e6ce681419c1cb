// The splat list: what the splat pass draws, one quad a splat. Written by ppll_sort and
// image_splats. Its head is laid out as a DrawArraysIndirectCommand {6, count, 0, 0}, then
// the largest |CoC| of the list (float bits: for positive floats uint order is float order) and
// the pixels ppll_sort found resolved in place, with no list.
// An entry: pixel (x | y << 16 | behind << 31), half-float rgb and weight, signed CoC in
// pixels. `behind`: the node is not its pixel's nearest (a hidden one, seen through a blurred
// foreground), so it never joins the near-field layer.
layout(std430, binding = 1) buffer SplatList {
  uvec4 splatHeader;
  uvec4 splatStats;
  uvec4 splats[];
};
uniform uint u_splatCapacity;

// Appends a splat; returns false where the list is full (counted by the caller).
bool appendSplat(ivec2 pixel, vec3 color, float weight, float coc, bool behind) {
  uint i = atomicAdd(splatHeader.y, 1u);
  if (i >= u_splatCapacity) {
    atomicAdd(splatHeader.y, 0xFFFFFFFFu);  // undo: the count stays the number stored
    return false;
  }
  atomicMax(splatStats.x, floatBitsToUint(abs(coc)));
  splats[i] = uvec4(uint(pixel.x) | (uint(pixel.y) << 16) | (behind ? 0x80000000u : 0u),
                    packHalf2x16(color.rg),
                    packHalf2x16(vec2(color.b, weight)), floatBitsToUint(coc));
  return true;
}

// An entry read back, as appendSplat wrote it.
ivec2 splatPixel(uvec4 s) { return ivec2(s.x & 0xFFFFu, (s.x >> 16) & 0x7FFFu); }
bool splatBehind(uvec4 s) { return (s.x >> 31) != 0u; }
vec4 splatColorWeight(uvec4 s) { return vec4(unpackHalf2x16(s.y), unpackHalf2x16(s.z)); }
float splatCoc(uvec4 s) { return uintBitsToFloat(s.w); }
