#pragma once
// A scene flattened to world space: one vertex and index array, draw ranges by material,
// lights, and the camera the file names, if any.
#include <cstdint>
#include <glm/glm.hpp>
#include <map>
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

// A material's texture: the image and the KHR_texture_transform of its UVs.
struct TextureRef {
  int image = -1;               // index into Scene::images; -1: none
  glm::mat3 uvTransform{1.0f};  // applied to TEXCOORD_0 (column-major, homogeneous 2D)
  bool present() const { return image >= 0; }
};

// glTF's metallic-roughness material. The defaults are a plain dielectric (the built-in scenes'
// surfaces); the glTF loader sets glTF's own defaults (metal, rough) where a file is silent.
struct Material {
  glm::vec4 baseColor{1.0f};
  TextureRef baseColorTexture;
  float metallic = 0.0f;
  float roughness = 0.5f;
  TextureRef metallicRoughnessTexture;  // roughness in G, metalness in B
  TextureRef normalTexture;
  float normalScale = 1.0f;
  TextureRef occlusionTexture;  // R
  float occlusionStrength = 1.0f;
  glm::vec3 emissive{0.0f};  // emissiveFactor × KHR_materials_emissive_strength
  TextureRef emissiveTexture;
  // KHR_materials_transmission's factor, drawn as a thin-walled surface that lets this share of
  // the light behind it through (tinted by the base colour); 0: opaque.
  float transmission = 0.0f;
  bool unlit = false;
  AlphaMode alphaMode = AlphaMode::Opaque;
  float alphaCutoff = 0.5f;
  bool doubleSided = false;
  // Drawn see-through: an alpha-blended or transmissive material.
  bool translucent() const { return alphaMode == AlphaMode::Blend || transmission > 0.0f; }
};

struct DrawRange {
  uint32_t firstIndex = 0;
  uint32_t indexCount = 0;
  int material = 0;
  // The box of its finite vertices, set by Scene::computeBounds (empty: boxMin > boxMax).
  glm::vec3 boxMin{0.0f};
  glm::vec3 boxMax{-1.0f};
};

// KHR_lights_punctual in radiometric units (the file's lux and candela over 683 lm/W).
struct Light {
  enum class Type { Directional, Point, Spot } type = Type::Directional;
  glm::vec3 color{1.0f};     // irradiance (W/m²) for directional lights, intensity (W/sr) for
  glm::vec3 position{0.0f};  // point and spot lights
  glm::vec3 direction{0.0f, -1.0f, 0.0f};  // direction the light travels
  float range = 0.0f;                      // 0: unlimited
  float innerConeRad = 0.0f, outerConeRad = 0.785398f;
};

// What a loaded file held, for `render --verbose` and the viewer's help.
struct SceneSummary {
  int meshes = 0;
  int cameras = 0;
  int textures = 0;
  bool keyLightAdded = false;  // the file has no light: one was added (scene_gltf.cpp)
  std::vector<std::string> ignoredExtensions;
  std::vector<std::string> approximatedExtensions;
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

// A named glTF node, which a camera's focus may follow: the centre of the world box of its
// meshes and its children's (its origin where it has none). `count` > 1 where several nodes
// share the name; `animated` where the file's animation moves it or a parent, which dofgraph
// does not play: the centre is its rest position's.
struct NamedNode {
  glm::vec3 centre{0.0f};
  int count = 1;
  bool animated = false;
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
  std::map<std::string, NamedNode> nodes;
  SceneSummary summary;
  glm::vec3 boundsMin{0.0f};
  glm::vec3 boundsMax{0.0f};
  // The box that frames what matters: the 5–95 % percentiles of the vertices along each axis,
  // so that a ground plane kilometres wide does not shrink the model to a dot.
  glm::vec3 framingMin{0.0f};
  glm::vec3 framingMax{0.0f};

  size_t triangleCount() const { return indices.size() / 3; }
  // The bounds, the framing and every draw range's box.
  void computeBounds();
};

// Meshes, triangles, materials by alpha mode, textures, lights, cameras, the bounds and the
// extensions ignored, a line each.
std::string describeScene(const Scene& scene);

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
