// Shot files: keys interpolated as worked by hand (linear, smooth without overshoot, the focus
// in dioptres), an autofocus that follows at its speed, and every mistake named.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "base/text.h"
#include "input_error.h"
#include "scene/shot.h"
#include "scene/view_settings.h"
#include "test_paths.h"

namespace dof::test {
namespace {

Shot shot(const std::string& text) {
  return parseShotText(text, "s.json");
}

TEST(Shot, LinearKeysInterpolateAsByHand) {
  // f/2 at 0 s to f/4 at 1 s, 4 fps: frame 2 is at 0.5 s, f/3; before and after, held.
  const Shot s = shot(R"({"fps": 4, "duration_s": 2, "interpolation": "linear",
                          "keys": [{"t": 0, "f_number": 2}, {"t": 1, "f_number": 4},
                                   {"t": 1.5, "position": [0, 0, 5]}]})");
  EXPECT_EQ(s.frames, 8);
  EXPECT_DOUBLE_EQ(shotFieldsAt(s, s.timeOf(2))["f_number"].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(shotFieldsAt(s, 1.75)["f_number"].get<double>(), 4.0);
  EXPECT_EQ(shotFieldsAt(s, 0.2)["position"], nlohmann::json::array({0.0, 0.0, 5.0}));
}

TEST(Shot, FocusMovesInDioptres) {
  // 1 m (1 D) to 4 m (0.25 D): halfway is 0.625 D, 1.6 m, not the 2.5 m of metres.
  const Shot s = shot(R"({"frames": 3, "fps": 2, "interpolation": "linear",
                          "keys": [{"t": 0, "focus_distance_m": 1}, {"t": 1, "focus_distance_m": 4}]})");
  EXPECT_NEAR(shotFieldsAt(s, 0.5)["focus_distance_m"].get<double>(), 1.6, 1e-12);
}

TEST(Shot, SmoothKeysPassThroughTheirValuesAndNeverOvershoot) {
  const std::vector<double> t = {0, 1, 2, 3, 4}, y = {1, 2, 2, 5, 0};
  for (size_t k = 0; k < t.size(); ++k) EXPECT_DOUBLE_EQ(interpolateTrack(t, y, t[k], true), y[k]);
  for (double at = 0; at <= 4; at += 0.01) {
    const size_t k = std::min(size_t(at), size_t(3));
    const double v = interpolateTrack(t, y, at, true);
    EXPECT_GE(v, std::min(y[k], y[k + 1]) - 1e-12) << at;
    EXPECT_LE(v, std::max(y[k], y[k + 1]) + 1e-12) << at;
  }
  // A flat key stays flat: between the two keys of 2 the value is 2.
  EXPECT_DOUBLE_EQ(interpolateTrack(t, y, 1.5, true), 2.0);
  // Smooth is not linear: an ease through (0,0), (1,1), (2,3) is slower than its chord at 0.5.
  EXPECT_LT(interpolateTrack({0, 1, 2}, {0, 1, 3}, 0.5, true), 0.5);
}

TEST(Shot, AnAutofocusFollowsItsTargetAtItsSpeed) {
  // The built-in fence: the ray through the centre ("auto") and the one through pixel (60, 32)
  // meet surfaces apart in depth. The autofocus aims at the centre, then from 0.5 s at the
  // bar at (60, 32); at 1 dioptre a second and 10 fps it moves at most 0.1 D a frame.
  const Scene scene = loadScene("builtin:fence");
  const nlohmann::json block = {{"f_number", 2.0}};
  const Shot free = shot(R"({"fps": 10, "frames": 12, "keys": [{"t": 0, "focus": "auto"}]})");
  const double target = 1.0 / shotCameras(free, block, scene, {64, 64}, 0)[0].focusDistanceM;
  const Shot limited = shot(R"({"fps": 10, "frames": 12, "focus_speed_dioptres_per_s": 1,
                                "keys": [{"t": 0, "focus": "auto"},
                                         {"t": 0.5, "focus": [60, 32]}]})");
  const std::vector<Camera> cameras = shotCameras(limited, block, scene, {64, 64}, 11);
  EXPECT_NEAR(1.0 / cameras[0].focusDistanceM, target, 1e-9);  // starts on the target
  const double bar =
      1.0 / shotCameras(shot(R"({"frames": 1, "keys": [{"t": 0, "focus": [60, 32]}]})"), block,
                        scene, {64, 64}, 0)[0]
                .focusDistanceM;
  ASSERT_GT(std::abs(bar - target), 0.3) << "the two targets should lie apart";
  for (size_t k = 1; k < cameras.size(); ++k) {
    const double step = 1.0 / cameras[k].focusDistanceM - 1.0 / cameras[k - 1].focusDistanceM;
    EXPECT_LE(std::abs(step), 0.1 + 1e-9) << k;
  }
  // From frame 5 (0.5 s) it heads for the bar's distance, 0.1 D a frame until it is there.
  EXPECT_NEAR(1.0 / cameras[6].focusDistanceM - 1.0 / cameras[5].focusDistanceM,
              bar > target ? 0.1 : -0.1, 1e-9);
}

