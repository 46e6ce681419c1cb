#include "scene/scene.h"

#include <cmath>
#include <filesystem>
#include <limits>

#include "base/error.h"
#include "base/text.h"

namespace dof {

void Scene::computeBounds() {
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  bool any = false;
  for (const auto& v : vertices) {
    if (!std::isfinite(v.position.x) || !std::isfinite(v.position.y) ||
        !std::isfinite(v.position.z))
      continue;
    lo = glm::min(lo, v.position);
    hi = glm::max(hi, v.position);
    any = true;
  }
  boundsMin = any ? lo : glm::vec3(0.0f);
  boundsMax = any ? hi : glm::vec3(0.0f);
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
