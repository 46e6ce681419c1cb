#pragma once
// The pixels forward parts by their samples' CoC, as ppll_sort and splat read them
// (shaders/include/pixel_parts.glsl): an r32ui index a pixel (one more than its record,
// kSampledWhole where sampled and not parted, zero where not sampled) and a list of 32-byte
// records after a 16-byte header: the count, then whether this frame marked its sampled pixels.
#include <cstddef>
#include <cstdint>

namespace dof {

constexpr size_t kPixelPartsHeaderBytes = 16;
constexpr size_t kPixelPartsRecordBytes = 32;
constexpr uint32_t kSampledWhole = 0x80000000u;
// For the memory estimate: a record for about one pixel in sixteen (builtin:cubes at 1920x1080,
// f/1, parts 1.3 % of its pixels).
constexpr size_t kPixelPartsEstimatePerPixel = 2;

}  // namespace dof
