// resolve: each output pixel the mean of the input texels under it; a supersampled graph
// resolves to the output size, and sizes that do not fit are named.
#include <gtest/gtest.h>

#include "base/text.h"
#include "gl_environment.h"
#include "graph/renderer.h"
#include "input_error.h"
#include "pass_harness.h"
#include "render_helpers.h"
#include "test_paths.h"

namespace dof::test {
namespace {

TEST(ResolvePass, EachPixelIsTheMeanOfTheTexelsUnderIt) {
  // A 4×2 input to 2×1: the left pixel averages texels 0, 1, 4, 5, the right 2, 3, 6, 7.
  PassHarness resolve("resolve", nlohmann::json::object(), {2, 1});
  ImageF in{4, 2, std::vector<float>(32)};
  for (int i = 0; i < 8; ++i)
    for (int c = 0; c < 4; ++c) in.rgba[i * 4 + c] = float(i + 1) * (c + 1);
  resolve.setTexture("color", in);
  resolve.run();
  const ImageF out = resolve.texture("resolved");
  ASSERT_EQ(out.width, 2);
  for (int c = 0; c < 4; ++c) {
    EXPECT_FLOAT_EQ(out.at(0, 0)[c], (1 + 2 + 5 + 6) / 4.0f * (c + 1));
    EXPECT_FLOAT_EQ(out.at(1, 0)[c], (3 + 4 + 7 + 8) / 4.0f * (c + 1));
  }
  EXPECT_EQ(resolve.report("factor"), 2.0);
}

TEST(ResolvePass, ASizeThatIsNoWholeMultipleIsNamed) {
  PassHarness resolve("resolve", nlohmann::json::object(), {2, 2});
  resolve.setTexture("color", ImageF{3, 4, std::vector<float>(48, 1.0f)});
  EXPECT_NE(
      inputErrorOf([&] { resolve.run(); }).find("the input is 3x4, not a whole multiple of 2x2"),
      std::string::npos);
}

TEST(ResolvePass, TheSupersampledGraphRendersEveryPassAtTwiceTheSize) {
  Renderer renderer(inspectableRequest("ppll_dof_ss2.json", "builtin:cubes", {48, 32}), gl());
  renderer.render();
  const CompiledGraph& g = renderer.graph();
  const VirtualResource& depth = g.resources[g.resourceOf({"depth", "linear_depth"})];
  EXPECT_EQ(g.size, glm::ivec2(48, 32) + 2 * renderer.camera().overscanPx);
  EXPECT_EQ(depth.width, 2 * g.size.x);
  EXPECT_EQ(depth.height, 2 * g.size.y);
  const ImageF out = renderer.output();
  EXPECT_EQ(out.width, 48);
  EXPECT_EQ(out.height, 32);
  // The resolved image is the 2×2 mean of the supersampled one.
  const ImageF full = renderer.cropped(
      readTexture(renderer.executor().resource(g.resourceOf({"normalize", "color"}))));
  ASSERT_EQ(full.width, 96);
  for (const auto& [x, y] : {std::pair{10, 10}, {24, 16}, {40, 5}})
    for (int c = 0; c < 3; ++c) {
      const float mean = (full.at(2 * x, 2 * y)[c] + full.at(2 * x + 1, 2 * y)[c] +
                          full.at(2 * x, 2 * y + 1)[c] + full.at(2 * x + 1, 2 * y + 1)[c]) /
                         4.0f;
      EXPECT_NEAR(out.at(x, y)[c], mean, 1e-5f) << x << "," << y;
    }
}

TEST(ResolvePass, AScaleMismatchBetweenPassesIsNamed) {
  // normalize at scale 1 fed by a splat at scale 2: the message names the pass, the slot and
  // both sizes.
  std::string text = readTextFile(graphFile("ppll_dof_ss2.json"));
  const std::string from = R"({"name": "normalize", "type": "normalize", "scale": 2})";
  text.replace(text.find(from), from.size(), R"({"name": "normalize", "type": "normalize"})");
  const std::string error = inputErrorOf([&] {
    PassRegistry registry = PassRegistry::withBuiltins();
    compileGraph(parseGraphText(text, "ss.json"), registry, {{48, 32}});
  });
  EXPECT_NE(error.find("ss.json: pass 'normalize': field 'accum': 'splat.accum' is 96x64 but this "
                       "pass renders at 48x32"),
            std::string::npos)
      << error;
}

}  // namespace
}  // namespace dof::test
