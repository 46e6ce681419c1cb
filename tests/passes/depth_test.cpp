// depth: planar view depth and the reversed-Z depth buffer of planes at known distances,
// against the values worked out by hand from the projection (core/lens/lens.h).
#include <gtest/gtest.h>

#include "lens/lens_uniforms.h"
#include "pass_harness.h"
#include "test_scenes.h"

namespace dof::test {
namespace {

// Reversed Z, zero to one: window depth n(f − z) / ((f − n) z), 1 at the near plane, 0 at the
// far plane.
double windowDepth(double z, double n, double f) {
  return n * (f - z) / ((f - n) * z);
}

TEST(DepthPass, PlanesAtKnownDistancesGiveTheirPlanarDepth) {
  // A wall 3.5 m away over the whole view, a smaller plate 2 m away in front of its centre.
  // 50 mm on 36 mm: at 2 m the view is 2·2·18/50 = 1.44 m wide, so the plate's ±0.18 m covers
  // the middle quarter of the image (pixels 24 to 39 of 64).
  const Scene scene = quadScene({{{-5.0f, -5.0f}, {5.0f, 5.0f}, -3.5f, {1, 1, 1}},
                                 {{-0.18f, -0.18f}, {0.18f, 0.18f}, -2.0f, {1, 0, 0}}});
  PassHarness depth("depth", nlohmann::json::object(), {64, 64}, scene);
  depth.camera() = originCamera(50, 2, 3);  // near 0.1, far 100
  depth.run();
  const ImageF z = depth.texture("linear_depth");
  const ImageF window = depth.texture("depth");
  for (const auto& [x, y] : {std::pair{0, 0}, {63, 63}, {10, 50}, {23, 32}}) {
    EXPECT_NEAR(z.at(x, y)[0], 3.5f, 1e-5f) << x << "," << y;  // planar: the same at the edge
    EXPECT_NEAR(window.at(x, y)[0], windowDepth(3.5, 0.1, 100), 1e-7) << x << "," << y;
  }
  for (const auto& [x, y] : {std::pair{32, 32}, {25, 25}, {38, 38}}) {
    EXPECT_NEAR(z.at(x, y)[0], 2.0f, 1e-5f) << x << "," << y;  // the nearer plane wins
    EXPECT_NEAR(window.at(x, y)[0], windowDepth(2.0, 0.1, 100), 1e-7) << x << "," << y;
  }
}

TEST(DepthPass, WhereNothingIsTheSkyDepthAndTheFarPlane) {
  const Scene scene = quadScene({{{-0.1f, -0.1f}, {0.1f, 0.1f}, -1.0f, {1, 1, 1}}});
  PassHarness depth("depth", nlohmann::json::object(), {32, 32}, scene);
  depth.camera() = originCamera(50, 2, 3);
  depth.run();
  const ImageF z = depth.texture("linear_depth");
  const ImageF window = depth.texture("depth");
  EXPECT_EQ(z.at(0, 0)[0], kSkyDepth);  // finite, so no resource holds an Inf
  EXPECT_EQ(window.at(0, 0)[0], 0.0f);
  EXPECT_NEAR(z.at(16, 16)[0], 1.0f, 1e-6f);
  EXPECT_NEAR(window.at(16, 16)[0], windowDepth(1.0, 0.1, 100), 1e-7);
}

}  // namespace
}  // namespace dof::test
