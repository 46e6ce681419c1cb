// glTF 2.0 through tinygltf, flattened to world space.
#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <iostream>
#include <set>

#include "base/error.h"
#include "scene/gltf_accessors.h"
#include "scene/scene.h"

namespace dof {
namespace {

// glTF light intensities are photometric (lux, candela); the forward shading is in linear
// units where 683 lm/W and the Lambert 1/π fold into one factor.
constexpr float kPhotometricToLinear = 1.0f / (683.0f * 3.14159265f);

const std::set<std::string> kSupportedExtensions = {
    "KHR_lights_punctual", "KHR_materials_emissive_strength", "KHR_materials_unlit"};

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

  Scene run() {
    scene_.name = path_;
    checkExtensions();
    for (const auto& image : model_.images) scene_.images.push_back(convertImage(image));
    for (const auto& m : model_.materials) scene_.materials.push_back(convertMaterial(m));
    scene_.materials.push_back(Material{});  // the default, for primitives without one
    const int sceneIndex = model_.defaultScene >= 0 ? model_.defaultScene : 0;
    if (!model_.scenes.empty()) {
      if (static_cast<size_t>(sceneIndex) >= model_.scenes.size())
        reader_.bad("scene index out of range");
      for (int node : model_.scenes[sceneIndex].nodes) visit(node, glm::dmat4(1.0), 0);
    }
    if (options_.cameraIndex > 0 && camerasSeen_ <= options_.cameraIndex && camerasSeen_ > 0)
      reader_.bad("--camera-index " + std::to_string(options_.cameraIndex) + " but the file has " +
                  std::to_string(camerasSeen_) + " camera node(s)");
    if (scene_.lights.empty()) addKeyLight();
    scene_.computeBounds();
    return std::move(scene_);
  }

 private:
  void checkExtensions() {
    for (const auto& ext : model_.extensionsRequired)
      if (!kSupportedExtensions.count(ext))
        reader_.bad("required extension " + ext + " is not supported (supported: " +
                    "KHR_lights_punctual, KHR_materials_emissive_strength, KHR_materials_unlit)");
    for (const auto& ext : model_.extensionsUsed)
      if (!kSupportedExtensions.count(ext))
        std::cerr << "warning: " << path_ << ": optional extension " << ext << " is ignored\n";
  }

  int textureImage(int textureIndex) const {
    if (textureIndex < 0 || static_cast<size_t>(textureIndex) >= model_.textures.size()) return -1;
    const int source = model_.textures[textureIndex].source;
    if (source < 0 || static_cast<size_t>(source) >= scene_.images.size()) return -1;
    return scene_.images[source].pixels.empty() ? -1 : source;
  }

  Material convertMaterial(const tinygltf::Material& m) const {
    Material out;
    const auto& pbr = m.pbrMetallicRoughness;
    if (pbr.baseColorFactor.size() == 4)
      out.baseColor = glm::vec4(glm::make_vec4(pbr.baseColorFactor.data()));
    out.baseColorTexture = textureImage(pbr.baseColorTexture.index);
    out.normalTexture = textureImage(m.normalTexture.index);
    out.emissiveTexture = textureImage(m.emissiveTexture.index);
    if (m.emissiveFactor.size() == 3)
      out.emissive = glm::vec3(glm::make_vec3(m.emissiveFactor.data()));
    if (auto it = m.extensions.find("KHR_materials_emissive_strength"); it != m.extensions.end())
      if (it->second.Has("emissiveStrength"))
        out.emissive *= static_cast<float>(it->second.Get("emissiveStrength").GetNumberAsDouble());
    out.unlit = m.extensions.count("KHR_materials_unlit") > 0;
    if (m.alphaMode == "MASK") out.alphaMode = AlphaMode::Mask;
    if (m.alphaMode == "BLEND") out.alphaMode = AlphaMode::Blend;
    out.alphaCutoff = static_cast<float>(m.alphaCutoff);
    out.doubleSided = m.doubleSided;
    return out;
  }

  void visit(int nodeIndex, const glm::dmat4& parent, int depth) {
    if (nodeIndex < 0 || static_cast<size_t>(nodeIndex) >= model_.nodes.size() || depth > 64)
      reader_.bad("node " + std::to_string(nodeIndex) + " is out of range or the hierarchy loops");
    const auto& node = model_.nodes[nodeIndex];
    const glm::dmat4 world = parent * localTransform(node);
    if (node.mesh >= 0) addMesh(node.mesh, world);
    if (node.camera >= 0) addCamera(node.camera, world);
    if (auto it = node.extensions.find("KHR_lights_punctual"); it != node.extensions.end())
      addLight(it->second.Get("light").GetNumberAsInt(), world);
    for (int child : node.children) visit(child, world, depth + 1);
  }

