// The viewer's camera controls: orbit keeps the distance to the target, pan moves by the
// metres a pixel spans there, dolly by 15% a step; the lens steps in full stops and common
// focal lengths.
#include <gtest/gtest.h>

#include <glm/gtc/constants.hpp>

#include "viewer/camera_controls.h"

namespace dof::test {
namespace {

using viewer::dolly;
using viewer::orbit;
using viewer::pan;

Camera frontCamera() {
  Camera c;
  c.position = {0.0, 0.0, 5.0};
  c.target = {0.0, 0.0, 0.0};
  c.up = {0.0, 1.0, 0.0};
  c.focalLengthMm = 36.0;  // image width at distance d: d·36/36 = d
  c.sensorWidthMm = 36.0;
  return c;
}

void expectNear(glm::dvec3 a, glm::dvec3 b, double tolerance = 1e-9) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(CameraControls, OrbitTurnsAboutTheTargetAtTheSameDistance) {
  const Camera quarter = orbit(frontCamera(), glm::half_pi<double>(), 0.0);
  expectNear(quarter.position, {5.0, 0.0, 0.0});
  expectNear(quarter.target, {0.0, 0.0, 0.0});
  const Camera above = orbit(frontCamera(), 0.0, glm::radians(30.0));
  EXPECT_NEAR(glm::length(above.position), 5.0, 1e-9);
  EXPECT_NEAR(above.position.y, 5.0 * std::sin(glm::radians(30.0)), 1e-9);
}

TEST(CameraControls, OrbitStopsADegreeShortOfThePole) {
  const Camera top = orbit(frontCamera(), 0.0, glm::pi<double>());
  EXPECT_NEAR(glm::length(top.position), 5.0, 1e-9);
  const double angle = std::acos(top.position.y / 5.0);
  EXPECT_NEAR(glm::degrees(angle), 1.0, 1e-6);
  EXPECT_TRUE(std::isfinite(orbit(top, 0.3, 0.5).position.x));
}

TEST(CameraControls, PanFollowsTheDragAtTheTargetsDistance) {
  // 100 px of a 200 px wide image at 5 m, where the image spans 5 m: 2.5 m.
  const Camera moved = pan(frontCamera(), {100.0, 0.0}, {200, 100});
  expectNear(moved.target, {-2.5, 0.0, 0.0});
  expectNear(moved.position, {-2.5, 0.0, 5.0});
  const Camera down = pan(frontCamera(), {0.0, 40.0}, {200, 100});
  expectNear(down.target, {0.0, 1.0, 0.0});  // a drag down moves the view up over the scene
}

TEST(CameraControls, DollyMovesFifteenPercentAStepAndNeverThroughTheTarget) {
  EXPECT_NEAR(glm::length(dolly(frontCamera(), 1.0).position), 4.25, 1e-12);
  EXPECT_NEAR(glm::length(dolly(frontCamera(), -2.0).position), 5.0 / (0.85 * 0.85), 1e-12);
  const Camera close = dolly(frontCamera(), 1e6);
  EXPECT_GT(close.position.z, 0.0);
  EXPECT_EQ(dolly(frontCamera(), 3.0).focusDistanceM, frontCamera().focusDistanceM);
}

TEST(CameraControls, LensStepsInFullStopsAndCommonFocalLengths) {
  EXPECT_EQ(viewer::stepFNumber(2.8, 1), 4.0);
  EXPECT_EQ(viewer::stepFNumber(2.8, -1), 2.0);
  EXPECT_EQ(viewer::stepFNumber(3.0, 1), 4.0);  // off the scale: the next stop
  EXPECT_EQ(viewer::stepFNumber(3.0, -1), 2.8);
  EXPECT_EQ(viewer::stepFNumber(64, 1), 64.0);  // the ends hold
  EXPECT_EQ(viewer::stepFNumber(0.7, -1), 0.7);
  EXPECT_EQ(viewer::stepFocalLength(50, 1), 70.0);
  EXPECT_EQ(viewer::stepFocalLength(50, -1), 35.0);
  EXPECT_EQ(viewer::stepFocalLength(1000, 1), 1000.0);
  EXPECT_EQ(viewer::nextBlades(0), 5);
  EXPECT_EQ(viewer::nextBlades(5), 6);
  EXPECT_EQ(viewer::nextBlades(6), 8);
  EXPECT_EQ(viewer::nextBlades(8), 0);
  EXPECT_EQ(viewer::nextBlades(7), 0);
}

}  // namespace
}  // namespace dof::test
