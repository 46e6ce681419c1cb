#pragma once
// The graph file's `camera` and `background` blocks (with --set applied), resolved against a
// scene: a field the block gives wins, then the scene's own camera, then a framing of the
// scene's bounds.
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "base/error.h"
#include "lens/lens.h"
#include "scene/scene.h"

namespace dof {

struct Background {
  glm::vec3 color{0.0f};          // linear RGB, where there is no environment
  std::string environmentPath{};  // equirectangular .hdr at infinity, or empty
  // Radiance of a uniform white sky lighting the scene where there is no environment (which
  // lights it otherwise): read by every pass that shades.
  float ambient = 0.08f;
};

// The fields a graph file's `camera` and `background` blocks may hold (graph.schema.json's too).
extern const std::vector<std::string> kCameraFields;
extern const std::vector<std::string> kBackgroundFields;

// Throws InputError naming `where` and the field ("camera.f_number") for a mistake.
Camera resolveCamera(const nlohmann::json& block, const Scene& scene, glm::ivec2 size,
                     const Where& where);
Background resolveBackground(const nlohmann::json& block, const Where& where);

}  // namespace dof
