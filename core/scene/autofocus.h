#pragma once
// Autofocus: the planar depth of the nearest surface a camera's ray through a pixel meets, found
// on the CPU against every triangle (no GL: `dofgraph lens --scene` reports the same focus a
// render uses). Alpha-cut texels count as surface: a leaf card's cut-out is hit too.
#include <glm/glm.hpp>
#include <optional>

#include "lens/lens.h"
#include "scene/scene.h"

namespace dof {

// The ray parameter of the nearest triangle `origin + t·direction` meets with t > minT.
std::optional<double> nearestHit(const Scene& scene, glm::dvec3 origin, glm::dvec3 direction,
                                 double minT);

// Planar depth along the camera's axis of what the ray through `pixel` (x right, y down, from the
// top-left corner, in pixels of a `size` image) meets first, beyond the near plane; nothing
// where it meets only sky.
std::optional<double> autofocusDepth(const Scene& scene, const Camera& camera, glm::ivec2 size,
                                     glm::dvec2 pixel);

}  // namespace dof
