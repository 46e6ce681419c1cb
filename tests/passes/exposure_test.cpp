// exposure (the sample plugin, passes/exposure/): loaded from its shared library, its shader
// found in the plugin's own folder, colour scaled by 2^stops.
#include <gtest/gtest.h>

#include <fstream>

#include "base/text.h"
#include "gl_environment.h"
#include "graph/renderer.h"
#include "pass_harness.h"
#include "render_helpers.h"
#include "test_paths.h"

namespace dof::test {
namespace {

const std::string kPlugin = binaryDir() + "/plugins/exposure_plugin.so";

TEST(ExposurePass, ScalesColourByTwoToTheStopsAndKeepsAlpha) {
  // 2^1.5 = 2.8284271, 2^-2 = 0.25: worked by hand, not read from the pass.
  for (const auto& [stops, gain] : {std::pair{1.5, 2.8284271}, std::pair{-2.0, 0.25}}) {
    PassHarness exposure("exposure", {{"stops", stops}}, {2, 1}, {}, {}, {kPlugin});
    ImageF in{2, 1, {0.1f, 0.2f, 0.3f, 1.0f, 4.0f, 0.0f, 1e-3f, 0.5f}};
    exposure.setTexture("color", in);
    exposure.run();
    const ImageF out = exposure.texture("color_out");
    for (size_t i = 0; i < in.rgba.size(); ++i) {
      const double expected = i % 4 == 3 ? in.rgba[i] : in.rgba[i] * gain;
      EXPECT_NEAR(out.rgba[i], expected, 1e-6 * (1 + expected)) << "stops " << stops << ", " << i;
    }
  }
}

TEST(ExposurePass, RunsThroughAGraphThatNamesThePlugin) {
  // The graph names the plugin relative to itself: a copy beside the built plugin.
  const std::string graph = binaryDir() + "/plugins/exposure_plugin.json";
  std::string text = readTextFile(sourceDir() + "/tests/graphs/exposure_plugin.json");
  const std::string named = "../../build/plugins/exposure_plugin.so";
  text.replace(text.find(named), named.size(), "exposure_plugin.so");
  std::ofstream(graph) << text;

  const ImageF brighter = renderOnce(RenderRequest{.graphPath = graph, .size = {64, 64}});
  // The plugin graph's forward pass takes one sample a pixel: so does this pinhole.
  const ImageF plain = renderOnce(graphRequest("pinhole.json", "builtin:cubes", {64, 64},
                                               {"forward.samples=1", "forward.supersample=1"}));
  double brightest = 0.0;
  for (size_t i = 0; i < plain.rgba.size(); i += 4)
    for (int c = 0; c < 3; ++c) {
      ASSERT_NEAR(brighter.rgba[i + c], 2.0f * plain.rgba[i + c], 1e-5f);  // stops 1
      brightest = std::max<double>(brightest, plain.rgba[i + c]);
    }
  EXPECT_GT(brightest, 0.2);  // the comparison saw real pixels
}

}  // namespace
}  // namespace dof::test