TEST(Shot, AFocusOnANodeFollowsItAsTheCameraMoves) {
  // A dolly from z = 0 to z = −2 toward Quad, whose centre is at (3, 0, −5): its depth along the
  // view is 5, 4 and 3 m over the three frames; then the focus is handed to Marker (2, 1, −5).
  const Scene scene = loadGltfSceneFromMemory(
      readTextFile(sourceDir() + "/tests/fuzz/corpus/gltf/named_nodes.gltf"), "named.gltf");
  const Shot dolly = shot(R"({"fps": 1, "frames": 4, "interpolation": "linear",
      "keys": [{"t": 0, "position": [0, 0, 0], "target": [0, 0, -1], "focus": {"node": "Quad"}},
               {"t": 2, "position": [0, 0, -2], "target": [0, 0, -3]},
               {"t": 3, "focus": {"node": "Marker"}}]})");
  const std::vector<Camera> cameras = shotCameras(dolly, {{"f_number", 2.0}}, scene, {64, 64}, 3);
  EXPECT_NEAR(cameras[0].focusDistanceM, 5.0, 1e-6);
  EXPECT_NEAR(cameras[1].focusDistanceM, 4.0, 1e-6);
  EXPECT_NEAR(cameras[2].focusDistanceM, 3.0, 1e-6);
  EXPECT_NEAR(cameras[3].focusDistanceM, 3.0, 1e-6) << "Marker lies at the same depth";
  // A node the scene does not have is named with the frame, before anything is drawn.
  const Shot missing = shot(R"({"frames": 2, "keys": [{"t": 0, "focus": {"node": "Car"}}]})");
  const std::string error = inputErrorOf([&] {
    shotCameras(missing, nlohmann::json::object(), scene, {64, 64}, 1);
  });
  EXPECT_NE(error.find("s.json: frame 0: field 'camera.focus': the scene has no node named 'Car'"),
            std::string::npos)
      << error;
}

TEST(Shot, EveryMistakeIsNamed) {
  auto error = [](const std::string& text) { return inputErrorOf([&] { shot(text); }); };
  EXPECT_EQ(error(R"({"frames": 2, "keys": [{"t": 0, "fnumber": 2}]})"),
            "s.json: field 'keys[0].fnumber': not a field a key may set (did you mean "
            "'f_number'?); known: position, target, up, focal_length_mm, f_number, "
            "focus_distance_m, focus, aperture_rotation_deg, exposure_ev");
  EXPECT_EQ(error(R"({"fps": 2, "frames": 5, "keys": [{"t": 1, "f_number": 2},
                                                   {"t": 0.5, "f_number": 4}]})"),
            "s.json: field 'keys[1].t': keys must run forward in time: 0.5 s after 1 s");
  EXPECT_EQ(error(R"({"fps": 2, "frames": 3, "keys": [{"t": 2, "f_number": 2}]})"),
            "s.json: field 'keys[0].t': at 2 s, past the shot's end at 1 s");
  // JSON holds no infinity: a number past a double's range is no JSON at all.
  EXPECT_EQ(error(R"({"frames": 3, "keys": [{"t": 0, "f_number": 1e999}]})"),
            "s.json: malformed JSON (a shot file is an object)");
  EXPECT_EQ(error(R"({"frames": 3, "keys": [{"t": 0, "position": [0, 1]}]})"),
            "s.json: field 'keys[0].position': expected [x, y, z], got [0,1]");
  EXPECT_EQ(error(R"({"frames": 3, "duration_s": 1, "keys": [{"t": 0, "f_number": 2}]})"),
            "s.json: field 'duration_s': give duration_s or frames, one of them");
  EXPECT_EQ(error(R"({"frames": 3, "keys": [{"t": 0, "focus": "auto"},
                                           {"t": 0.01, "focus_distance_m": 2}]})"),
            "s.json: field 'keys': give focus or focus_distance_m keys, not both");
  EXPECT_EQ(error(R"({"frames": 3, "keys": [{"t": 0, "focus": {"name": "Car"}}]})"),
            "s.json: field 'keys[0].focus': expected \"auto\", a pixel [x, y] or {\"node\": "
            "NAME}, got {\"name\":\"Car\"}");
  EXPECT_EQ(error(R"({"frames": 3, "lenght": 2, "keys": []})"),
            "s.json: field 'lenght': unknown field");
}

TEST(Shot, TheSchemaKnowsTheFieldsAKeyMaySet) {
  // graphs/shot.schema.json forbids what it does not list: its key fields are the loader's.
  std::ifstream file(sourceDir() + "/graphs/shot.schema.json");
  const nlohmann::json schema = nlohmann::json::parse(file);
  std::vector<std::string> fields;
  for (const auto& [name, _] : schema["properties"]["keys"]["items"]["properties"].items())
    if (name != "t") fields.push_back(name);
  std::vector<std::string> loader = kShotFields;
  std::sort(fields.begin(), fields.end());
  std::sort(loader.begin(), loader.end());
  EXPECT_EQ(fields, loader);
  // And every field a key may set is one a graph's camera block may hold.
  for (const auto& f : kShotFields)
    EXPECT_NE(std::find(kCameraFields.begin(), kCameraFields.end(), f), kCameraFields.end()) << f;
}

}  // namespace
}  // namespace dof::test
