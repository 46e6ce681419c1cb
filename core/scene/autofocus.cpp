#include "scene/autofocus.h"

#include <cmath>

namespace dof {

std::optional<double> nearestHit(const Scene& scene, glm::dvec3 origin, glm::dvec3 direction,
                                 double minT) {
  std::optional<double> best;
  for (size_t i = 0; i + 2 < scene.indices.size(); i += 3) {
    // Möller–Trumbore, two-sided.
    const glm::dvec3 a(scene.vertices[scene.indices[i]].position);
    const glm::dvec3 e1 = glm::dvec3(scene.vertices[scene.indices[i + 1]].position) - a;
    const glm::dvec3 e2 = glm::dvec3(scene.vertices[scene.indices[i + 2]].position) - a;
    const glm::dvec3 p = glm::cross(direction, e2);
    const double det = glm::dot(e1, p);
    if (std::abs(det) < 1e-300) continue;
    const glm::dvec3 s = origin - a;
    const double u = glm::dot(s, p) / det;
    if (u < 0.0 || u > 1.0) continue;
    const glm::dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(direction, q) / det;
    if (v < 0.0 || u + v > 1.0) continue;
    const double t = glm::dot(e2, q) / det;
    if (t > minT && (!best || t < *best)) best = t;
  }
  return best;
}

std::optional<double> autofocusDepth(const Scene& scene, const Camera& camera, glm::ivec2 size,
                                     glm::dvec2 pixel) {
  const glm::dvec3 forward = glm::normalize(camera.target - camera.position);
  const glm::dvec3 right = glm::normalize(glm::cross(forward, camera.up));
  const glm::dvec3 up = glm::cross(right, forward);
  // The frustum of lens/lens.cpp: horizontal half-width S / 2f at unit distance.
  const double halfW = camera.sensorWidthMm / (2.0 * camera.focalLengthMm);
  const double halfH = halfW * size.y / size.x;
  const double ndcX = 2.0 * pixel.x / size.x - 1.0, ndcY = 1.0 - 2.0 * pixel.y / size.y;
  const glm::dvec3 direction = forward + right * (ndcX * halfW) + up * (ndcY * halfH);
  // With the forward component 1, the ray parameter is the planar depth itself.
  const auto t = nearestHit(scene, camera.position, direction, camera.nearM);
  if (!t || *t > camera.farM) return std::nullopt;
  return *t;
}

}  // namespace dof
