#pragma once
// The gather's tap pattern: concentric rings over the aperture's shape (a disk or the camera's
// N-gon, oriented as the bokeh behind the focus looks), each tap standing for the same area.
#include <glm/glm.hpp>
#include <vector>

namespace dof {

struct GatherTap {
  glm::vec2 offset;  // on the unit aperture shape, x right, y up
  float gauge;       // the shape's norm of the offset: 1 on its rim, 0 at the centre
};

// 1 + 4·rings·(rings + 1) taps: the centre, then ring i of 8i taps at radius i/(rings + ½)
// (every tap the centre of an equal share of the shape), odd rings turned half a step. The
// N-gon's vertices sit where the PSF has them: π/N + rotation + 2πk/N.
std::vector<GatherTap> gatherTaps(int rings, int blades, double rotationDeg);

// The spacing between rings, as a share of the gather's radius: 1 / (rings + ½).
inline float ringSpacing(int rings) {
  return 1.0f / (static_cast<float>(rings) + 0.5f);
}

}  // namespace dof
