#include "lens/lens.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace dof {

Lens Lens::of(const Camera& camera, int widthPx) {
  Lens lens;
  lens.f = camera.focalLengthMm * 1e-3;
  lens.A = lens.f / camera.fNumber;
  lens.zf = camera.focusDistanceM;
  lens.S = camera.sensorWidthMm * 1e-3;
  lens.W = widthPx;
  lens.model = camera.cocModel;
  lens.linear = camera.linearCoc;
  return lens;
}

double Lens::cocDenominator() const {
  const double d = model == CocModel::Thesis ? zf - f : zf;
  return std::max(d, f * 1e-3);
}

namespace {
// 0 at `from`, 1 at `to`, clamped, for a z past `from` (toward `to`); 1 where the two meet.
double ramp(double z, double from, double to) {
  if (from == to) return 1.0;
  return std::clamp((z - from) / (to - from), 0.0, 1.0);
}
}  // namespace

double Lens::signedCocPixels(double z) const {
  z = std::max(z, 1e-9);
  if (model == CocModel::Linear) {
    if (z < linear.nearStartM)
      return -linearMaxCocPixels() * ramp(z, linear.nearStartM, linear.nearEndM);
    if (z <= linear.farStartM) return 0.0;
    return linearMaxCocPixels() * ramp(z, linear.farStartM, linear.farEndM);
  }
  if (std::isinf(z)) return cocPixelsAtInfinity();
  return A * f * (z - zf) / (z * cocDenominator()) * pixelsPerMetre();
}

double Lens::cocPixels(double z) const {
  return std::abs(signedCocPixels(z));
}

double Lens::cocPixelsAtInfinity() const {
  if (model == CocModel::Linear) return linearMaxCocPixels();
  return A * f / cocDenominator() * pixelsPerMetre();
}

double Lens::hyperfocal() const {
  if (model == CocModel::Linear) return std::numeric_limits<double>::quiet_NaN();
  const double c = S / W;  // one pixel on the sensor
  return f * f / ((f / A) * c) + f;
}

double Lens::nearLimit() const {
  if (model == CocModel::Linear) return linear.nearStartM;
  const double h = hyperfocal();
  return zf * (h - f) / (h + zf - 2.0 * f);
}

double Lens::farLimit() const {
  if (model == CocModel::Linear) return linear.farStartM;
  const double h = hyperfocal();
  if (zf >= h) return kInfinity;
  return zf * (h - f) / (h - zf);
}

double Lens::horizontalFovRad() const {
  return 2.0 * std::atan(S / (2.0 * f));
}

glm::dmat4 viewMatrix(const Camera& camera) {
  return glm::lookAt(camera.position, camera.target, camera.up);
}

namespace {
// Reversed-Z frustum: x,y as glm::frustum, depth (n/(F−n)·z + nF/(F−n)) / −z.
glm::dmat4 reversedZFrustum(double l, double r, double b, double t, double n, double F) {
  glm::dmat4 m(0.0);
  m[0][0] = 2.0 * n / (r - l);
  m[1][1] = 2.0 * n / (t - b);
  m[2][0] = (r + l) / (r - l);
  m[2][1] = (t + b) / (t - b);
  m[2][2] = n / (F - n);
  m[2][3] = -1.0;
  m[3][2] = n * F / (F - n);
  return m;
}
}  // namespace

glm::ivec2 overscannedSize(const Camera& camera, glm::ivec2 image) {
  return image + 2 * camera.overscanPx;
}

Camera overscanned(const Camera& camera, glm::ivec2 image) {
  Camera c = camera;
  const double widening = double(overscannedSize(camera, image).x) / image.x;
  c.sensorWidthMm *= widening;
  c.linearCoc.maxCocPercent /= widening;  // a share of the frame's width, not the widened one's
  c.overscanPx = 0;
  return c;
}

glm::dmat4 projectionMatrix(const Camera& camera, double aspect) {
  return shearedProjectionMatrix(camera, aspect, glm::dvec2(0.0));
}

glm::dmat4 shearedProjectionMatrix(const Camera& camera, double aspect, glm::dvec2 lensOffset) {
  const double n = camera.nearM;
  const double halfW = n * camera.sensorWidthMm / (2.0 * camera.focalLengthMm);
  const double halfH = halfW / aspect;
  // The eye moved by lensOffset sees the focus plane's window shifted by −offset; on the near
  // plane that is −offset·n/Zf.
  const glm::dvec2 shift = -lensOffset * (n / camera.focusDistanceM);
  const glm::dmat4 frustum = reversedZFrustum(-halfW + shift.x, halfW + shift.x, -halfH + shift.y,
                                              halfH + shift.y, n, camera.farM);
  return frustum * glm::translate(glm::dmat4(1.0), glm::dvec3(-lensOffset, 0.0));
}

glm::dvec2 windowDepthTerms(const Camera& camera) {
  const double n = camera.nearM, F = camera.farM;
  return {n / (F - n), n * F / (F - n)};
}

double linearDepthFromWindow(const Camera& camera, double windowDepth) {
  const glm::dvec2 t = windowDepthTerms(camera);
  return t.y / (windowDepth + t.x);
}

}  // namespace dof
