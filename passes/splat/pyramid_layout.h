#pragma once
// What the sprite pyramid's two halves (passes/splat/sprite_pyramid.cpp: levels and sprites;
// pyramid_sources.cpp: the coarse sources listed, kept apart and gathered) and their shaders
// share of the cells' buffer.
#include <cstddef>

#include "gl/gl.h"

namespace dof::pyramid {

constexpr int kSourceKinds = 3;         // behind, hidden front, near (shaders/splat/pyramid.glsl)
constexpr size_t kCellBytes = 40;       // cellOffset in shaders/splat/pyramid.glsl
constexpr size_t kBlockStatsBytes = 8;  // shaders/splat/coarse_source.glsl
static_assert(kBlockStatsBytes <= kCellBytes, "a kind's block stats are summed in its cells");
// The coarse sources' list (shaders/splat/coarse_dispatch.glsl) follows the cells in their
// buffer, from an offset any GL's storage buffer alignment divides: a count, then an index a
// source (at most a splat a pixel, estimated as one).
constexpr size_t kCoarseListHeaderBytes = 16;
constexpr size_t kCoarseListAlignment = 256;
constexpr GLuint kCoarseListBinding = 10;
constexpr size_t kCoarseListEstimatePerPixel = 4;

}  // namespace dof::pyramid
