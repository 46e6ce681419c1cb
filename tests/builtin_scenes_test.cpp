// The built-in scenes are what their descriptions promise: the depths and CoCs a test or a
// benchmark relies on, worked out from the thin-lens formula.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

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

TEST(BuiltinScenes, TheLightsLieFarBehindAPortraitsFocus) {
  const Scene scene = makeBuiltinScene("lights");
  const Camera camera = resolveCamera(nlohmann::json{{"f_number", 1.4}}, scene, {256, 256}, {});
  EXPECT_NEAR(camera.focalLengthMm, 85.0, 1e-9);  // from the scene's field of view
  EXPECT_EQ(camera.focusDistanceM, 1.5);
  const auto [nearest, farthest] = depthRange(scene);
  EXPECT_NEAR(nearest, 1.5 - 0.035 * (std::cos(0.5) + std::sin(0.5)), 1e-4);  // the block's edge
  EXPECT_NEAR(farthest, 12.0, 1e-4);                                          // the wall
  // Every light (an emitter) lies 6 to 10 m away, give or take its own size (4 cm at 10 m).
  for (const DrawRange& draw : scene.draws) {
    if (scene.materials[size_t(draw.material)].emissive == glm::vec3(0.0f)) continue;
    for (uint32_t i = draw.firstIndex; i < draw.firstIndex + draw.indexCount; ++i) {
      const double z = -double(scene.vertices[scene.indices[i]].position.z);
      EXPECT_GT(z, 5.98);
      EXPECT_LT(z, 10.03);
    }
  }
  // 85 mm f/1.4 on 36 mm at 256 px, focused at 1.5 m: A·f/Zf·W/S·|z − Zf|/z =
  // 0.06071·0.085/1.5·7111·|z − 1.5|/z: the lights 18.35 px (6 m) to 20.80 (10 m), the wall
  // behind them 21.41: the portrait case, a background blurred past 20 px.
  const Lens lens = Lens::of(camera, 256);
  EXPECT_NEAR(lens.cocPixels(6.0), 18.35, 0.01);
  EXPECT_NEAR(lens.cocPixels(10.0), 20.80, 0.01);
  EXPECT_NEAR(lens.cocPixels(12.0), 21.41, 0.01);
}

TEST(BuiltinScenes, TheRowsStandAcrossTheFocusZone) {
  const Scene scene = makeBuiltinScene("rows");
  const Camera camera = resolveCamera(nlohmann::json{{"f_number", 1.4}}, scene, {256, 256}, {});
  EXPECT_EQ(camera.focusDistanceM, 2.0);
  const auto [nearest, farthest] = depthRange(scene);
  // The nearest row's cubes at 1.5 m (half a side 0.0105 m, turned), the farthest's at 8 m.
  EXPECT_GT(nearest, 1.5 - 0.0105 * std::sqrt(2.0) - 1e-4);
  EXPECT_LT(nearest, 1.5 - 0.0105 + 1e-4);
  EXPECT_GT(farthest, 8.0 + 0.056 - 1e-4);
  EXPECT_LT(farthest, 8.0 + 0.056 * std::sqrt(2.0) + 1e-4);
  // 50 mm f/1.4 on 36 mm at 256 px, focused at 2 m: A·f/Zf·W/S·|z − Zf|/z =
  // 0.03571·0.05/2·7111·|z − 2|/z: 2.116 px at 1.5 m, 4.762 at 8 m, the sky 6.349.
  const Lens lens = Lens::of(camera, 256);
  EXPECT_NEAR(lens.cocPixels(1.5), 2.116, 0.001);
  EXPECT_NEAR(lens.cocPixels(8.0), 4.762, 0.001);
  EXPECT_NEAR(lens.cocPixels(1e30), 6.349, 0.001);
}

}  // namespace
}  // namespace dof::test
