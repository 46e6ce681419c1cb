#pragma once
// The pixels forward parts by their samples' CoC, as ppll_sort and splat read them
// (shaders/include/pixel_parts.glsl): an r32ui index a pixel (one more than its record, zero
// where not parted) and a list of 32-byte records after a 16-byte header whose first word is
// the count.
#include <cstddef>

namespace dof {

constexpr size_t kPixelPartsHeaderBytes = 16;
constexpr size_t kPixelPartsRecordBytes = 32;
// For the memory estimate: a record for about one pixel in sixteen (builtin:cubes at 1920x1080,
// f/1, parts 1.3 % of its pixels).
constexpr size_t kPixelPartsEstimatePerPixel = 2;

}  // namespace dof