  void addMesh(int meshIndex, const glm::dmat4& world) {
    if (static_cast<size_t>(meshIndex) >= model_.meshes.size())
      reader_.bad("mesh index out of range");
    const glm::mat4 toWorld(world);
    const glm::mat3 normalToWorld = glm::transpose(glm::inverse(glm::mat3(toWorld)));
    const bool mirrored = glm::determinant(glm::mat3(toWorld)) < 0.0f;
    for (const auto& prim : model_.meshes[meshIndex].primitives) {
      if (prim.mode != TINYGLTF_MODE_TRIANGLES) {
        std::cerr << "warning: " << path_ << ": a primitive that is not triangles is skipped\n";
        continue;
      }
      auto pos = prim.attributes.find("POSITION");
      if (pos == prim.attributes.end()) reader_.bad("a primitive has no POSITION");
      const auto positions = reader_.readFloats(pos->second, 3);
      const size_t count = positions.size() / 3;
      auto optional = [&](const char* name, int comps) {
        auto it = prim.attributes.find(name);
        std::vector<float> v = it == prim.attributes.end() ? std::vector<float>{}
                                                           : reader_.readFloats(it->second, comps);
        if (!v.empty() && v.size() != count * comps)
          reader_.bad(std::string("attribute ") + name + " has a different count from POSITION");
        return v;
      };
      const auto normals = optional("NORMAL", 3);
      const auto uvs = optional("TEXCOORD_0", 2);
      const auto tangents = optional("TANGENT", 4);

      std::vector<uint32_t> indices;
      if (prim.indices >= 0) {
        indices = reader_.readIndices(prim.indices);
      } else {
        indices.resize(count);
        for (size_t i = 0; i < count; ++i) indices[i] = static_cast<uint32_t>(i);
      }
      indices.resize(indices.size() / 3 * 3);
      for (uint32_t i : indices)
        if (i >= count)
          reader_.bad("an index (" + std::to_string(i) + ") is past the vertex count");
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
      // A triangle with a NaN or infinite corner has no place in the picture: drop it, say so.
      const uint32_t first = static_cast<uint32_t>(scene_.indices.size());
      size_t dropped = 0;
      for (size_t t = 0; t < indices.size(); t += 3) {
        bool finite = true;
        for (int k = 0; k < 3; ++k) {
          const glm::vec3& p = scene_.vertices[base + indices[t + k]].position;
          finite = finite && std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
        }
        if (!finite) {
          ++dropped;
          continue;
        }
        for (int k = 0; k < 3; ++k) scene_.indices.push_back(base + indices[t + k]);
      }
      if (dropped)
        std::cerr << "warning: " << path_ << ": " << dropped
                  << " triangle(s) with non-finite vertex positions dropped\n";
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
    key.color = glm::vec3(1.5f);
    scene_.lights.push_back(key);
  }

  void addLight(int lightIndex, const glm::dmat4& world) {
    if (lightIndex < 0 || static_cast<size_t>(lightIndex) >= model_.lights.size())
      reader_.bad("KHR_lights_punctual light " + std::to_string(lightIndex) + " does not exist");
    const auto& l = model_.lights[lightIndex];
    Light light;
    const glm::vec3 color =
        l.color.size() == 3 ? glm::vec3(glm::make_vec3(l.color.data())) : glm::vec3(1.0f);
    light.color = color * static_cast<float>(l.intensity) * kPhotometricToLinear;
    light.position = glm::vec3(world * glm::dvec4(0, 0, 0, 1));
    light.direction = glm::normalize(glm::vec3(world * glm::dvec4(0, 0, -1, 0)));
    if (l.type == "directional") {
      light.type = Light::Type::Directional;
    } else if (l.type == "point") {
      light.type = Light::Type::Point;
    } else {
      std::cerr << "warning: " << path_ << ": " << l.type << " light treated as a point light\n";
      light.type = Light::Type::Point;
    }
    scene_.lights.push_back(light);
  }

  const tinygltf::Model& model_;
  GltfReader reader_;
  const std::string& path_;
  SceneLoadOptions options_;
  Scene scene_;
  int camerasSeen_ = 0;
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
}  // namespace

Scene loadGltfScene(const std::string& path, const SceneLoadOptions& options) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  const bool binary = path.size() > 4 && path.substr(path.size() - 4) == ".glb";
  const bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                         : loader.LoadASCIIFromFile(&model, &err, &warn, path);
  throwIfFailed(ok, err, path);
  return GltfFlattener(model, path, options).run();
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
  return GltfFlattener(model, name, options).run();
}

}  // namespace dof
