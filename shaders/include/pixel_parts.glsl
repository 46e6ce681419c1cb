// The pixels forward parted (shaders/forward/resolve_parts.comp), as ppll_sort and splat read
// them: a list of records, and an index image (forward's part_index: one more than the pixel's
// record, zero where it is not parted), so that a frame holds 4 B a pixel and 32 B a parted one
// (passes/shared/pixel_parts.h); a pixel forward sampled and did not part holds
// kSampledWhole where the list's header says the frame marks them (its resolve ran), so a
// reader tells a pixel that is one surface from one no sample saw. A record is two uvec4: the near part's colour × coverage and
// coverage (half floats), the mean signed CoC of each part (floats); where the near part and the
// far part lie in the pixel (mean position from the centre, sides of the box of their variance:
// half floats). Define PIXEL_PARTS_BINDING, the list's storage binding, before including.
struct PixelParts {
  vec4 nearPart;
  vec2 cocs;
  vec4 nearShape;
  vec4 farShape;
};

layout(std430, binding = PIXEL_PARTS_BINDING) buffer PixelPartsList {
  uint pixelPartsCount;
  uint pixelPartsMarked;  // 1: the pixels sampled and not parted hold kSampledWhole
  uint pixelPartsPad[2];
  uvec4 pixelPartsRecords[];
};

uvec2 packHalves(vec4 v) { return uvec2(packHalf2x16(v.xy), packHalf2x16(v.zw)); }
vec4 unpackHalves(uvec2 u) { return vec4(unpackHalf2x16(u.x), unpackHalf2x16(u.y)); }

void storePixelParts(uint record, PixelParts q) {
  pixelPartsRecords[2u * record] = uvec4(packHalves(q.nearPart), floatBitsToUint(q.cocs));
  pixelPartsRecords[2u * record + 1u] = uvec4(packHalves(q.nearShape), packHalves(q.farShape));
}

PixelParts loadPixelParts(uint record) {
  uvec4 a = pixelPartsRecords[2u * record], b = pixelPartsRecords[2u * record + 1u];
  return PixelParts(unpackHalves(a.xy), uintBitsToFloat(a.zw), unpackHalves(b.xy),
                    unpackHalves(b.zw));
}

// Whether index value i names a record of this frame: a frame that parts none leaves the index
// as it was and the list empty, so an index past the list's count is no part.
bool namesParts(uint i) { return i != 0u && i <= pixelPartsCount; }

// Not a record's number (the list never grows to it). The low 20 bits say where the pixel's
// light lies in it: its samples' mean position weighted by their luminance, pixels from the
// centre, in 1/1024 of a pixel, x then y, 10 bits each (two's complement).
const uint kSampledWhole = 0x80000000u;

uint sampledWholeIndex(vec2 lightCentre) {
  ivec2 q = clamp(ivec2(round(lightCentre * 1024.0)), ivec2(-512), ivec2(511));
  return kSampledWhole | (uint(q.x & 1023) << 10) | uint(q.y & 1023);
}

vec2 wholeLightCentre(uint i) {
  ivec2 q = ivec2((i >> 10) & 1023u, i & 1023u);
  return vec2(q - ((q & 512) << 1)) / 1024.0;
}

// Whether index value i says its pixel's samples are all one surface.
bool sampledWhole(uint i) { return (i & kSampledWhole) != 0u && pixelPartsMarked != 0u; }

// Pixel p's parts, where forward parted it this frame.
bool pixelPartsAt(usampler2D index, ivec2 p, out PixelParts q) {
  uint i = texelFetch(index, p, 0).r;
  if (!namesParts(i)) return false;
  q = loadPixelParts(i - 1u);
  return true;
}
