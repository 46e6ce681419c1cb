// The camera a render uses: a glTF camera's field of view unless the command line sets a focal
// length (no shipped graph forces one), the focus from what the centre ray meets (or a named
// pixel, or "auto") where nothing gives it, and a framing of what matters, from a three-quarter
// view above, for a scene without a camera.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "base/text.h"
#include "graph/graph_file.h"
#include "input_error.h"
#include "scene/autofocus.h"
#include "scene/view_settings.h"
#include "test_paths.h"
#include "test_scenes.h"

namespace dof::test {
namespace {

Camera resolve(const std::string& json, const Scene& scene, glm::ivec2 size = {64, 64}) {
  return resolveCamera(nlohmann::json::parse(json), scene, size, {"g.json", "", ""});
}

std::string resolveError(const std::string& json, const Scene& scene) {
  return inputErrorOf([&] { resolve(json, scene); });
}

TEST(SceneCamera, NoShippedGraphForcesAFocalLength) {
  for (const auto& entry : std::filesystem::directory_iterator(sourceDir() + "/graphs")) {
    if (entry.path().extension() != ".json" ||
        entry.path().filename().string().ends_with(".schema.json"))
      continue;
    const auto graph = nlohmann::json::parse(readTextFile(entry.path().string()));
    EXPECT_FALSE(graph.value("camera", nlohmann::json::object()).contains("focal_length_mm"))
        << entry.path() << " overrides a glTF camera's field of view";
  }
}

TEST(SceneCamera, TheFilesFieldOfViewWinsUnlessAFocalLengthIsSet) {
  const Scene s = loadScene(sourceDir() + "/tests/fuzz/corpus/gltf/camera_5cm_from_model.gltf");
  // yfov 0.4 on a 36 mm square sensor: f = 18 / tan 0.2 = 88.797 mm.
  EXPECT_NEAR(resolve("{}", s).focalLengthMm, 18.0 / std::tan(0.2), 1e-9);
  EXPECT_DOUBLE_EQ(resolve(R"({"focal_length_mm": 35})", s).focalLengthMm, 35.0);
}

TEST(SceneCamera, TheFocusIsWhatTheCentreRayMeetsNeverOneMetreBlindly) {
  // The model 5 cm in front of the file's camera: focused there on the first render.
  const Scene s = loadScene(sourceDir() + "/tests/fuzz/corpus/gltf/camera_5cm_from_model.gltf");
  EXPECT_NEAR(resolve("{}", s).focusDistanceM, 0.05, 1e-9);
  EXPECT_NEAR(resolve(R"({"focus": "auto"})", s).focusDistanceM, 0.05, 1e-9);
  EXPECT_DOUBLE_EQ(resolve(R"({"focus_distance_m": 2})", s).focusDistanceM, 2.0);
}

TEST(SceneCamera, FocusOnAPixelMeasuresPlanarDepth) {
  // A quad 2.5 m away over the left half, one 4 m away over the right; camera at the origin
  // down −z (no focus of its own). Planar depth: 4 at a pixel off the axis too.
  Scene s = quadScene({{{-3.0f, -3.0f}, {0.0f, 3.0f}, -2.5f, glm::vec3(1)},
                       {{0.0f, -3.0f}, {6.0f, 3.0f}, -4.0f, glm::vec3(1)}});
  s.camera = SceneCamera{.position = {0, 0, 0}, .target = {0, 0, -1}};
  EXPECT_NEAR(resolve(R"({"focus": [10, 32]})", s).focusDistanceM, 2.5, 1e-6);
  EXPECT_NEAR(resolve(R"({"focus": [60, 5]})", s).focusDistanceM, 4.0, 1e-6);
  // "auto" wins over a scene's own focus; a scene's own wins over the centre ray.
  s.camera->focusDistanceM = 7.0;
  EXPECT_DOUBLE_EQ(resolve("{}", s).focusDistanceM, 7.0);
  EXPECT_NEAR(resolve(R"({"focus": [60, 5]})", s).focusDistanceM, 4.0, 1e-6);
}

TEST(SceneCamera, FocusMistakesAreNamed) {
  Scene s = quadScene({{{-0.5f, -0.5f}, {0.5f, 0.5f}, -2.0f, glm::vec3(1)}});
  s.camera = SceneCamera{.position = {0, 0, 0}, .target = {0, 0, -1}};
  EXPECT_NE(resolveError(R"({"focus": [1, 1]})", s)
                .find("g.json: field 'camera.focus': the ray through pixel [1,1] meets nothing "
                      "(sky): give focus_distance_m"),
            std::string::npos)
      << resolveError(R"({"focus": [1, 1]})", s);
  EXPECT_NE(resolveError(R"({"focus": [64, 3]})", s)
                .find("field 'camera.focus': pixel [64,3] is outside the 64x64 image"),
            std::string::npos);
  EXPECT_NE(resolveError(R"({"focus": "near"})", s)
                .find("field 'camera.focus': expected \"auto\", a pixel [x, y] or {\"node\": "
                      "NAME}, got \"near\""),
            std::string::npos);
  EXPECT_NE(resolveError(R"({"focus": "auto", "focus_distance_m": 3})", s)
                .find("field 'camera.focus': give focus or focus_distance_m, not both"),
            std::string::npos);
  // Where the centre sees only sky and nothing names a pixel: the target's distance.
  Scene sky = s;
  sky.camera->target = {0, 5, -1};
  EXPECT_NEAR(resolve("{}", sky).focusDistanceM, std::sqrt(26.0), 1e-9);
}

TEST(SceneCamera, AFramedSceneIsSeenFromAThreeQuarterViewAboveWithoutItsGroundPlane) {
  // A 2 m cube of quads on a ground quad 2 km wide, no camera: framed on the cube.
  std::vector<TestQuad> quads;
  for (int i = 0; i < 60; ++i)
    quads.push_back({{-1.0f, float(i) / 30.0f},
                     {1.0f, float(i) / 30.0f + 0.03f},
                     -1.0f + float(i) / 30.0f,
                     glm::vec3(1)});
  Scene s = quadScene(quads);
  const uint32_t base = uint32_t(s.vertices.size());
  for (glm::vec2 c : {glm::vec2(-1000, -1000), glm::vec2(1000, -1000), glm::vec2(1000, 1000),
                      glm::vec2(-1000, 1000)})
    s.vertices.push_back({{c.x, 0.0f, c.y}, {0, 1, 0}, {0, 0}, {1, 0, 0, 1}});
  for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) s.indices.push_back(base + i);
  s.computeBounds();
  const Camera c = resolve(R"({"f_number": 4})", s);
  EXPECT_LT(glm::length(c.target - glm::dvec3(0, 1, 0)), 0.3);  // the cube's centre
  const glm::dvec3 from = glm::normalize(c.position - c.target);
  EXPECT_GT(from.y, 0.3);  // above
  EXPECT_GT(from.x, 0.3);  // from the side
  EXPECT_GT(from.z, 0.5);  // and the front
  EXPECT_LT(glm::length(c.position - c.target), 10.0);
  EXPECT_GT(c.farM, 1500.0);  // the ground plane's far corner is still drawn
  // Focused on what the centre ray meets: the cube, not kilometres away.
  EXPECT_LT(c.focusDistanceM, glm::length(c.position - c.target) + 1.0);
}

}  // namespace
}  // namespace dof::test

