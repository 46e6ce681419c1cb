#pragma once
// The planar depths a view can see of a scene, bounded draw by draw: each draw range's box
// (Scene::computeBounds), if any of it lies in the view's frustum, adds its depths (clipped to
// the near plane). Coarse but conservative, so a pass can tell from it that a frame holds
// nothing blurred, or nothing sharp.
#include "scene/gpu_scene.h"
#include "scene/scene.h"

namespace dof {

struct DepthRange {
  bool any = false;  // some draw's box reaches into the frustum
  double nearest = 0.0, farthest = 0.0;
};

DepthRange visibleDepthRange(const Scene& scene, const ViewUniforms& view, double nearM);

}  // namespace dof
