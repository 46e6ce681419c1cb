#include "accumulation/aperture_samples.h"

#include <algorithm>
#include <cmath>

namespace dof {
namespace {

constexpr double kPi = 3.14159265358979323846;

// R2: the 2D sequence with the plastic number; consecutive prefixes stay well spread.
glm::dvec2 r2(int i, double offset) {
  constexpr double g = 1.32471795724474602596;
  return glm::fract(glm::dvec2(offset) + glm::dvec2(1.0 / g, 1.0 / (g * g)) * double(i + 1));
}

glm::dvec2 concentricDisk(glm::dvec2 u) {
  const glm::dvec2 p = u * 2.0 - 1.0;
  if (p.x == 0.0 && p.y == 0.0) return p;
  double r, theta;
  if (std::abs(p.x) > std::abs(p.y)) {
    r = p.x;
    theta = kPi / 4.0 * (p.y / p.x);
  } else {
    r = p.y;
    theta = kPi / 2.0 - kPi / 4.0 * (p.x / p.y);
  }
  return r * glm::dvec2(std::cos(theta), std::sin(theta));
}

// Uniform over the regular N-gon inscribed in the unit circle: u.x picks a triangle
// (centre, vertex k, vertex k+1) of equal area and then a position in it.
glm::dvec2 polygon(glm::dvec2 u, int n, double rotationDeg) {
  const double scaled = u.x * n;
  const int k = std::min(n - 1, static_cast<int>(scaled));
  const double a = scaled - k;  // reused, stratified within the triangle
  const double base = kPi / n + rotationDeg * kPi / 180.0;
  const glm::dvec2 v0(std::cos(base + 2.0 * kPi * k / n), std::sin(base + 2.0 * kPi * k / n));
  const glm::dvec2 v1(std::cos(base + 2.0 * kPi * (k + 1) / n),
                      std::sin(base + 2.0 * kPi * (k + 1) / n));
  const double s = std::sqrt(u.y);  // area-uniform distance from the centre
  return s * glm::mix(v0, v1, a);
}

}  // namespace

std::vector<LensSample> apertureSamples(int count, int blades, double rotationDeg) {
  std::vector<LensSample> out(static_cast<size_t>(std::max(count, 0)));
  for (int i = 0; i < count; ++i) {
    const glm::dvec2 u = r2(i, 0.5);
    out[i].lens = blades >= 3 ? polygon(u, blades, rotationDeg) : concentricDisk(u);
    out[i].jitter = r2(i, 0.2718) - 0.5;
  }
  return out;
}

int samplesForCoc(double maxCocPx, int cap) {
  const double area = kPi * maxCocPx * maxCocPx / 4.0;
  return std::clamp(static_cast<int>(std::ceil(area / 4.0)), 1, std::max(cap, 1));
}

}  // namespace dof
