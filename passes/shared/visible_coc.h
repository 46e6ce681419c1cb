#pragma once
// The least and largest CoC the view can see of the scene, the sky's included: from the planar
// depths of the draws in the frustum (scene/visible_depth.h; the CoC is monotonic either side
// of the focus). Coarse but conservative, so a pass can tell on the CPU that a frame holds
// nothing blurred (skip what only blur needs) or nothing in focus.
#include "graph/pass.h"

namespace dof {

struct VisibleCoc {
  double least = 0.0;    // pixels: no visible surface, nor the sky, has a smaller CoC
  double largest = 0.0;  // none has a larger one
};

VisibleCoc visibleCocOf(PassContext& ctx);

}  // namespace dof
