#pragma once
// render's check, before the graph makes anything: a frame whose memory estimate passes
// --max-memory-mib, or what the GL implementation reports free where it reports it, is refused
// with the size, the estimate and the limit named.
#include <glm/glm.hpp>
#include <string>

#include "gl/context.h"
#include "graph/executor.h"

namespace dof {

// "N MiB (P planned, R for buffers sized as the frame runs)", `decimals` after the point.
std::string describeEstimate(const MemoryEstimate& estimate, int decimals);

// `maxMiB` 0: no limit of the user's. Throws InputError where the estimate passes a limit.
void checkMemoryEstimate(const MemoryEstimate& estimate, glm::ivec2 size, double maxMiB,
                         const GlInfo& gl);

}  // namespace dof