namespace dof::test {
namespace {

TEST(SceneCamera, ASampleModelsOwnCameraFramesItAsAuthoredAndInFocus) {
  if (!haveAssets()) GTEST_SKIP() << "no ../shared/assets beside the project: skipped";
  const Scene s = loadScene(assetDir() + "/TransmissionTest/TransmissionTest.gltf");
  ASSERT_TRUE(s.camera.has_value());
  // The graphs' own camera block (f/1): the file's vertical field of view at 1:1 …
  const Camera c = resolve(R"({"f_number": 1.0, "aperture_blades": 0})", s, {128, 128});
  EXPECT_NEAR(2.0 * std::atan(18.0 / c.focalLengthMm), *s.camera->yfovRad, 1e-9);
  // … and the focus on what the centre ray meets, so the centre is sharp on the first render.
  const auto centre = autofocusDepth(s, c, {128, 128}, {64, 64});
  ASSERT_TRUE(centre.has_value());
  EXPECT_DOUBLE_EQ(c.focusDistanceM, *centre);
  EXPECT_LT(std::abs(Lens::of(c, 128).signedCocPixels(*centre)), 1e-6);
  EXPECT_GT(c.focusDistanceM, 1.5);  // not 1 m: the spheres stand 1.77 m away
}

TEST(SceneCamera, AFocusOnANodeIsItsCentresDepthAlongTheView) {
  Scene s = quadScene({{{-0.5f, -0.5f}, {0.5f, 0.5f}, -2.0f, glm::vec3(1)}});
  s.camera = SceneCamera{.position = {0, 0, 0}, .target = {0, 0, -1}};
  s.nodes["Pot"] = NamedNode{{1, 0, -3}};
  // Planar depth, as the autofocus': 3 m, not the 3.16 m to the centre.
  EXPECT_DOUBLE_EQ(resolve(R"({"focus": {"node": "Pot"}})", s).focusDistanceM, 3.0);
  EXPECT_DOUBLE_EQ(
      resolve(R"({"focus": {"node": "Pot"}, "position": [0, 0, 1]})", s).focusDistanceM, 4.0);
  EXPECT_NE(resolveError(R"({"focus": {"node": "Car"}})", s)
                .find("field 'camera.focus': the scene has no node named 'Car' (named: Pot)"),
            std::string::npos)
      << resolveError(R"({"focus": {"node": "Car"}})", s);
  EXPECT_NE(
      resolveError(R"({"focus": {"node": "Pot"}, "position": [0, 0, -5], "target": [0, 0, -6]})", s)
          .find("node 'Pot' is behind the camera (-2 m along its view)"),
      std::string::npos)
      << resolveError(R"({"focus": {"node": "Pot"}, "position": [0, 0, -5], "target": [0, 0, -6]})",
                      s);
  EXPECT_NE(resolveError(R"({"focus": {"node": 3}})", s)
                .find("field 'camera.focus': expected {\"node\": NAME}, got {\"node\":3}"),
            std::string::npos);
  s.nodes["Pot"].count = 2;
  EXPECT_NE(resolveError(R"({"focus": {"node": "Pot"}})", s)
                .find("2 nodes are named 'Pot': a focus follows one"),
            std::string::npos);
  s.nodes["Pot"] = NamedNode{{1, 0, -3}, 1, true};
  EXPECT_NE(resolveError(R"({"focus": {"node": "Pot"}})", s)
                .find("node 'Pot' is moved by the file's animation, which dofgraph does not play"),
            std::string::npos);
}

}  // namespace
}  // namespace dof::test
