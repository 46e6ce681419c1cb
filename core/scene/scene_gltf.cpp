// glTF 2.0 through tinygltf, flattened to world space.
#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "base/error.h"
#include "base/text.h"
#include "scene/gltf_accessors.h"
#include "scene/gltf_materials.h"
#include "scene/scene.h"

namespace dof {
namespace {

// glTF light intensities are photometric (lux, candela); the shading is radiometric.
constexpr float kLumensPerWatt = 683.0f;

const std::set<std::string> kSupportedExtensions = {
    "KHR_lights_punctual", "KHR_materials_emissive_strength", "KHR_materials_unlit",
    "KHR_texture_transform", "KHR_materials_transmission"};
// Read, but drawn as an approximation that a user should hear of once.
const std::map<std::string, std::string> kApproximatedExtensions = {
    {"KHR_materials_transmission",
     "drawn as thin-walled transmission: the light behind passes through by the factor, tinted "
     "by the base colour, without refraction, roughness blur or volume"}};

glm::dmat4 localTransform(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) return glm::make_mat4(node.matrix.data());
  glm::dmat4 m(1.0);
  if (node.translation.size() == 3) m = glm::translate(m, glm::make_vec3(node.translation.data()));
  if (node.rotation.size() == 4) {
    const glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
    m *= glm::mat4_cast(q);
  }
  if (node.scale.size() == 3) m = glm::scale(m, glm::make_vec3(node.scale.data()));
  return m;
}

ImageRGBA8 convertImage(const tinygltf::Image& image) {
  ImageRGBA8 out;
  out.width = image.width;
  out.height = image.height;
  const size_t n = static_cast<size_t>(image.width) * static_cast<size_t>(image.height);
  out.pixels.assign(n * 4, 255);
  const int comps = image.component;
  const int bytes = image.bits == 16 ? 2 : 1;
  if (comps < 1 || comps > 4 || image.image.size() < n * comps * bytes) return {};
  for (size_t i = 0; i < n; ++i)
    for (int c = 0; c < 4; ++c) {
      const int src = comps >= 3 ? (c < comps ? c : -1) : (c < 3 ? 0 : (comps == 2 ? 1 : -1));
      if (src < 0) continue;
      const size_t at = (i * comps + src) * bytes;
      out.pixels[i * 4 + c] = bytes == 2 ? image.image[at + 1] : image.image[at];
    }
  return out;
}

class GltfFlattener {
 public:
  GltfFlattener(const tinygltf::Model& model, const std::string& path,
                const SceneLoadOptions& options)
      : model_(model), reader_(model, path), path_(path), options_(options) {}

  // Printed once the whole file has loaded: an error stands alone, never after warnings.
  const std::vector<std::string>& warnings() const { return warnings_; }

  Scene run() {
    scene_.name = path_;
    checkExtensions();
    for (size_t i = 0; i < model_.images.size(); ++i) addImage(static_cast<int>(i));
    for (size_t i = 0; i < model_.materials.size(); ++i)
      scene_.materials.push_back(convertGltfMaterial(model_, int(i), reader_, warnings_));
    scene_.materials.push_back(Material{});  // the default, for primitives without one
    const int sceneIndex = model_.defaultScene >= 0 ? model_.defaultScene : 0;
    if (!model_.scenes.empty()) {
      if (static_cast<size_t>(sceneIndex) >= model_.scenes.size())
        reader_.bad("scene index out of range");
      for (const auto& animation : model_.animations)
        for (const auto& channel : animation.channels)
          if (channel.target_path != "weights") animatedNodes_.insert(channel.target_node);
      for (int node : model_.scenes[sceneIndex].nodes) visit(node, glm::dmat4(1.0), 0);
    }
    if (options_.cameraIndex > 0 && camerasSeen_ <= options_.cameraIndex && camerasSeen_ > 0)
      reader_.bad("--camera-index " + std::to_string(options_.cameraIndex) + " but the file has " +
                  std::to_string(camerasSeen_) + " camera node(s)");
    if (scene_.lights.empty()) addKeyLight();
    scene_.summary.cameras = camerasSeen_;
    scene_.summary.textures = static_cast<int>(model_.textures.size());
    scene_.computeBounds();
    return std::move(scene_);
  }

 private:
  void checkExtensions() {
    for (const auto& ext : model_.extensionsRequired)
      if (!kSupportedExtensions.count(ext))
        reader_.bad("required extension " + ext + " is not supported (supported: " +
                    join({kSupportedExtensions.begin(), kSupportedExtensions.end()}, ", ") + ")");
    for (const auto& ext : model_.extensionsUsed) {
      if (!kSupportedExtensions.count(ext)) {
        warnings_.push_back("optional extension " + ext + " is ignored");
        scene_.summary.ignoredExtensions.push_back(ext);
      }
      if (auto it = kApproximatedExtensions.find(ext); it != kApproximatedExtensions.end()) {
        warnings_.push_back(ext + " is " + it->second);
        scene_.summary.approximatedExtensions.push_back(ext);
      }
    }
  }

