#include "shared/visible_coc.h"

#include <algorithm>
#include <cmath>

#include "scene/gpu_scene.h"
#include "scene/visible_depth.h"

namespace dof {

VisibleCoc visibleCocOf(PassContext& ctx) {
  const Lens lens = ctx.lens();
  const Camera& camera = ctx.camera();
  const DepthRange seen = visibleDepthRange(
      ctx.scene().scene(), viewUniformsFor(camera, ctx.outputSize()), camera.nearM);
  const double sky = lens.cocPixelsAtInfinity();
  if (!seen.any) return {sky, sky};
  const double a = std::abs(lens.signedCocPixels(seen.nearest)),
               b = std::abs(lens.signedCocPixels(seen.farthest));
  const double focus = camera.focusDistanceM;
  const double least = seen.nearest <= focus && focus <= seen.farthest ? 0.0 : std::min(a, b);
  return {std::min(least, sky), std::max({a, b, sky})};
}

}  // namespace dof
