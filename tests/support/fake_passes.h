#pragma once
// Pass types that declare slots and do nothing, for compiler tests that need shapes the
// built-in passes do not have (a buffer feeding a texture input, chains, cycles).
#include "graph/graph.h"

namespace dof::test {

// "source": out tex (r32f); "pipe": in tex (r32f) → out tex (r32f); "join": in a, in b →
// out tex; "buffer_source": out buf; "color_pipe": in tex (rgba16f) → out tex (rgba16f).
PassRegistry fakeRegistry();

// A pass that declares `slots` and does nothing when it runs.
std::unique_ptr<Pass> declaringPass(std::vector<SlotDecl> slots);

// Compiles graph JSON text against fakeRegistry(); throws as compileGraph does.
CompiledGraph compileFake(const std::string& json, glm::ivec2 size = {64, 64});

}  // namespace dof::test
