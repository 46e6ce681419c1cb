#include "shared/aperture_taps.h"

#include <cmath>
#include <numbers>

namespace dof {
namespace {

// Distance from the centre to the rim of the unit-circumradius N-gon in direction theta.
double polygonRim(double theta, int blades, double firstVertex) {
  if (blades < 3) return 1.0;
  const double sector = 2.0 * std::numbers::pi / blades;
  const double a = std::fmod(std::fmod(theta - firstVertex, sector) + sector, sector);
  return std::cos(sector / 2.0) / std::cos(a - sector / 2.0);
}

}  // namespace

std::vector<GatherTap> gatherTaps(int rings, int blades, double rotationDeg) {
  const double firstVertex =
      (blades >= 3 ? std::numbers::pi / blades : 0.0) + rotationDeg * std::numbers::pi / 180.0;
  std::vector<GatherTap> taps{{glm::vec2(0.0f), 0.0f, 0.0f}};
  for (int ring = 1; ring <= rings; ++ring) {
    const int count = 8 * ring;
    const double rho = ring * ringSpacing(rings);
    for (int k = 0; k < count; ++k) {
      const double theta = 2.0 * std::numbers::pi * (k + 0.5 * (ring % 2)) / count;
      const double r = rho * polygonRim(theta, blades, firstVertex);
      const double mirror = r / polygonRim(theta + std::numbers::pi, blades, firstVertex);
      taps.push_back(
          {glm::vec2(r * std::cos(theta), r * std::sin(theta)), float(rho), float(mirror)});
    }
  }
  return taps;
}

void ApertureTapBuffer::update(const Camera& camera) {
  if (buffer_.id() && blades_ == camera.apertureBlades &&
      rotationDeg_ == camera.apertureRotationDeg)
    return;
  blades_ = camera.apertureBlades;
  rotationDeg_ = camera.apertureRotationDeg;
  std::vector<glm::vec4> packed;
  for (const GatherTap& t : gatherTaps(rings_, blades_, rotationDeg_))
    packed.emplace_back(t.offset, t.gauge, t.mirrorGauge);
  count_ = int(packed.size());
  buffer_ = createBuffer(packed.size() * sizeof(glm::vec4), packed.data());
}

}  // namespace dof
