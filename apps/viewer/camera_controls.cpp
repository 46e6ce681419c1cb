#include "camera_controls.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <vector>

namespace dof::viewer {
namespace {

// The value after `current` in an ascending list, in `direction`; the end where there is none.
// A value within 1% of a list entry counts as that entry.
double step(const std::vector<double>& values, double current, int direction) {
  if (direction > 0) {
    for (double v : values)
      if (v > current * 1.01) return v;
    return std::max(current, values.back());
  }
  for (auto it = values.rbegin(); it != values.rend(); ++it)
    if (*it < current / 1.01) return *it;
  return std::min(current, values.front());
}

}  // namespace

Camera orbit(const Camera& camera, double yawRad, double pitchRad) {
  Camera c = camera;
  const glm::dvec3 up = glm::normalize(c.up);
  glm::dvec3 offset = c.position - c.target;
  const double distance = glm::length(offset);
  offset = glm::dvec3(glm::rotate(glm::dmat4(1.0), yawRad, up) * glm::dvec4(offset, 0.0));
  // Pitch, limited so the view never lines up with `up` (the view matrix needs them apart).
  const double limit = glm::radians(1.0);
  const double polar = std::acos(std::clamp(glm::dot(offset / distance, up), -1.0, 1.0));
  const double newPolar = std::clamp(polar - pitchRad, limit, glm::pi<double>() - limit);
  const glm::dvec3 right = glm::normalize(glm::cross(up, offset));
  offset =
      glm::dvec3(glm::rotate(glm::dmat4(1.0), newPolar - polar, right) * glm::dvec4(offset, 0.0));
  c.position = c.target + offset;
  return c;
}

Camera pan(const Camera& camera, glm::dvec2 pixels, glm::ivec2 size) {
  Camera c = camera;
  const glm::dvec3 forward = c.target - c.position;
  const double distance = glm::length(forward);
  const glm::dvec3 right = glm::normalize(glm::cross(forward, c.up));
  const glm::dvec3 up = glm::normalize(glm::cross(right, forward));
  // At the target's distance the image is distance·S/f wide.
  const double metresPerPixel = distance * c.sensorWidthMm / c.focalLengthMm / size.x;
  const glm::dvec3 move = (-pixels.x * right + pixels.y * up) * metresPerPixel;
  c.position += move;
  c.target += move;
  return c;
}

Camera dolly(const Camera& camera, double steps) {
  Camera c = camera;
  const glm::dvec3 offset = c.position - c.target;
  const double distance = glm::length(offset);
  const double wanted = std::max(distance * std::pow(0.85, steps), 1e-6);
  c.position = c.target + offset * (wanted / distance);
  return c;
}

double stepFNumber(double fNumber, int direction) {
  static const std::vector<double> stops = {0.7, 1.0, 1.4, 2.0, 2.8, 4.0, 5.6,
                                            8.0, 11,  16,  22,  32,  45,  64};
  return step(stops, fNumber, direction);
}

double stepFocalLength(double focalLengthMm, int direction) {
  static const std::vector<double> lengths = {10, 14,  18,  24,  28,  35,  50, 70,
                                              85, 105, 135, 200, 300, 400, 600};
  return step(lengths, focalLengthMm, direction);
}

int nextBlades(int blades) {
  switch (blades) {
    case 0:
      return 5;
    case 5:
      return 6;
    case 6:
      return 8;
    default:
      return 0;
  }
}

}  // namespace dof::viewer