  // An image that cannot be read or decoded would draw as white: the file's error, never a
  // silent substitute (tinygltf only warns, and keeps the image empty).
  void addImage(int index) {
    const tinygltf::Image& image = model_.images[index];
    ImageRGBA8 converted = convertImage(image);
    if (converted.pixels.empty())
      reader_.bad("image " + std::to_string(index) +
                  (image.uri.empty() || image.uri.rfind("data:", 0) == 0
                       ? std::string(" (embedded)")
                       : " (uri \"" + image.uri + "\")") +
                  " could not be read or decoded: a missing file, a bad URI or not a PNG/JPEG");
    scene_.images.push_back(std::move(converted));
  }

  // A world box of vertices; empty (lo past hi) where it holds none.
  struct Box {
    glm::vec3 lo{std::numeric_limits<float>::max()};
    glm::vec3 hi{-std::numeric_limits<float>::max()};
    bool empty() const { return lo.x > hi.x; }
    void add(const Box& b) {
      lo = glm::min(lo, b.lo);
      hi = glm::max(hi, b.hi);
    }
  };

  // The node's centre: of the box of its mesh and its children's, else of its origin.
  void nameNode(const std::string& name, const glm::dmat4& world, const Box& box, bool moves) {
    const glm::vec3 centre =
        box.empty() ? glm::vec3(world * glm::dvec4(0, 0, 0, 1)) : 0.5f * (box.lo + box.hi);
    const auto [it, added] = scene_.nodes.emplace(name, NamedNode{centre});
    if (!added) ++it->second.count;
    it->second.animated = it->second.animated || moves;
  }

  // `parentMoves`: the file's animation moves a node above this one. Returns the world box of
  // the vertices the node and its children added, each vertex read once however deep the tree.
  Box visit(int nodeIndex, const glm::dmat4& parent, int depth, bool parentMoves = false) {
    if (nodeIndex < 0 || static_cast<size_t>(nodeIndex) >= model_.nodes.size() || depth > 64)
      reader_.bad("node " + std::to_string(nodeIndex) + " is out of range or the hierarchy loops");
    const auto& node = model_.nodes[nodeIndex];
    const glm::dmat4 world = parent * localTransform(node);
    const size_t firstVertex = scene_.vertices.size();
    if (node.mesh >= 0) addMesh(node.mesh, world);
    Box box;
    for (size_t v = firstVertex; v < scene_.vertices.size(); ++v)
      box.add({scene_.vertices[v].position, scene_.vertices[v].position});
    scene_.summary.meshes += node.mesh >= 0;
    if (node.camera >= 0) addCamera(node.camera, world);
    if (auto it = node.extensions.find("KHR_lights_punctual"); it != node.extensions.end())
      addLight(it->second.Get("light").GetNumberAsInt(), world);
    const bool moves = parentMoves || animatedNodes_.count(nodeIndex) > 0;
    for (int child : node.children) box.add(visit(child, world, depth + 1, moves));
    if (!node.name.empty()) nameNode(node.name, world, box, moves);
    return box;
  }

