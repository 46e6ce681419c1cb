#pragma once
// The PPLL node as the passes and tests size and read it. The layout is declared once, in
// shaders/include/ppll_node.h, which the shaders include too.
#include <cstddef>
#include <cstdint>

#include "../../shaders/include/ppll_node.h"

namespace dof {

constexpr size_t kPpllNodeBytes = PPLL_NODE_WORDS * sizeof(uint32_t);
constexpr uint32_t kPpllNullNode = PPLL_NULL_NODE;
static_assert(kPpllNodeBytes == 16, "include/ppll.glsl stores a node as one uvec4");

}  // namespace dof
