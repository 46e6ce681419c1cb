#pragma once
// Points on the lens for the accumulation buffer: stratified over the aperture's shape (a disk
// or the camera's N-gon, the same shape the PSF has), with a sub-pixel jitter each.
#include <glm/glm.hpp>
#include <vector>

namespace dof {

struct LensSample {
  glm::dvec2 lens;    // on the unit aperture (radius 1), x right, y up
  glm::dvec2 jitter;  // sub-pixel offset in pixels, in [−0.5, 0.5)²
};

// `count` samples from the R2 low-discrepancy sequence (Roberts 2018), mapped to the disk by
// Shirley's concentric map, or to the N-gon by its triangles; jitter from a second R2 stream.
std::vector<LensSample> apertureSamples(int count, int blades, double rotationDeg);

// Samples by the introduction's rule: one per 4 px of the largest CoC's area, capped.
int samplesForCoc(double maxCocPx, int cap);

}  // namespace dof
