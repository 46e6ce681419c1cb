#include "title.h"

#include <iomanip>
#include <sstream>

#include "base/text.h"

namespace dof::viewer {

std::string viewerTitle(const TitleParts& p) {
  std::ostringstream t;
  t << std::fixed << "dofgraph view: " << p.graph << " | f/" << formatNumber(p.camera.fNumber)
    << " " << formatNumber(p.camera.focalLengthMm) << " mm, focus " << std::setprecision(2)
    << p.camera.focusDistanceM << " m, blades " << p.camera.apertureBlades << " | " << p.shown
    << " (" << p.legend << ") |";
  double total = 0.0;
  // Passes alone: their stages are inside them (`--timings` shows those).
  for (const auto& timing : p.timings)
    if (timing.stage.empty()) total += timing.milliseconds;
  t << std::setprecision(1) << " " << total << " ms:";
  for (const auto& timing : p.timings)
    if (timing.stage.empty()) t << " " << timing.pass << " " << timing.milliseconds;
  t << " | " << double(p.allocatedBytes) / 1048576.0 << " MiB";
  if (p.refinement.total > 0) t << " | samples " << p.refinement.done << "/" << p.refinement.total;
  if (!p.shot.empty()) t << " | shot " << p.shot;
  if (!p.error.empty()) t << " | ERROR: " << p.error;
  return t.str();
}

}  // namespace dof::viewer
