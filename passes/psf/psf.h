#pragma once
// Point-spread functions: the shape and intensity of one out-of-focus point, on the unit
// square that the CoC's diameter spans (x right, y up, as the bokeh of a point behind the
// focus plane looks in the image). Each channel integrates to exactly one, so Kn comes from
// the PSF itself and every sprite weighs one.
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace dof {

struct PsfSpec {
  int blades = 0;                // 0: a disk; N ≥ 3: a regular N-gon inscribed in the aperture
  double rotationDeg = 0.0;      // Blender's: vertices at π/N + rotation + 2πk/N
  glm::dvec3 channelScale{1.0};  // per-channel radius (chromatic aberration)
  double spherical = 0.0;        // −1..1: intensity toward the rim (>0) or the centre (<0)
  std::string file;              // a PNG to use instead of a shape
  int resolution = 256;

  bool operator==(const PsfSpec&) const = default;
};

struct Psf {
  int n = 0;
  std::vector<glm::vec4> texels;  // n×n, rows bottom-up; rgb per channel, a their mean
  glm::dvec3 kn{0.0};             // 1 / ∫PSF of the raw shape per channel: the thesis' Kn
};

// Throws InputError for an unreadable file or a PSF that is zero everywhere.
Psf makePsf(const PsfSpec& spec);
// (n+1)×(n+1): texel (i, j) holds the integral over [0, i/n] × [0, j/n]; the last is one.
std::vector<glm::vec4> summedAreaTable(const Psf& psf);

}  // namespace dof
