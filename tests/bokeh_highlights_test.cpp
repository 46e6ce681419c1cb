// Bokeh highlights end to end: small bright lights far behind the focus come out of the default
// graph as the exact splat draws them (their own disc, rim and shape), against the accumulation
// reference at 256², round and with six blades.
#include <gtest/gtest.h>

#include <iostream>

#include "gl_environment.h"
#include "image/metrics.h"
#include "render_helpers.h"

namespace dof::test {
namespace {

ImageF renderAt(const std::string& graph, const std::string& scene,
                std::vector<std::string> overrides) {
  return renderOnce(graphRequest(graph, scene, {256, 256}, std::move(overrides)));
}

ImageF reference(const std::string& scene, std::vector<std::string> overrides) {
  overrides.insert(overrides.end(), {"accumulation.samples=512", "accumulation.progress=false"});
  return renderAt("accumulation.json", scene, std::move(overrides));
}

struct Highlights {
  const char* scene;
  const char* fNumber;
  double floorDb;
};

class HighlightsAgainstReference : public ::testing::TestWithParam<Highlights> {};

// builtin:lights (85 mm, f/1.4, lights before a dim wall: CoC up to 21 px) and builtin:bokeh
// (the default graph's f/1: up to 18 px). Measured 33.00 and 35.09 dB, the exact splat 33.05
// and 35.09; before highlights were kept apart and merged sprites placed by their light, 30.58
// and 32.30. The floors sit half a dB under.
TEST_P(HighlightsAgainstReference, TheDefaultGraphDrawsThemAsTheExactSplat) {
  const std::string scene = std::string("builtin:") + GetParam().scene;
  const std::vector<std::string> camera = {std::string("camera.f_number=") + GetParam().fNumber};
  const ImageF truth = reference(scene, camera);
  std::vector<std::string> exactSplat = camera;
  // At the 32 bits its sums need at every CoC (the default graph's 16 hold the pyramid's).
  for (const char* set :
       {"splat.spread=exact", "splat.format=rgba32f", "splat.focus_format=rgba32f"})
    exactSplat.push_back(set);
  const double pyramid = compareImages(renderAt("ppll_dof.json", scene, camera), truth).psnr;
  const double exact = compareImages(renderAt("ppll_dof.json", scene, exactSplat), truth).psnr;
  std::cout << scene << ": default " << pyramid << " dB, exact splat " << exact << " dB\n";
  EXPECT_GT(pyramid, GetParam().floorDb);
  EXPECT_GT(pyramid, exact - 0.5);
}

INSTANTIATE_TEST_SUITE_P(BuiltinScenes, HighlightsAgainstReference,
                         ::testing::Values(Highlights{"lights", "1.4", 32.5},
                                           Highlights{"bokeh", "1", 34.5}),
                         [](const auto& test) { return std::string(test.param.scene); });

TEST(BokehHighlights, ABladedAperturesLightsAreBladed) {
  // Six blades: the default graph's lights are nearer the six-bladed reference than the round
  // one by more than 2 dB (measured 33.05 against 30.35; merged by block they were nearer the
  // round one, 30.29 against 30.70).
  const std::vector<std::string> lens = {"camera.f_number=1.4", "camera.aperture_blades=6"};
  const ImageF bladed = reference("builtin:lights", lens);
  const ImageF round = reference("builtin:lights", {"camera.f_number=1.4"});
  const ImageF image = renderAt("ppll_dof.json", "builtin:lights", lens);
  const double toBladed = compareImages(image, bladed).psnr;
  const double toRound = compareImages(image, round).psnr;
  std::cout << "six blades: " << toBladed << " dB to the bladed reference, " << toRound
            << " dB to the round one\n";
  EXPECT_GT(toBladed, toRound + 2.0);
}

}  // namespace
}  // namespace dof::test