  void addMesh(int meshIndex, const glm::dmat4& world) {
    if (static_cast<size_t>(meshIndex) >= model_.meshes.size())
      reader_.bad("mesh index out of range");
    const glm::mat4 toWorld(world);
    const glm::mat3 normalToWorld = glm::transpose(glm::inverse(glm::mat3(toWorld)));
    const bool mirrored = glm::determinant(glm::mat3(toWorld)) < 0.0f;
    const auto& primitives = model_.meshes[meshIndex].primitives;
    for (size_t p = 0; p < primitives.size(); ++p) {
      const auto& prim = primitives[p];
      const std::string of =
          " of mesh " + std::to_string(meshIndex) + " primitive " + std::to_string(p);
      if (prim.mode != TINYGLTF_MODE_TRIANGLES) {
        warnings_.push_back("primitive" + of.substr(3) + " is not triangles: skipped");
        continue;
      }
      auto pos = prim.attributes.find("POSITION");
      if (pos == prim.attributes.end())
        reader_.bad("primitive" + of.substr(3) + " has no POSITION");
      const auto positions = reader_.readFloats(pos->second, 3, "POSITION" + of);
      checkFinite(positions, pos->second, of);
      const size_t count = positions.size() / 3;
      auto optional = [&](const char* name, int comps) {
        auto it = prim.attributes.find(name);
        std::vector<float> v = it == prim.attributes.end()
                                   ? std::vector<float>{}
                                   : reader_.readFloats(it->second, comps, name + of);
        if (!v.empty() && v.size() != count * comps)
          reader_.bad(std::string("attribute ") + name + of +
                      " has a different count from POSITION");
        return v;
      };
      const auto normals = optional("NORMAL", 3);
      const auto uvs = optional("TEXCOORD_0", 2);
      const auto tangents = optional("TANGENT", 4);

      std::vector<uint32_t> indices;
      if (prim.indices >= 0) {
        indices = reader_.readIndices(prim.indices, "indices" + of);
      } else {
        indices.resize(count);
        for (size_t i = 0; i < count; ++i) indices[i] = static_cast<uint32_t>(i);
      }
      indices.resize(indices.size() / 3 * 3);
      for (uint32_t i : indices)
        if (i >= count)
          reader_.bad("accessor " + std::to_string(prim.indices) + " (indices" + of + "): index " +
                      std::to_string(i) + " is past the vertex count (" + std::to_string(count) +
                      ")");
      if (mirrored)
        for (size_t t = 0; t < indices.size(); t += 3) std::swap(indices[t + 1], indices[t + 2]);

      const uint32_t base = static_cast<uint32_t>(scene_.vertices.size());
      for (size_t i = 0; i < count; ++i) {
        Vertex v{};
        v.position = glm::vec3(toWorld * glm::vec4(positions[i * 3], positions[i * 3 + 1],
                                                   positions[i * 3 + 2], 1.0f));
        const glm::vec3 n = normals.empty()
                                ? glm::vec3(0, 0, 1)
                                : glm::vec3(normals[i * 3], normals[i * 3 + 1], normals[i * 3 + 2]);
        const glm::vec3 worldNormal = normalToWorld * n;
        // A zero or broken normal would shade NaN: fall back to +z.
        v.normal = glm::dot(worldNormal, worldNormal) > 1e-24f &&
                           std::isfinite(worldNormal.x + worldNormal.y + worldNormal.z)
                       ? glm::normalize(worldNormal)
                       : glm::vec3(0, 0, 1);
        if (!uvs.empty()) v.uv = glm::vec2(uvs[i * 2], uvs[i * 2 + 1]);
        if (!tangents.empty()) {
          const glm::vec3 t(tangents[i * 4], tangents[i * 4 + 1], tangents[i * 4 + 2]);
          v.tangent = glm::vec4(glm::normalize(glm::mat3(toWorld) * t), tangents[i * 4 + 3]);
        }
        scene_.vertices.push_back(v);
      }
      const uint32_t first = static_cast<uint32_t>(scene_.indices.size());
      for (uint32_t i : indices) scene_.indices.push_back(base + i);
      if (tangents.empty() && !uvs.empty())
        generateTangents(scene_.vertices, {scene_.indices.begin() + first, scene_.indices.end()},
                         base);
      int material = prim.material;
      if (material < 0 || static_cast<size_t>(material) >= model_.materials.size())
        material = static_cast<int>(scene_.materials.size()) - 1;
      scene_.draws.push_back(
          {first, static_cast<uint32_t>(scene_.indices.size()) - first, material});
    }
  }

  // A NaN or infinite position is a broken file (an exporter's bug or a corrupted .bin), and
  // would poison the bounds, the framing and every pixel it covers.
  void checkFinite(const std::vector<float>& positions, int accessorIndex,
                   const std::string& of) const {
    for (size_t i = 0; i < positions.size(); ++i)
      if (!std::isfinite(positions[i]))
        reader_.bad("accessor " + std::to_string(accessorIndex) + " (POSITION" + of + "): vertex " +
                    std::to_string(i / 3) + " is not finite (" + std::to_string(positions[i]) +
                    ")");
  }

  void addCamera(int cameraIndex, const glm::dmat4& world) {
    const int seen = camerasSeen_++;
    if (seen != options_.cameraIndex) return;
    if (static_cast<size_t>(cameraIndex) >= model_.cameras.size())
      reader_.bad("camera index out of range");
    const auto& cam = model_.cameras[cameraIndex];
    SceneCamera c;
    c.position = glm::dvec3(world * glm::dvec4(0, 0, 0, 1));
    c.target = c.position + glm::normalize(glm::dvec3(world * glm::dvec4(0, 0, -1, 0)));
    c.up = glm::normalize(glm::dvec3(world * glm::dvec4(0, 1, 0, 0)));
    if (cam.type == "perspective") {
      c.yfovRad = cam.perspective.yfov;
      c.nearM = cam.perspective.znear;
      if (cam.perspective.zfar > 0) c.farM = cam.perspective.zfar;
    }
    scene_.camera = c;
  }

