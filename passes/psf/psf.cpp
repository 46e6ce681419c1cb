#include "psf/psf.h"

#include <cmath>

#include "base/error.h"
#include "image/image_io.h"

namespace dof {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Whether p (unit-circle coordinates) lies inside the aperture scaled by `scale`.
bool insideAperture(glm::dvec2 p, const PsfSpec& spec, double scale) {
  p /= scale;
  if (spec.blades < 3) return glm::dot(p, p) <= 1.0;
  const int n = spec.blades;
  const double rotation = spec.rotationDeg * kPi / 180.0;
  const double apothem = std::cos(kPi / n);
  for (int k = 0; k < n; ++k) {
    // The edge between vertices k and k+1 faces the angle between them.
    const double a = kPi / n + rotation + 2.0 * kPi * k / n + kPi / n;
    if (p.x * std::cos(a) + p.y * std::sin(a) > apothem) return false;
  }
  return true;
}

double intensity(glm::dvec2 p, const PsfSpec& spec, double scale) {
  if (!insideAperture(p, spec, scale)) return 0.0;
  const double r2 = glm::dot(p, p) / (scale * scale);
  return std::max(0.0, 1.0 + spec.spherical * (2.0 * r2 - 1.0));
}

}  // namespace

Psf makePsf(const PsfSpec& spec) {
  Psf psf;
  const int n = psf.n = spec.resolution;
  psf.texels.assign(static_cast<size_t>(n) * n, glm::vec4(0.0f));
  std::vector<glm::dvec3> raw(psf.texels.size(), glm::dvec3(0.0));
  if (!spec.file.empty()) {
    const ImageF image = readImage(spec.file);
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        // Nearest texel; the file is top-down, the PSF bottom-up.
        const int sx = std::min(image.width - 1, x * image.width / n);
        const int sy = std::min(image.height - 1, (n - 1 - y) * image.height / n);
        const float* c = image.at(sx, sy);
        raw[static_cast<size_t>(y) * n + x] = glm::dvec3(c[0], c[1], c[2]);
      }
  } else {
    constexpr int kSub = 4;  // 4×4 samples a texel: smooth edges at every CoC
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        glm::dvec3 sum(0.0);
        for (int sy = 0; sy < kSub; ++sy)
          for (int sx = 0; sx < kSub; ++sx) {
            const glm::dvec2 uv((x + (sx + 0.5) / kSub) / n, (y + (sy + 0.5) / kSub) / n);
            const glm::dvec2 p = uv * 2.0 - 1.0;
            for (int c = 0; c < 3; ++c) sum[c] += intensity(p, spec, spec.channelScale[c]);
          }
        raw[static_cast<size_t>(y) * n + x] = sum / double(kSub * kSub);
      }
  }
  glm::dvec3 integral(0.0);
  for (const auto& r : raw) integral += r / double(n * n);
  for (int c = 0; c < 3; ++c)
    if (!(integral[c] > 0.0))
      throw InputError((spec.file.empty() ? std::string("psf") : spec.file) +
                       ": the point-spread function is zero in channel " + "rgb"[c]);
  psf.kn = 1.0 / integral;
  for (size_t i = 0; i < raw.size(); ++i) {
    const glm::dvec3 v = raw[i] * psf.kn;
    psf.texels[i] = glm::vec4(glm::vec3(v), static_cast<float>((v.x + v.y + v.z) / 3.0));
  }
  return psf;
}

std::vector<glm::vec4> summedAreaTable(const Psf& psf) {
  const int n = psf.n, m = n + 1;
  std::vector<glm::dvec4> sat(static_cast<size_t>(m) * m, glm::dvec4(0.0));
  const double area = 1.0 / (double(n) * n);
  for (int y = 1; y < m; ++y)
    for (int x = 1; x < m; ++x)
      sat[static_cast<size_t>(y) * m + x] =
          glm::dvec4(psf.texels[static_cast<size_t>(y - 1) * n + x - 1]) * area +
          sat[static_cast<size_t>(y - 1) * m + x] + sat[static_cast<size_t>(y) * m + x - 1] -
          sat[static_cast<size_t>(y - 1) * m + x - 1];
  std::vector<glm::vec4> out(sat.size());
  for (size_t i = 0; i < sat.size(); ++i) out[i] = glm::vec4(sat[i]);
  return out;
}

}  // namespace dof
