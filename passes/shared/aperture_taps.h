#pragma once
// The tap pattern of the passes that gather (gather, sayg): concentric rings over the
// aperture's shape (a disk or the camera's N-gon, oriented as the bokeh behind the focus
// looks), each tap standing for the same area.
#include <glm/glm.hpp>
#include <vector>

#include "gl/gl.h"
#include "graph/params.h"
#include "lens/lens.h"

namespace dof {

struct GatherTap {
  glm::vec2 offset;   // on the unit aperture shape, x right, y up
  float gauge;        // the shape's norm of the offset: 1 on its rim, 0 at the centre
  float mirrorGauge;  // the shape's norm of −offset (the same but for an odd N-gon)
};

// 1 + 4·rings·(rings + 1) taps: the centre, then ring i of 8i taps at radius i/(rings + ½)
// (every tap the centre of an equal share of the shape), odd rings turned half a step. The
// N-gon's vertices sit where the PSF has them: π/N + rotation + 2πk/N.
std::vector<GatherTap> gatherTaps(int rings, int blades, double rotationDeg);

// The spacing between rings, as a share of the gather's radius: 1 / (rings + ½).
inline float ringSpacing(int rings) {
  return 1.0f / (static_cast<float>(rings) + 0.5f);
}

// The "rings" parameter of a pass that gathers on these taps.
inline ParamDecl ringsParam() {
  return {.name = "rings",
          .type = ParamType::Int,
          .defaultValue = 3,
          .min = 1.0,
          .max = 8.0,
          .doc = "rings of taps: 1 + 4·rings·(rings + 1) taps (3: 49, 4: 81)"};
}

// The taps as a shader storage buffer of vec4 (offset, gauge, mirror gauge), rebuilt when the
// camera's aperture changes.
class ApertureTapBuffer {
 public:
  explicit ApertureTapBuffer(int rings) : rings_(rings) {}
  void update(const Camera& camera);
  GLuint id() const { return buffer_.id(); }
  int count() const { return count_; }
  int rings() const { return rings_; }

 private:
  int rings_;
  GlBuffer buffer_;
  int count_ = 0;
  int blades_ = -1;
  double rotationDeg_ = 0.0;
};

}  // namespace dof
