#include "memory_check.h"

#include <iomanip>
#include <sstream>

#include "base/error.h"

namespace dof {

std::string describeEstimate(const MemoryEstimate& estimate, int decimals) {
  const double mib = 1048576.0;
  std::ostringstream s;
  s << std::fixed << std::setprecision(decimals) << estimate.total() / mib << " MiB ("
    << estimate.plannedBytes / mib << " planned, " << estimate.runSizedBytes / mib
    << " for buffers sized as the frame runs)";
  return s.str();
}

void checkMemoryEstimate(const MemoryEstimate& estimate, glm::ivec2 size, double maxMiB,
                         const GlInfo& gl) {
  const double mib = 1048576.0, need = double(estimate.total()) / mib;
  const double free = double(gl.freeMemoryBytes) / mib;
  const bool overUser = maxMiB > 0 && need > maxMiB;
  const bool overFree = gl.freeMemoryBytes > 0 && need > free;
  if (!overUser && !overFree) return;
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << "--size " << size.x << "x" << size.y
    << ": the graph's memory estimate is " << describeEstimate(estimate, 1) << ", past ";
  if (overUser && (!overFree || maxMiB <= free))
    s << "--max-memory-mib " << maxMiB;
  else
    s << "the " << free << " MiB " << gl.renderer << " reports free";
  s << ": render smaller, or with a graph that takes less";
  throw InputError(s.str());
}

}  // namespace dof
