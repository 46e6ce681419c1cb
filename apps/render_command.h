#pragma once
// dofgraph render: one frame of a graph to an image, with what a learning pipeline takes
// beside it (the AOVs, the lens as JSON) and, asked, the timings and memory of every pass.
#include <optional>
#include <string>

#include "graph/renderer.h"

namespace dof {

struct RenderOptions {
  std::string out;
  bool timings = false;
  bool verbose = false;
  std::optional<int> device;
  std::string aovs;         // "depth,coc": each written beside `out` as OUT.NAME.exr
  std::string lensJson;     // where set, the lens and camera as rendered
  std::string shot;         // where set, every frame of this shot file (shot_command.h)
  std::string frames;       // with a shot, "A:B"
  double maxMemoryMib = 0;  // where > 0, a frame whose memory estimate passes it is refused
};

// The path of AOV `name` beside `out`: x.png → x.NAME.exr.
std::string aovPath(const std::string& out, const std::string& name);

int runRender(const RenderRequest& request, const RenderOptions& options);

}  // namespace dof
