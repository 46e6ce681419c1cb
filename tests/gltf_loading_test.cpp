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
    if (m.alphaMode == AlphaMode::Mask) masked = masked || m.baseColorTexture.present();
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
  EXPECT_NEAR(s.lights[0].color.r, 6830.0f / 683.0f, 1e-3f);  // lux over 683 lm/W: W/m²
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

TEST(GltfLoading, NamedNodesKeepTheCentreOfWhatTheyHold) {
  // The quad is 2 m square about its node. Group at (2, 0, −5) holds Quad one metre along x and
  // Marker, without a mesh, one metre up; two nodes are named Twin; the file's animation turns
  // Spinner, and so moves the Spun beneath it.
  const Scene s = loadGltfSceneFromMemory(
      readTextFile(sourceDir() + "/tests/fuzz/corpus/gltf/named_nodes.gltf"), "named.gltf");
  ASSERT_EQ(s.nodes.size(), 6u);
  const auto centre = [&](const char* name) { return s.nodes.at(name).centre; };
  EXPECT_EQ(centre("Quad"), glm::vec3(3, 0, -5));
  EXPECT_EQ(centre("Group"), glm::vec3(3, 0, -5)) << "its box is the quad's: Marker adds none";
  EXPECT_EQ(centre("Marker"), glm::vec3(2, 1, -5)) << "no mesh: the node's origin";
  EXPECT_EQ(s.nodes.at("Twin").count, 2);
  EXPECT_EQ(s.nodes.at("Quad").count, 1);
  EXPECT_TRUE(s.nodes.at("Spinner").animated);
  EXPECT_TRUE(s.nodes.at("Spun").animated);
  EXPECT_FALSE(s.nodes.at("Quad").animated);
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

namespace dof::test {
namespace {

std::string corpusFile(const std::string& name) {
  return readTextFile(sourceDir() + "/tests/fuzz/corpus/gltf/" + name);
}

std::string memoryLoadError(const std::string& name) {
  return inputErrorOf([&] { loadGltfSceneFromMemory(corpusFile(name), name); });
}

TEST(GltfLoading, AnImageThatCannotBeReadIsAnErrorNotAWhiteTexture) {
  // In memory the external file is refused; on disk it is absent: both name the image and URI.
  EXPECT_NE(memoryLoadError("missing_image.gltf")
                .find("missing_image.gltf: image 0 (uri \"missing.png\") could not be read"),
            std::string::npos)
      << memoryLoadError("missing_image.gltf");
  const std::string dir = scratchDir("gltf-missing-image");
  std::ofstream(dir + "/model.gltf") << corpusFile("missing_image.gltf");
  const std::string onDisk = loadError(dir + "/model.gltf");
  EXPECT_NE(onDisk.find("model.gltf: image 0 (uri \"missing.png\") could not be read"),
            std::string::npos)
      << onDisk;
  const std::string undecodable = memoryLoadError("undecodable_image.gltf");
  EXPECT_NE(undecodable.find("undecodable_image.gltf: cannot load glTF"), std::string::npos)
      << undecodable;
  EXPECT_NE(undecodable.find("image[0]"), std::string::npos) << undecodable;
  const std::string badUri = memoryLoadError("bad_buffer_uri.gltf");
  EXPECT_NE(badUri.find("bad_buffer_uri.gltf: cannot load glTF: "), std::string::npos) << badUri;
  EXPECT_NE(badUri.find("uri"), std::string::npos) << badUri;
}

TEST(GltfLoading, AnAccessorCountPastItsBufferViewIsCaughtBeforeAnyAllocation) {
  // 10^9 VEC3 floats claimed in a 36-byte view: 12 GB, were they allocated first.
  const std::string error = memoryLoadError("huge_accessor_count.gltf");
  EXPECT_NE(error.find("huge_accessor_count.gltf: accessor 0 (POSITION of mesh 0 primitive 0): "
                       "count 1000000000 × stride 12 bytes from byte 0 passes the end of "
                       "bufferView 0 (36 bytes)"),
            std::string::npos)
      << error;
}

TEST(GltfLoading, AnIndexOutOfRangeAndANonFinitePositionAreNamed) {
  EXPECT_NE(memoryLoadError("index_out_of_range.gltf")
                .find("accessor 1 (indices of mesh 0 primitive 0): index 7 is past the vertex "
                      "count (3)"),
            std::string::npos)
      << memoryLoadError("index_out_of_range.gltf");
  EXPECT_NE(memoryLoadError("nonfinite_position.gltf")
                .find("accessor 0 (POSITION of mesh 0 primitive 0): vertex 2 is not finite (inf)"),
            std::string::npos)
      << memoryLoadError("nonfinite_position.gltf");
}

TEST(GltfLoading, BlendTransmissionAndTextureTransformAreRead) {
  const Scene s =
      loadGltfSceneFromMemory(corpusFile("blend_transmission_transform.gltf"), "glass.gltf");
  ASSERT_EQ(s.materials.size(), 2u);  // the file's and the default
  const Material& m = s.materials[0];
  EXPECT_EQ(m.alphaMode, AlphaMode::Blend);
  EXPECT_FLOAT_EQ(m.baseColor.a, 0.3f);
  EXPECT_FLOAT_EQ(m.transmission, 0.8f);
  EXPECT_TRUE(m.translucent());
  EXPECT_FLOAT_EQ(m.metallic, 1.0f);  // glTF's defaults where the file is silent
  EXPECT_FLOAT_EQ(m.roughness, 1.0f);
  // offset (0.5, 0), rotation 0.3, scale 2: uv (1, 0) → T·R·S → (0.5 + 2cos0.3, −2sin0.3).
  const glm::vec3 uv = m.baseColorTexture.uvTransform * glm::vec3(1, 0, 1);
  EXPECT_NEAR(uv.x, 0.5f + 2.0f * std::cos(0.3f), 1e-5f);
  EXPECT_NEAR(uv.y, -2.0f * std::sin(0.3f), 1e-5f);
  EXPECT_EQ(s.summary.approximatedExtensions,
            std::vector<std::string>{"KHR_materials_transmission"});
  const std::string summary = describeScene(s);
  EXPECT_NE(summary.find("materials 2 (opaque 1, mask 0, blend 1, transmissive 1)"),
            std::string::npos)
      << summary;
  EXPECT_NE(summary.find("meshes 1, triangles 1, vertices 3"), std::string::npos) << summary;
}

TEST(GltfLoading, TheFramingBoxLeavesOutAGroundPlaneKilometresWide) {
  // A cube of 2 m (1000 vertices on a grid) on a 2 km ground quad: the bounds reach 1 km out,
  // the framing box stays within the cube.
  Scene s;
  auto add = [&](glm::vec3 p) { s.vertices.push_back({p, {0, 1, 0}, {0, 0}, {1, 0, 0, 1}}); };
  for (int i = 0; i < 1000; ++i)
    add({float(i % 10) * 0.2f - 1.0f, float(i / 10 % 10) * 0.2f, float(i / 100) * 0.2f - 1.0f});
  for (glm::vec2 c : {glm::vec2(-1000, -1000), glm::vec2(1000, -1000), glm::vec2(1000, 1000),
                      glm::vec2(-1000, 1000)})
    add({c.x, 0.0f, c.y});
  s.computeBounds();
  EXPECT_FLOAT_EQ(s.boundsMin.x, -1000.0f);
  EXPECT_GT(s.framingMin.x, -1.2f);
  EXPECT_LT(s.framingMax.x, 1.2f);
  EXPECT_LT(s.framingMin.x, -0.85f);  // widened back toward the cube's own extent
  EXPECT_GT(s.framingMax.y, 1.6f);
}

}  // namespace
}  // namespace dof::test
