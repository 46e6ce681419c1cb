#pragma once
// Points on the lens for the accumulation buffer: spread over the aperture's shape (a disk or
// the camera's N-gon, the same shape the PSF has), with a sub-pixel jitter each. Lens position
// and jitter are two projections of one 4-D low-discrepancy point set, so every (lens, pixel)
// pair is equally likely: a jitter tied to its lens sample shears the blur kernel.
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace dof {

struct LensSample {
  glm::dvec2 lens;    // on the unit aperture (radius 1), x right, y up
  glm::dvec2 jitter;  // sub-pixel offset in pixels, in [−0.5, 0.5)²
};

// `count` samples of a 4-D Sobol set, Owen-scrambled and index-shuffled by `seed` (Burley
// 2020): dimensions 1-2 mapped to the disk by Shirley's concentric map or to the N-gon by its
// triangles, dimensions 3-4 to the jitter. Each pair of dimensions is stratified; another seed
// gives an independent set of the same quality.
std::vector<LensSample> apertureSamples(int count, int blades, double rotationDeg,
                                        uint32_t seed = 0);

// Samples by the introduction's rule: one per 4 px of the largest CoC's area, capped.
int samplesForCoc(double maxCocPx, int cap);

}  // namespace dof
