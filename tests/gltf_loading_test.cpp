// glTF scenes nobody here wrote (../shared/assets), and broken ones.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "base/error.h"
#include "base/text.h"
#include "input_error.h"
#include "scene/scene.h"
#include "test_paths.h"

namespace dof::test {
namespace {

#define REQUIRE_ASSETS() \
  if (!haveAssets()) GTEST_SKIP() << "no ../shared/assets beside the project: skipped"

std::string asset(const std::string& rel) {
  return assetDir() + "/" + rel;
}

TEST(GltfLoading, PottedPlantMaskedLeavesAndTextures) {
  REQUIRE_ASSETS();
  const Scene s = loadScene(asset("PottedPlant02/PottedPlant02.gltf"));
  EXPECT_EQ(s.triangleCount(), 69806u);
  bool masked = false;
  for (const auto& m : s.materials)
    if (m.alphaMode == AlphaMode::Mask) masked = masked || m.baseColorTexture >= 0;
  EXPECT_TRUE(masked);
  for (const auto& img : s.images) EXPECT_GT(img.width, 0);
  EXPECT_FALSE(s.camera.has_value());
  // Tangents were generated (the file has none): unit length, perpendicular to the normal.
  const Vertex& v = s.vertices[s.vertices.size() / 2];
  EXPECT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, 1e-4f);
  EXPECT_NEAR(glm::dot(glm::vec3(v.tangent), v.normal), 0.0f, 1e-3f);
}

TEST(GltfLoading, BevyLightsAndEmissiveStrength) {
  REQUIRE_ASSETS();
  const Scene s = loadScene(asset("BevyDepthOfFieldExample/DepthOfFieldExample.gltf"));
  EXPECT_EQ(s.triangleCount(), 10610u);
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].type, Light::Type::Directional);
  EXPECT_NEAR(s.lights[0].color.r, 6830.0f / (683.0f * 3.14159265f), 1e-3f);
  float strongest = 0.0f;
  for (const auto& m : s.materials)
    strongest = std::max(strongest, m.emissive.r + m.emissive.g + m.emissive.b);
  EXPECT_GT(strongest, 19.0f);  // emissiveFactor × strength 20
}

TEST(GltfLoading, EmissiveStrengthsAndTransforms) {
  REQUIRE_ASSETS();
  const Scene s = loadScene(asset("EmissiveStrengthTest/EmissiveStrengthTest.gltf"));
  EXPECT_EQ(s.triangleCount(), 90u);
  // Node translations reach world space: cubes at x = -6 .. 6.
  EXPECT_LT(s.boundsMin.x, -6.0f);
  EXPECT_GT(s.boundsMax.x, 6.0f);
}

TEST(GltfLoading, LowPolyTreeHierarchyScale) {
  REQUIRE_ASSETS();
  const Scene s = loadScene(asset("LowPolyTree/scene.gltf"));
  EXPECT_EQ(s.triangleCount(), 778u);
  const float height = s.boundsMax.y - s.boundsMin.y;
  // Z-up matrices and a ×100 node: ~2470 units tall, as the asset's notes say (24.7 without
  // the ×100 node, sideways without the Z-up matrices).
  EXPECT_GT(height, 2400.0f);
  EXPECT_LT(height, 2550.0f);
}

