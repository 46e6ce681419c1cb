#pragma once
// The viewer's window title: the graph, the lens, what is shown and how long the last run's
// passes took, so the numbers stay in sight while the picture changes.
#include <string>
#include <vector>

#include "graph/executor.h"
#include "lens/lens.h"

namespace dof::viewer {

struct TitleParts {
  std::string graph;
  Camera camera;
  std::string shown;   // the displayed resource
  std::string legend;  // how to read it
  std::vector<PassTiming> timings;
  size_t allocatedBytes = 0;  // the graph's GL memory
  Refinement refinement;
  std::string error;  // a broken edit's message, or empty
  std::string shot;   // where a shot plays: its time and frame
};

std::string viewerTitle(const TitleParts& parts);

}  // namespace dof::viewer
