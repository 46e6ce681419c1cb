#include "scene/visible_depth.h"

#include <algorithm>

namespace dof {
namespace {

// Whether a box whose corners are `clip` (clip space) lies wholly outside one side plane of the
// frustum (near and far are the caller's: the projection's Z is reversed).
bool outsideOnePlane(const glm::vec4 (&clip)[8]) {
  for (int axis = 0; axis < 2; ++axis)
    for (float side : {-1.0f, 1.0f}) {
      bool allOut = true;
      for (const glm::vec4& c : clip) allOut = allOut && side * c[axis] > c.w;
      if (allOut) return true;
    }
  return false;
}

}  // namespace

DepthRange visibleDepthRange(const Scene& scene, const ViewUniforms& view, double nearM) {
  DepthRange range;
  const glm::mat4 viewProjection = view.projection * view.view;
  for (const DrawRange& draw : scene.draws) {
    const glm::vec3 &lo = draw.boxMin, &hi = draw.boxMax;
    if (lo.x > hi.x) continue;  // no finite vertex
    glm::vec4 clip[8];
    double nearest = 1e300, farthest = -1e300;
    for (int c = 0; c < 8; ++c) {
      const glm::vec4 corner((c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z,
                             1.0f);
      clip[c] = viewProjection * corner;
      const double z = -(view.view * corner).z;
      nearest = std::min(nearest, z);
      farthest = std::max(farthest, z);
    }
    if (farthest <= nearM || outsideOnePlane(clip)) continue;
    nearest = std::max(nearest, nearM);
    range.nearest = range.any ? std::min(range.nearest, nearest) : nearest;
    range.farthest = range.any ? std::max(range.farthest, farthest) : farthest;
    range.any = true;
  }
  return range;
}

}  // namespace dof