std::string writeFile(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string loadError(const std::string& path) {
  return inputErrorOf([&] { loadScene(path); });
}

TEST(SceneCache, KeepsTheLastSceneUntilTheSpecChangesOrItIsForgotten) {
  SceneCache cache;
  const auto plant = cache.load("builtin:plant", {});
  EXPECT_EQ(cache.load("builtin:plant", {}), plant);
  EXPECT_NE(cache.load("builtin:plant", {1}), plant);  // another camera index, another scene
  const auto cubes = cache.load("builtin:cubes", {});
  EXPECT_EQ(cubes->triangleCount(), makeBuiltinScene("cubes").triangleCount());
  cache.forget();
  EXPECT_NE(cache.load("builtin:cubes", {}), cubes);
  EXPECT_THROW(cache.load("builtin:nope", {}), InputError);
  EXPECT_NE(cache.load("builtin:cubes", {}), nullptr);
}

TEST(GltfLoading, MissingMalformedAndTruncatedFilesAreClearErrors) {
  const std::string dir = scratchDir("gltf-errors");
  EXPECT_NE(loadError(dir + "/none.gltf").find("none.gltf: scene file not found"),
            std::string::npos);
  const auto bad = writeFile(dir, "bad.gltf", "{ not json");
  EXPECT_NE(loadError(bad).find("bad.gltf: cannot load glTF"), std::string::npos) << loadError(bad);
  // A triangle whose .bin holds 12 of the 36 bytes its accessor reads.
  std::ofstream(dir + "/short.bin", std::ios::binary) << std::string(12, '\0');
  const auto truncated = writeFile(dir, "truncated.gltf", R"({"asset": {"version": "2.0"},
    "buffers": [{"uri": "short.bin", "byteLength": 36}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
    "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0})");
  EXPECT_NE(loadError(truncated).find("truncated.gltf: "), std::string::npos)
      << loadError(truncated);
  const auto required = writeFile(dir, "required.gltf", R"({"asset": {"version": "2.0"},
    "extensionsUsed": ["KHR_draco_mesh_compression"], "extensionsRequired": ["KHR_draco_mesh_compression"]})");
  EXPECT_NE(
      loadError(required).find("required extension KHR_draco_mesh_compression is not supported"),
      std::string::npos)
      << loadError(required);
  EXPECT_NE(loadError("builtin:cubez").find("no such built-in scene (did you mean 'cubes'?)"),
            std::string::npos);
}

TEST(GltfLoading, CameraNodeGivesPlacementAndFov) {
  const std::string dir = scratchDir("gltf-camera");
  const auto path = writeFile(dir, "cam.gltf", R"({"asset": {"version": "2.0"},
    "cameras": [{"type": "perspective", "perspective": {"yfov": 0.5, "znear": 0.1, "zfar": 50}}],
    "nodes": [{"camera": 0, "translation": [1, 2, 3]}], "scenes": [{"nodes": [0]}], "scene": 0})");
  const Scene s = loadScene(path);
  ASSERT_TRUE(s.camera.has_value());
  EXPECT_DOUBLE_EQ(s.camera->position.y, 2.0);
  EXPECT_DOUBLE_EQ(s.camera->target.z, 2.0);  // looks down −z
  EXPECT_DOUBLE_EQ(*s.camera->yfovRad, 0.5);
}

}  // namespace
}  // namespace dof::test

namespace dof::test {
namespace {

TEST(GltfLoading, AnUnknownComponentTypeIsNamed) {
  // componentType 5127 is no glTF type: found by the glTF fuzzer, where tinygltf's size of -1
  // wrapped the accessor's offsets.
  const std::string text =
      readTextFile(sourceDir() + "/tests/fuzz/corpus/gltf/bad_component_type.gltf");
  const std::string error = inputErrorOf([&] { loadGltfSceneFromMemory(text, "bad.gltf"); });
  EXPECT_NE(error.find("bad.gltf: accessor 0 has component type 5127, which glTF does not define"),
            std::string::npos)
      << error;
}

TEST(GltfLoading, FromMemoryReadsEmbeddedBuffersAndRefusesFiles) {
  const std::string text = readTextFile(sourceDir() + "/tests/fuzz/corpus/gltf/indexed_quad.gltf");
  const Scene s = loadGltfSceneFromMemory(text, "quad.gltf");
  EXPECT_EQ(s.triangleCount(), 2u);
  EXPECT_FLOAT_EQ(s.boundsMin.z, -3.0f);  // the node's translation
  std::string external = text;
  const auto uri = external.find("data:application");
  external.replace(uri, external.find('"', uri) - uri, "quad.bin");
  const std::string error =
      inputErrorOf([&] { loadGltfSceneFromMemory(external, "external.gltf"); });
  EXPECT_NE(error.find("external.gltf: cannot load glTF"), std::string::npos) << error;
}

}  // namespace
}  // namespace dof::test
