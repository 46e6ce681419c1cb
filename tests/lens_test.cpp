// Lens math against values worked by hand: f = 50 mm, N = 2 (A = 25 mm), Zf = 5 m,
// S = 36 mm, W = 1000 px, so one pixel is c = 36 µm on the sensor.
#include <gtest/gtest.h>

#include <cmath>

#include "input_error.h"
#include "lens/lens.h"
#include "scene/scene.h"
#include "scene/view_settings.h"

namespace dof {
namespace {

Lens handLens(CocModel model = CocModel::Physical) {
  Camera c;
  c.focalLengthMm = 50;
  c.fNumber = 2;
  c.focusDistanceM = 5;
  c.sensorWidthMm = 36;
  c.cocModel = model;
  return Lens::of(c, 1000);
}

TEST(Lens, CircleOfConfusion) {
  const Lens lens = handLens();
  // 0.025 · 0.05 · |10 − 5| / (10 · 5) = 1.25e-4 m; × 1000 / 0.036 = 3.47222 px
  EXPECT_NEAR(lens.cocPixels(10.0), 3.472222, 1e-5);
  // 0.025 · 0.05 · 3 / (2 · 5) = 3.75e-4 m → 10.41667 px
  EXPECT_NEAR(lens.cocPixels(2.0), 10.416667, 1e-5);
  EXPECT_DOUBLE_EQ(lens.cocPixels(5.0), 0.0);
  // Z → ∞: A·f/Zf = 2.5e-4 m → 6.94444 px, finite
  EXPECT_NEAR(lens.cocPixelsAtInfinity(), 6.944444, 1e-5);
  EXPECT_NEAR(lens.cocPixels(kInfinity), 6.944444, 1e-5);
  EXPECT_NEAR(lens.cocPixels(1e12), 6.944444, 1e-5);
}

TEST(Lens, OverscanWidensTheSensorNotThePixel) {
  Camera c;
  c.focalLengthMm = 50;
  c.fNumber = 2;
  c.focusDistanceM = 5;
  c.overscanPx = 100;
  const Camera wide = overscanned(c, {1000, 500});
  EXPECT_EQ(overscannedSize(c, {1000, 500}), glm::ivec2(1200, 700));
  EXPECT_DOUBLE_EQ(wide.sensorWidthMm, 36.0 * 1.2);
  EXPECT_EQ(wide.overscanPx, 0);
  // A CoC is as many pixels on the widened image as on the frame (hand lens: 3.47222 at 10 m) …
  EXPECT_NEAR(Lens::of(wide, 1200).cocPixels(10.0), 3.472222, 1e-5);
  // … the linear model's full blur too, a share of the frame's width (2.5 % of 1000 px).
  c.cocModel = CocModel::Linear;
  EXPECT_DOUBLE_EQ(Lens::of(overscanned(c, {1000, 500}), 1200).linearMaxCocPixels(), 25.0);
  // The frame's corner pixel looks where it did: the projection is the frame's, scaled.
  const glm::dmat4 frame = projectionMatrix(c, 2.0),
                   widened = projectionMatrix(wide, 1200.0 / 700.0);
  EXPECT_NEAR(widened[0][0] * 1200.0, frame[0][0] * 1000.0, 1e-9);
  EXPECT_NEAR(widened[1][1] * 700.0, frame[1][1] * 500.0, 1e-9);
}

TEST(Lens, AutomaticOverscanCoversTheSplatsThatReachTheFrameUpToA32ndOfTheWidthEven) {
  Scene none;  // nothing but the background: its CoC at infinity is the largest
  auto overscan = [&](const char* f, Scene& scene) {
    const std::string block =
        std::string(R"({"position": [0, 0, 5], "target": [0, 0, 0], "focal_length_mm": 50, )") +
        R"("focus_distance_m": 5, "overscan_px": "auto", "f_number": )" + f + "}";
    return resolveCamera(nlohmann::json::parse(block), scene, {1000, 500}, {}).overscanPx;
  };
  // A splat of radius R centred k + ½ px past the edge reaches the frame where R > k + ½; the
  // margin rounded up to even.
  EXPECT_EQ(overscan("2", none), 4);     // CoC at infinity 6.944 px: R 3.47, k up to 2: 3
  EXPECT_EQ(overscan("0.5", none), 14);  // 27.78 px: R 13.89
  EXPECT_EQ(overscan("0.1", none), 32);  // 138.9 px: held to 1000 / 32 = 31.25: 32
  EXPECT_EQ(overscan("1.9", none), 4);   // 7.31 px: R 3.65: 4
  EXPECT_EQ(overscan("1e6", none), 0);   // 1.4e-5 px reaches nothing
  // A triangle 1 m from the lens at f/2: its CoC, 0.025 · 0.05 · 4 / 5 m · 1000 / 0.036 px.
  Scene near;
  for (glm::vec3 p : {glm::vec3(0, 0, 4), glm::vec3(1, 0, 4), glm::vec3(0, 1, 4)})
    near.vertices.push_back({.position = p, .normal = {}, .uv = {}, .tangent = {}});
  near.indices = {0, 1, 2};
  near.computeBounds();
  EXPECT_EQ(overscan("2", near), 14);  // 27.78 px
}

TEST(Lens, ThesisModelIsLargerByZfOverZfMinusF) {
  const Lens thesis = handLens(CocModel::Thesis);
  // 1.25e-4 · 5 / 4.95 m → 3.50729 px
  EXPECT_NEAR(thesis.cocPixels(10.0), 3.507295, 1e-5);
  EXPECT_NEAR(thesis.cocPixels(10.0) / handLens().cocPixels(10.0), 5.0 / 4.95, 1e-12);
}

TEST(Lens, HyperfocalAndLimits) {
  const Lens lens = handLens();
  // H = 0.05² / (2 · 3.6e-5) + 0.05 = 34.72222 + 0.05
  EXPECT_NEAR(lens.hyperfocal(), 34.772222, 1e-5);
  // near = 5 · 34.72222 / (34.77222 + 5 − 0.1) = 4.376140
  EXPECT_NEAR(lens.nearLimit(), 4.376140, 1e-5);
  // far = 5 · 34.72222 / (34.77222 − 5) = 5.831313
  EXPECT_NEAR(lens.farLimit(), 5.831313, 1e-5);
  // At the limits the CoC is about one pixel.
  EXPECT_NEAR(lens.cocPixels(lens.nearLimit()), 1.0, 0.02);
  EXPECT_NEAR(lens.cocPixels(lens.farLimit()), 1.0, 0.02);
  Camera far;
  far.focalLengthMm = 50;
  far.fNumber = 2;
  far.focusDistanceM = 40;  // beyond H: sharp to infinity
  EXPECT_TRUE(std::isinf(Lens::of(far, 1000).farLimit()));
}

TEST(Lens, FieldOfViewFromSensorWidth) {
  // 2·atan(36 / 100) = 39.5978°
  EXPECT_NEAR(handLens().horizontalFovRad() * 180.0 / M_PI, 39.597752, 1e-5);
}

TEST(Lens, ReversedZDepthRoundTrips) {
  Camera c;
  c.nearM = 1e-3;
  c.farM = 1e5;
  const glm::dmat4 p = projectionMatrix(c, 1.0);
  for (double z : {1e-3, 0.5, 7.0, 1e3, 1e5}) {
    const glm::dvec4 clip = p * glm::dvec4(0.0, 0.0, -z, 1.0);
    const double window = clip.z / clip.w;
    EXPECT_NEAR(linearDepthFromWindow(c, window) / z, 1.0, 1e-9) << z;
  }
  const glm::dvec4 nearClip = p * glm::dvec4(0.0, 0.0, -1e-3, 1.0);
  EXPECT_NEAR(nearClip.z / nearClip.w, 1.0, 1e-12);
}

TEST(Lens, CameraBlockValidation) {
  Scene none;
  auto error = [&](const char* json) {
    return test::inputErrorOf([&] {
      resolveCamera(nlohmann::json::parse(json), none, {64, 64}, {"g.json", "", ""});
    });
  };
  EXPECT_NE(error(R"({"f_number": 0})").find("g.json: field 'camera.f_number': must be > 0, got 0"),
            std::string::npos);
  EXPECT_NE(error(R"({"focal_length_mm": -5})").find("field 'camera.focal_length_mm': must be > 0"),
            std::string::npos);
  EXPECT_NE(error(R"({"aperture_blades": 2})").find("field 'camera.aperture_blades'"),
            std::string::npos);
  EXPECT_NE(error(R"({"overscan_px": 2.5})")
                .find("field 'camera.overscan_px': must be \"auto\" or a whole number of pixels"),
            std::string::npos);
  EXPECT_NE(error(R"({"overscan_px": "foo"})")
                .find("field 'camera.overscan_px': must be \"auto\" or a whole number of pixels"),
            std::string::npos);
  EXPECT_NE(error(R"({"overscan_px": -1})").find("field 'camera.overscan_px': must be >= 0"),
            std::string::npos);
  EXPECT_NE(error(R"({"fnumber": 2})").find("unknown field (did you mean 'f_number'?)"),
            std::string::npos);
  EXPECT_NE(error(R"({"near": 5, "far": 1})").find("field 'camera.far': must be greater than near"),
            std::string::npos);
  // A glTF-style yfov with no focal length: f from the sensor height (width / aspect).
  Scene withCamera;
  withCamera.camera =
      SceneCamera{.position = {0, 0, 5}, .target = {0, 0, 0}, .up = {0, 1, 0}, .yfovRad = 0.5};
  const Camera c = resolveCamera(nlohmann::json::object(), withCamera, {200, 100}, {});
  EXPECT_NEAR(c.focalLengthMm, (36.0 / 2.0) / (2.0 * std::tan(0.25)), 1e-9);
}

// Linear model: near blur full at 1 m, starts at 3 m; far starts at 6 m, full at 10 m; the
// largest CoC 2.5 % of 1000 px = 25 px. Values from the ramps by hand.
TEST(Lens, LinearModelRampsBetweenItsDistances) {
  Scene none;
  const Camera c = resolveCamera(
      nlohmann::json::parse(R"({"coc_model": "linear", "near_blur_end_m": 1, "near_blur_start_m": 3,
                                "far_blur_start_m": 6, "far_blur_end_m": 10,
                                "max_coc_percent": 2.5})"),
      none, {1000, 1000}, {});
  const Lens lens = Lens::of(c, 1000);
  EXPECT_DOUBLE_EQ(lens.linearMaxCocPixels(), 25.0);
  EXPECT_DOUBLE_EQ(lens.signedCocPixels(0.5), -25.0);  // nearer than the near end: full
  EXPECT_DOUBLE_EQ(lens.signedCocPixels(1.0), -25.0);
  EXPECT_DOUBLE_EQ(lens.signedCocPixels(2.5), -6.25);  // (3 − 2.5) / (3 − 1) · 25
  EXPECT_DOUBLE_EQ(lens.signedCocPixels(3.0), 0.0);
  EXPECT_DOUBLE_EQ(lens.signedCocPixels(5.0), 0.0);   // the focus field
  EXPECT_DOUBLE_EQ(lens.signedCocPixels(7.0), 6.25);  // (7 − 6) / (10 − 6) · 25
  EXPECT_DOUBLE_EQ(lens.cocPixels(9.0), 18.75);
  EXPECT_DOUBLE_EQ(lens.cocPixels(kInfinity), 25.0);
  EXPECT_DOUBLE_EQ(lens.cocPixelsAtInfinity(), 25.0);
  EXPECT_DOUBLE_EQ(lens.nearLimit(), 3.0);
  EXPECT_DOUBLE_EQ(lens.farLimit(), 6.0);
  // The thin lens' aperture plays no part.
  Camera wide = c;
  wide.fNumber = 0.5;
  EXPECT_DOUBLE_EQ(Lens::of(wide, 1000).signedCocPixels(7.0), 6.25);
}

TEST(Lens, LinearModelDefaultsFollowTheFocusAndStepsWhereEndsMeet) {
  Scene none;
  const Camera c =
      resolveCamera(nlohmann::json::parse(R"({"coc_model": "linear", "focus_distance_m": 4})"),
                    none, {100, 100}, {});
  const Lens lens = Lens::of(c, 100);  // full at 2 m and 8 m, 2.5 px
  EXPECT_DOUBLE_EQ(lens.signedCocPixels(3.0), -1.25);
  EXPECT_DOUBLE_EQ(lens.signedCocPixels(4.0), 0.0);
  EXPECT_DOUBLE_EQ(lens.signedCocPixels(6.0), 1.25);
  const Camera step =
      resolveCamera(nlohmann::json::parse(R"({"coc_model": "linear", "near_blur_end_m": 2,
                                "near_blur_start_m": 2, "far_blur_start_m": 5,
                                "far_blur_end_m": 5})"),
                    none, {100, 100}, {});
  const Lens s = Lens::of(step, 100);
  EXPECT_DOUBLE_EQ(s.signedCocPixels(1.999), -2.5);
  EXPECT_DOUBLE_EQ(s.signedCocPixels(2.0), 0.0);
  EXPECT_DOUBLE_EQ(s.signedCocPixels(5.0), 0.0);
  EXPECT_DOUBLE_EQ(s.signedCocPixels(5.001), 2.5);
}

TEST(Lens, LinearModelValidation) {
  Scene none;
  auto error = [&](const char* json) {
    return test::inputErrorOf([&] {
      resolveCamera(nlohmann::json::parse(json), none, {64, 64}, {"g.json", "", ""});
    });
  };
  EXPECT_NE(error(R"({"coc_model": "linear", "near_blur_end_m": 4, "near_blur_start_m": 3})")
                .find("field 'camera.near_blur_end_m': must not exceed near_blur_start_m (3)"),
            std::string::npos);
  EXPECT_NE(error(R"({"coc_model": "linear", "far_blur_start_m": 6, "far_blur_end_m": 5})")
                .find("field 'camera.far_blur_end_m': must not be under far_blur_start_m (6)"),
            std::string::npos);
  EXPECT_NE(error(R"({"max_coc_percent": 150})").find("field 'camera.max_coc_percent'"),
            std::string::npos);
  EXPECT_NE(
      error(R"({"coc_model": "gaussian"})").find("expected \"physical\", \"thesis\" or \"linear\""),
      std::string::npos);
}

}  // namespace
}  // namespace dof