  // A file without lights would show only the ambient term: light it from above-front-left,
  // as a photographer's key light would.
  void addKeyLight() {
    Light key;
    key.type = Light::Type::Directional;
    key.direction = glm::normalize(glm::vec3(0.4f, -0.7f, -0.6f));
    key.color = glm::vec3(1.5f * 3.14159265f);  // a white surface facing it: radiance 1.5
    scene_.lights.push_back(key);
    scene_.summary.keyLightAdded = true;
  }

  void addLight(int lightIndex, const glm::dmat4& world) {
    if (lightIndex < 0 || static_cast<size_t>(lightIndex) >= model_.lights.size())
      reader_.bad("KHR_lights_punctual light " + std::to_string(lightIndex) + " does not exist");
    const auto& l = model_.lights[lightIndex];
    Light light;
    const glm::vec3 color =
        l.color.size() == 3 ? glm::vec3(glm::make_vec3(l.color.data())) : glm::vec3(1.0f);
    light.color = color * static_cast<float>(l.intensity) / kLumensPerWatt;
    light.range = static_cast<float>(l.range);
    light.position = glm::vec3(world * glm::dvec4(0, 0, 0, 1));
    light.direction = glm::normalize(glm::vec3(world * glm::dvec4(0, 0, -1, 0)));
    if (l.type == "directional") {
      light.type = Light::Type::Directional;
    } else if (l.type == "point") {
      light.type = Light::Type::Point;
    } else if (l.type == "spot") {
      light.type = Light::Type::Spot;
      light.innerConeRad = static_cast<float>(l.spot.innerConeAngle);
      light.outerConeRad = static_cast<float>(l.spot.outerConeAngle);
    } else {
      reader_.bad("KHR_lights_punctual light " + std::to_string(lightIndex) + " has type \"" +
                  l.type + "\" (directional, point or spot)");
    }
    scene_.lights.push_back(light);
  }

  const tinygltf::Model& model_;
  GltfReader reader_;
  const std::string& path_;
  SceneLoadOptions options_;
  Scene scene_;
  std::vector<std::string> warnings_;
  int camerasSeen_ = 0;
  std::set<int> animatedNodes_;  // moved by a translation, rotation or scale channel
};

}  // namespace

namespace {
void throwIfFailed(bool ok, std::string err, const std::string& name) {
  if (ok && err.empty()) return;
  while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
  throw InputError(name + ": cannot load glTF: " + (err.empty() ? "unknown error" : err));
}

bool refuseRead(std::vector<unsigned char>*, std::string* err, const std::string& path, void*) {
  if (err) *err += "external file " + path + " is not read from memory input\n";
  return false;
}
std::string sameName(const std::string& path, void*) {
  return path;
}

// tinygltf's warnings and the flattener's, each on its own line, once the file has loaded.
Scene flatten(const tinygltf::Model& model, const std::string& tinygltfWarnings,
              const std::string& name, const SceneLoadOptions& options) {
  GltfFlattener flattener(model, name, options);
  Scene scene = flattener.run();
  std::istringstream lines(tinygltfWarnings);
  for (std::string line; std::getline(lines, line);)
    if (!line.empty()) std::cerr << "warning: " << name << ": " << line << "\n";
  for (const auto& w : flattener.warnings()) std::cerr << "warning: " << name << ": " << w << "\n";
  return scene;
}
}  // namespace

Scene loadGltfScene(const std::string& path, const SceneLoadOptions& options) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  const bool binary = path.size() > 4 && path.substr(path.size() - 4) == ".glb";
  const bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                         : loader.LoadASCIIFromFile(&model, &err, &warn, path);
  throwIfFailed(ok, err, path);
  return flatten(model, warn, path, options);
}

Scene loadGltfSceneFromMemory(const std::string& bytes, const std::string& name,
                              const SceneLoadOptions& options) {
  tinygltf::TinyGLTF loader;
  tinygltf::FsCallbacks noFiles{};
  noFiles.FileExists = [](const std::string&, void*) { return false; };
  noFiles.ExpandFilePath = sameName;
  noFiles.ReadWholeFile = refuseRead;
  noFiles.WriteWholeFile = [](std::string*, const std::string&, const std::vector<unsigned char>&,
                              void*) { return false; };
  loader.SetFsCallbacks(noFiles);
  tinygltf::Model model;
  std::string err, warn;
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const bool binary = bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0;
  const bool ok =
      binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, data, unsigned(bytes.size()), "")
             : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), unsigned(bytes.size()),
                                          "");
  throwIfFailed(ok, err, name);
  return flatten(model, warn, name, options);
}

}  // namespace dof
