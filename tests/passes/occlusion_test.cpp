// occlusion: Phi across a depth step, against eq. (1) worked out on the CPU.
#include <gtest/gtest.h>

#include "pass_harness.h"
#include "test_scenes.h"

namespace dof::test {
namespace {

// Left half at 1 m (nearer than the near limit, CoC 16 px), right half at the 10 m focus.
ImageF depthStep(int w, int h) {
  ImageF d{w, h, std::vector<float>(size_t(w) * h * 4, 1.0f)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) d.at(x, y)[0] = x < w / 2 ? 1.0f : 10.0f;
  return d;
}

// What the pass sees of the scene (it skips the count where the view holds no CoC past the
// threshold): a quad at 1 m over the step's near side, or only the 10 m plane in focus.
Scene stepScene(bool nearSide) {
  std::vector<TestQuad> quads = {{{-50.0f, -50.0f}, {50.0f, 50.0f}, -10.0f, {1, 1, 1}}};
  if (nearSide) quads.push_back({{-1.0f, -1.0f}, {0.0f, 1.0f}, -1.0f, {1, 1, 1}});
  return quadScene(quads);
}

TEST(OcclusionPass, PhiProfileAcrossADepthStep) {
  const int w = 64, h = 16;
  PassHarness pass("occlusion", {{"threshold_px", 8}, {"epsilon", 0.02}, {"taps", 0}}, {w, h},
                   stepScene(true));
  // 100 mm f/1 on a 36 mm, 64 px sensor: CoC(1 m) = 0.1·0.1/10 · 9 · 64/0.036 = 16 px, so the
  // window is ±8 px; the near limit is 6.4 m.
  pass.camera() = originCamera(100, 1, 10);
  ASSERT_NEAR(Lens::of(pass.camera(), w).cocPixels(1.0), 16.0, 1e-9);
  pass.setTexture("linear_depth", depthStep(w, h));
  pass.run();
  EXPECT_EQ(pass.report("skipped_no_blur"), 0.0);
  const ImageF phi = pass.texture("occlusion");
  for (int x = 0; x < w; ++x) {
    double expected = 1.0;  // the far side lies beyond the near limit
    if (x < w / 2) {
      const int lo = std::max(0, x - 8), hi = std::min(w - 1, x + 8);
      const int same = std::min(hi, w / 2 - 1) - lo + 1;
      expected = double(same) / (hi - lo + 1);  // rows cancel: every row is alike
    }
    EXPECT_NEAR(phi.at(x, h / 2)[0], expected, 1e-6) << "x " << x;
  }
  // Concrete points of the profile: 9 of 17 columns at the edge, 16 of 17 eight pixels in.
  EXPECT_NEAR(phi.at(31, 8)[0], 9.0 / 17.0, 1e-6);
  EXPECT_NEAR(phi.at(24, 8)[0], 16.0 / 17.0, 1e-6);
  EXPECT_FLOAT_EQ(phi.at(23, 8)[0], 1.0f);
}

TEST(OcclusionPass, AWideWindowCountedOnStratumCentresIsWithinAStratumOfTheExactCount) {
  // The same step on 256 px: CoC 64, a 65 px window counted on 12 × 12 taps. Across the
  // step, only the stratum holding the edge can be miscounted: |error| ≤ 1/12.
  const int w = 256, h = 16;
  PassHarness pass("occlusion", {{"threshold_px", 8}, {"taps", 12}}, {w, h}, stepScene(true));
  pass.camera() = originCamera(100, 1, 10);
  ASSERT_NEAR(Lens::of(pass.camera(), w).cocPixels(1.0), 64.0, 1e-9);
  pass.setTexture("linear_depth", depthStep(w, h));
  pass.run();
  const ImageF phi = pass.texture("occlusion");
  double worst = 0, sum = 0;
  for (int x = 0; x < w / 2; ++x) {
    const int lo = std::max(0, x - 32), hi = std::min(w - 1, x + 32);
    const double exact = double(std::min(hi, w / 2 - 1) - lo + 1) / (hi - lo + 1);
    const double error = std::abs(phi.at(x, h / 2)[0] - exact);
    worst = std::max(worst, error);
    sum += error;
  }
  EXPECT_LE(worst, 1.0 / 12.0 + 1e-6);
  EXPECT_LT(sum / (w / 2), 0.01);
  EXPECT_FLOAT_EQ(phi.at(w / 2 - 33, 8)[0], 1.0f);  // the window clear of the step
  EXPECT_LT(phi.at(w / 2 - 1, 8)[0], 0.56);         // at the edge, about half
}

TEST(OcclusionPass, SmallCocIsOpaque) {
  PassHarness pass("occlusion", {{"threshold_px", 17}}, {64, 16});
  pass.camera() = originCamera(100, 1, 10);  // CoC 16 < 17: Phi = 1 everywhere
  pass.setTexture("linear_depth", depthStep(64, 16));
  pass.run();
  const ImageF phi = pass.texture("occlusion");
  for (int x = 0; x < 64; ++x) EXPECT_FLOAT_EQ(phi.at(x, 8)[0], 1.0f);
}

TEST(OcclusionPass, AViewWithNoCocPastTheThresholdIsOpaqueWithoutCounting) {
  // The scene holds only the plane in focus (sky 1.8 px): the pass clears Phi to one without
  // reading the depth, whose step would otherwise count 9/17 at its edge.
  PassHarness pass("occlusion", {{"threshold_px", 8}, {"taps", 0}}, {64, 16}, stepScene(false));
  pass.camera() = originCamera(100, 1, 10);
  pass.setTexture("linear_depth", depthStep(64, 16));
  pass.run();
  EXPECT_EQ(pass.report("skipped_no_blur"), 1.0);
  const ImageF phi = pass.texture("occlusion");
  for (int x = 0; x < 64; ++x) EXPECT_FLOAT_EQ(phi.at(x, 8)[0], 1.0f) << x;
}

}  // namespace
}  // namespace dof::test
