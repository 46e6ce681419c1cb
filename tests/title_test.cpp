// The viewer's window title: graph, lens, shown resource, per-pass times, progress, error.
#include <gtest/gtest.h>

#include "viewer/title.h"

namespace dof::test {
namespace {

TEST(ViewerTitle, NamesTheGraphLensResourceAndTimes) {
  viewer::TitleParts parts;
  parts.graph = "ppll_dof";
  parts.camera.fNumber = 1.4;
  parts.camera.focalLengthMm = 50;
  parts.camera.focusDistanceM = 2.345;
  parts.camera.apertureBlades = 6;
  parts.shown = "depth.linear_depth";
  parts.legend = "r32f, false colour 1 .. 9";
  // A stage is inside its pass: neither summed again nor listed.
  parts.timings = {{"depth", "", 2.25}, {"splat", "", 40.0}, {"splat", "pyramid", 30.0}};
  parts.allocatedBytes = 3 * 1048576 + 524288;
  EXPECT_EQ(viewer::viewerTitle(parts),
            "dofgraph view: ppll_dof | f/1.4 50 mm, focus 2.35 m, blades 6 | depth.linear_depth "
            "(r32f, false colour 1 .. 9) | 42.2 ms: depth 2.2 splat 40.0 | 3.5 MiB");
  parts.refinement = {8, 24};
  parts.error = "g.json: malformed JSON";
  const std::string t = viewer::viewerTitle(parts);
  EXPECT_NE(t.find("| samples 8/24 | ERROR: g.json: malformed JSON"), std::string::npos) << t;
}

}  // namespace
}  // namespace dof::test
