// coc: the shader's signed CoC against the CPU lens (core/lens), for the thin lens and the
// linear model, the sky included.
#include <gtest/gtest.h>

#include "lens/lens_uniforms.h"
#include "pass_harness.h"
#include "test_scenes.h"

namespace dof::test {
namespace {

const float kDepths[8] = {0.5f, 1.0f, 2.5f, 3.0f, 5.0f, 7.0f, 40.0f, kSkyDepth};

ImageF depthRow() {
  ImageF d{8, 1, std::vector<float>(8 * 4, 0.0f)};
  for (int x = 0; x < 8; ++x) d.at(x, 0)[0] = kDepths[x];
  return d;
}

TEST(CocPass, ThinLensMatchesTheLensMath) {
  PassHarness pass("coc", {{"max_coc_px", 512}}, {8, 1});
  pass.camera() = originCamera(50, 2, 5);  // 8 px wide: CoC(∞) = 0.025·0.05/5 · 8/0.036
  pass.setTexture("linear_depth", depthRow());
  pass.run();
  const ImageF coc = pass.texture("coc");
  const Lens lens = Lens::of(pass.camera(), 8);
  for (int x = 0; x < 7; ++x)
    EXPECT_NEAR(coc.at(x, 0)[0], lens.signedCocPixels(kDepths[x]), 1e-5) << kDepths[x];
  EXPECT_NEAR(coc.at(0, 0)[0], -0.5, 1e-5);  // 0.025·0.05·4.5/(0.5·5) m · 8/0.036 m
  EXPECT_NEAR(coc.at(7, 0)[0], lens.cocPixelsAtInfinity(), 1e-5);
  EXPECT_FLOAT_EQ(coc.at(4, 0)[0], 0.0f);
}

TEST(CocPass, LinearModelAndTheClamp) {
  PassHarness pass("coc", {{"max_coc_px", 20}}, {8, 1});
  pass.camera() = originCamera(50, 2, 5);
  pass.camera().cocModel = CocModel::Linear;
  // Full near blur at 1 m, none from 3 to 6 m, full far at 10 m: 2.5 % of 1000 px = 25 px,
  // clamped to 20.
  pass.camera().linearCoc = {.nearEndM = 1,
                             .nearStartM = 3,
                             .farStartM = 6,
                             .farEndM = 10,
                             .maxCocPercent = 2.5 * 1000 / 8};
  pass.setTexture("linear_depth", depthRow());
  pass.run();
  const ImageF coc = pass.texture("coc");
  const float expected[8] = {-20, -20, -6.25f, 0, 0, 6.25f, 20, 20};
  for (int x = 0; x < 8; ++x) EXPECT_NEAR(coc.at(x, 0)[0], expected[x], 1e-4) << kDepths[x];
}

}  // namespace
}  // namespace dof::test
