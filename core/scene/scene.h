#pragma once
// A scene flattened to world space: one vertex and index array, draw ranges by material,
// lights, and the camera the file names, if any.
#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace dof {

struct Vertex {
  glm::vec3 position;
  glm::vec3 normal;
  glm::vec2 uv;
  glm::vec4 tangent;  // xyz and handedness w
};

struct ImageRGBA8 {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> pixels;  // rgba, rows top-down: glTF UV (0,0) is the first texel
};

enum class AlphaMode { Opaque, Mask, Blend };

struct Material {
  glm::vec4 baseColor{1.0f};
  int baseColorTexture = -1;  // index into Scene::images
  int normalTexture = -1;
  glm::vec3 emissive{0.0f};  // emissiveFactor × KHR_materials_emissive_strength
  int emissiveTexture = -1;
  bool unlit = false;
  AlphaMode alphaMode = AlphaMode::Opaque;
  float alphaCutoff = 0.5f;
  bool doubleSided = false;
};

struct DrawRange {
  uint32_t firstIndex = 0;
  uint32_t indexCount = 0;
  int material = 0;
};

struct Light {
  enum class Type { Directional, Point } type = Type::Directional;
  glm::vec3 color{1.0f};     // linear radiance scale: irradiance for directional lights,
  glm::vec3 position{0.0f};  // intensity at 1 m for point lights
  glm::vec3 direction{0.0f, -1.0f, 0.0f};  // direction the light travels
};

// Default member initializers throughout, so a designated initializer names only what it sets.
struct SceneCamera {
  glm::dvec3 position{0.0};
  glm::dvec3 target{0.0, 0.0, -1.0};
  glm::dvec3 up{0.0, 1.0, 0.0};
  std::optional<double> yfovRad{};
  std::optional<double> focusDistanceM{};
  std::optional<double> nearM{};
  std::optional<double> farM{};
};

struct Scene {
  std::string name;
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;
  std::vector<DrawRange> draws;
  std::vector<Material> materials;
  std::vector<ImageRGBA8> images;
  std::vector<Light> lights;
  std::optional<SceneCamera> camera;
  glm::vec3 boundsMin{0.0f};
  glm::vec3 boundsMax{0.0f};

  size_t triangleCount() const { return indices.size() / 3; }
  void computeBounds();
};

struct SceneLoadOptions {
  int cameraIndex = 0;
};

// `spec` is a .gltf/.glb path or builtin:NAME. Throws InputError naming the file.
bool isBuiltinSceneSpec(const std::string& spec);
Scene loadScene(const std::string& spec, const SceneLoadOptions& options = {});
Scene loadGltfScene(const std::string& path, const SceneLoadOptions& options);
// A .gltf (JSON) or .glb held in memory; `name` names it in messages. External files it
// refers to are not read: buffers and images must be embedded (data URIs, GLB chunk).
Scene loadGltfSceneFromMemory(const std::string& bytes, const std::string& name,
                              const SceneLoadOptions& options = {});
Scene makeBuiltinScene(const std::string& name);

// The last scene loaded, kept while its spec and options stay the same: rebuilding a graph
// (the viewer's reloads after a graph or shader edit) does not load and decode it again.
class SceneCache {
 public:
  std::shared_ptr<const Scene> load(const std::string& spec, const SceneLoadOptions& options);
  // The next load reads the file again (it changed).
  void forget() { scene_.reset(); }

 private:
  std::string spec_;
  int cameraIndex_ = 0;
  std::shared_ptr<const Scene> scene_;
};
std::vector<std::string> builtinSceneNames();

// Tangents from UV derivatives, for meshes whose file gives none.
void generateTangents(std::vector<Vertex>& vertices, const std::vector<uint32_t>& indices,
                      uint32_t firstVertex);

}  // namespace dof
