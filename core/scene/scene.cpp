#include "scene/scene.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "base/error.h"
#include "base/text.h"

namespace dof {

namespace {

bool finite(const glm::vec3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

}  // namespace

void Scene::computeBounds() {
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  bool any = false;
  for (const auto& v : vertices) {
    if (!finite(v.position)) continue;
    lo = glm::min(lo, v.position);
    hi = glm::max(hi, v.position);
    any = true;
  }
  // Once here, not each frame: forward tells a frame wholly in focus from these boxes
  // (scene/visible_depth.h).
  for (DrawRange& draw : draws) {
    draw.boxMin = glm::vec3(std::numeric_limits<float>::max());
    draw.boxMax = glm::vec3(-std::numeric_limits<float>::max());
    for (uint32_t i = draw.firstIndex; i < draw.firstIndex + draw.indexCount; ++i) {
      const glm::vec3& p = vertices[indices[i]].position;
      if (!finite(p)) continue;
      draw.boxMin = glm::min(draw.boxMin, p);
      draw.boxMax = glm::max(draw.boxMax, p);
    }
  }
  boundsMin = any ? lo : glm::vec3(0.0f);
  boundsMax = any ? hi : glm::vec3(0.0f);
  framingMin = boundsMin;
  framingMax = boundsMax;
  if (vertices.size() < 20) return;
  // Widened by the share the percentiles leave out, so a model spread evenly keeps its extent.
  std::vector<float> axis(vertices.size());
  for (int a = 0; a < 3; ++a) {
    for (size_t i = 0; i < vertices.size(); ++i) axis[i] = vertices[i].position[a];
    auto at = [&](double q) {
      auto nth = axis.begin() + static_cast<std::ptrdiff_t>(q * double(axis.size() - 1));
      std::nth_element(axis.begin(), nth, axis.end());
      return *nth;
    };
    const float p5 = at(0.05), p95 = at(0.95), margin = (p95 - p5) * (0.05f / 0.9f);
    framingMin[a] = std::max(boundsMin[a], p5 - margin);
    framingMax[a] = std::min(boundsMax[a], p95 + margin);
  }
}

std::string describeScene(const Scene& scene) {
  int byMode[3] = {0, 0, 0}, transmissive = 0;
  for (const Material& m : scene.materials) {
    ++byMode[static_cast<int>(m.alphaMode)];
    transmissive += m.transmission > 0.0f;
  }
  int lights[3] = {0, 0, 0};
  for (const Light& l : scene.lights) ++lights[static_cast<int>(l.type)];
  auto vec = [](glm::vec3 v) {
    return "(" + formatNumber(v.x) + ", " + formatNumber(v.y) + ", " + formatNumber(v.z) + ")";
  };
  const SceneSummary& s = scene.summary;
  std::string out = "scene " + scene.name + ":\n";
  out += "  meshes " + std::to_string(s.meshes) + ", triangles " +
         std::to_string(scene.triangleCount()) + ", vertices " +
         std::to_string(scene.vertices.size()) + "\n";
  out += "  materials " + std::to_string(scene.materials.size()) + " (opaque " +
         std::to_string(byMode[0]) + ", mask " + std::to_string(byMode[1]) + ", blend " +
         std::to_string(byMode[2]) + ", transmissive " + std::to_string(transmissive) + ")\n";
  out += "  textures " + std::to_string(s.textures) + ", images " +
         std::to_string(scene.images.size()) + "\n";
  out += "  lights " + std::to_string(scene.lights.size()) + " (directional " +
         std::to_string(lights[0]) + ", point " + std::to_string(lights[1]) + ", spot " +
         std::to_string(lights[2]) +
         (s.keyLightAdded ? "; a key light: the file has none)\n" : ")\n");
  out += "  cameras " + std::to_string(s.cameras) + (scene.camera ? " (one used)" : "") + "\n";
  out += "  bounds " + vec(scene.boundsMin) + " to " + vec(scene.boundsMax) + ", framed " +
         vec(scene.framingMin) + " to " + vec(scene.framingMax) + "\n";
  out += "  extensions ignored: " +
         (s.ignoredExtensions.empty() ? std::string("none") : join(s.ignoredExtensions, ", ")) +
         "\n";
  if (!s.approximatedExtensions.empty())
    out += "  extensions approximated: " + join(s.approximatedExtensions, ", ") + "\n";
  return out;
}

void generateTangents(std::vector<Vertex>& vertices, const std::vector<uint32_t>& indices,
                      uint32_t firstVertex) {
  std::vector<glm::vec3> tan(vertices.size() - firstVertex, glm::vec3(0.0f));
  std::vector<glm::vec3> bit(tan.size(), glm::vec3(0.0f));
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    const Vertex& a = vertices[indices[t]];
    const Vertex& b = vertices[indices[t + 1]];
    const Vertex& c = vertices[indices[t + 2]];
    const glm::vec3 e1 = b.position - a.position, e2 = c.position - a.position;
    const glm::vec2 d1 = b.uv - a.uv, d2 = c.uv - a.uv;
    const float det = d1.x * d2.y - d2.x * d1.y;
    if (std::abs(det) < 1e-12f) continue;
    const glm::vec3 s = (e1 * d2.y - e2 * d1.y) / det;
    const glm::vec3 u = (e2 * d1.x - e1 * d2.x) / det;
    for (int k = 0; k < 3; ++k) {
      tan[indices[t + k] - firstVertex] += s;
      bit[indices[t + k] - firstVertex] += u;
    }
  }
  for (size_t i = 0; i < tan.size(); ++i) {
    Vertex& v = vertices[firstVertex + i];
    glm::vec3 t = tan[i] - v.normal * glm::dot(v.normal, tan[i]);
    if (glm::dot(t, t) < 1e-20f) {  // no usable UVs: any vector perpendicular to the normal
      t = glm::cross(v.normal,
                     std::abs(v.normal.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0));
    }
    t = glm::normalize(t);
    const float w = glm::dot(glm::cross(v.normal, t), bit[i]) < 0.0f ? -1.0f : 1.0f;
    v.tangent = glm::vec4(t, w);
  }
}

namespace {
const std::string kBuiltinPrefix = "builtin:";
}  // namespace

bool isBuiltinSceneSpec(const std::string& spec) {
  return spec.rfind(kBuiltinPrefix, 0) == 0;
}

Scene loadScene(const std::string& spec, const SceneLoadOptions& options) {
  if (isBuiltinSceneSpec(spec)) return makeBuiltinScene(spec.substr(kBuiltinPrefix.size()));
  if (!std::filesystem::is_regular_file(spec)) throw InputError(spec + ": scene file not found");
  const auto ext = std::filesystem::path(spec).extension().string();
  if (ext != ".gltf" && ext != ".glb")
    throw InputError(spec + ": a scene is a .gltf or .glb file or builtin:NAME (" +
                     join(builtinSceneNames(), ", ") + ")");
  return loadGltfScene(spec, options);
}

std::shared_ptr<const Scene> SceneCache::load(const std::string& spec,
                                              const SceneLoadOptions& options) {
  if (!scene_ || spec != spec_ || options.cameraIndex != cameraIndex_) {
    scene_.reset();  // a failed load leaves nothing stale behind
    scene_ = std::make_shared<const Scene>(loadScene(spec, options));
    spec_ = spec;
    cameraIndex_ = options.cameraIndex;
  }
  return scene_;
}

}  // namespace dof
