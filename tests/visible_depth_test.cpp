// The planar depths a view can see of a scene, draw by draw: what forward uses to tell a frame
// wholly in focus or wholly blurred.
#include <gtest/gtest.h>

#include "scene/visible_depth.h"
#include "test_scenes.h"

namespace dof::test {
namespace {

TEST(VisibleDepth, BoxesInTheFrustumCountTheRestDoNot) {
  // 50 mm on 36 mm: the frustum's half-width is 0.36 of the depth. Quads at 2 and 5 m in view;
  // one at 1 m far off to the side (x 3 to 4 m: outside), one behind the camera.
  const Scene scene = quadScene({{{-0.3f, -0.3f}, {0.3f, 0.3f}, -2.0f, {1, 0, 0}},
                                 {{-1.0f, -1.0f}, {1.0f, 1.0f}, -5.0f, {0, 1, 0}},
                                 {{3.0f, -0.1f}, {4.0f, 0.1f}, -1.0f, {0, 0, 1}},
                                 {{-0.3f, -0.3f}, {0.3f, 0.3f}, 2.0f, {1, 1, 1}}});
  // The boxes come from the scene, computed once with its bounds.
  EXPECT_EQ(scene.draws[1].boxMin, glm::vec3(-1.0f, -1.0f, -5.0f));
  EXPECT_EQ(scene.draws[1].boxMax, glm::vec3(1.0f, 1.0f, -5.0f));
  const Camera camera = originCamera(50, 2, 3);
  const DepthRange seen = visibleDepthRange(scene, viewUniformsFor(camera, {64, 64}), 0.1);
  ASSERT_TRUE(seen.any);
  EXPECT_NEAR(seen.nearest, 2.0, 1e-5);
  EXPECT_NEAR(seen.farthest, 5.0, 1e-5);
  // Looking the other way only the quad at z = +2 is seen.
  Camera back = camera;
  back.target = {0.0, 0.0, 10.0};
  const DepthRange behind = visibleDepthRange(scene, viewUniformsFor(back, {64, 64}), 0.1);
  ASSERT_TRUE(behind.any);
  EXPECT_NEAR(behind.nearest, 2.0, 1e-5);
  EXPECT_NEAR(behind.farthest, 2.0, 1e-5);
}

TEST(VisibleDepth, NothingInViewIsNothing) {
  const Scene scene = quadScene({{{-0.3f, -0.3f}, {0.3f, 0.3f}, 2.0f, {1, 0, 0}}});
  EXPECT_FALSE(
      visibleDepthRange(scene, viewUniformsFor(originCamera(50, 2, 3), {64, 64}), 0.1).any);
}

}  // namespace
}  // namespace dof::test
