// The built-in scenes are what their descriptions promise: the depths and CoCs a test or a
// benchmark relies on, worked out from the thin-lens formula.
#include <gtest/gtest.h>

#include <algorithm>

#include "lens/lens.h"
#include "scene/scene.h"
#include "scene/view_settings.h"

namespace dof::test {
namespace {

// Planar depths of the scene's vertices from its own camera, nearest and farthest.
std::pair<double, double> depthRange(const Scene& scene) {
  const glm::dvec3 eye = scene.camera->position;
  const glm::dvec3 forward = glm::normalize(scene.camera->target - eye);
  double nearest = 1e30, farthest = 0;
  for (const Vertex& v : scene.vertices) {
    const double z = glm::dot(glm::dvec3(v.position) - eye, forward);
    nearest = std::min(nearest, z);
    farthest = std::max(farthest, z);
  }
  return {nearest, farthest};
}

TEST(BuiltinScenes, TheForegroundLiesWhollyInFrontOfTheFocusPlane) {
  const Scene scene = makeBuiltinScene("foreground");
  ASSERT_TRUE(scene.camera && scene.camera->focusDistanceM);
  const auto [nearest, farthest] = depthRange(scene);
  EXPECT_GT(nearest, 0.8);
  EXPECT_LT(farthest, *scene.camera->focusDistanceM);  // the backdrop too: 28 m < 30 m
  EXPECT_NEAR(farthest, 28.0, 1e-4);
}

TEST(BuiltinScenes, TheFenceBarsBlurPastTheirWidthOverAWallInFocus) {
  const Scene scene = makeBuiltinScene("fence");
  Camera camera = resolveCamera(nlohmann::json{{"f_number", 1.8}}, scene, {512, 512}, {});
  EXPECT_EQ(camera.focusDistanceM, 4.0);
  const auto [nearest, farthest] = depthRange(scene);
  EXPECT_NEAR(nearest, 0.595, 1e-4);  // the front of the 1 cm bars at 0.6 m
  EXPECT_NEAR(farthest, 4.0, 1e-4);   // the wall, in focus
  // 50 mm f/1.8 on 36 mm at 512 px: A·f/Zf·W/S·|z − Zf|/z = 0.02778·0.05/4·14222·5.667 = 28 px
  // at 0.6 m, where a 1 cm bar is 0.01/(0.6·0.036/0.05)·512 = 11.9 px wide.
  const Lens lens = Lens::of(camera, 512);
  EXPECT_NEAR(lens.cocPixels(0.6), 28.0, 0.05);
  EXPECT_LT(lens.cocPixels(4.0), 1e-9);
}

}  // namespace
}  // namespace dof::test
