#include "accumulation/aperture_samples.h"

#include <algorithm>
#include <cmath>

namespace dof {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Sobol's sequence in 4-D, direction numbers of Joe & Kuo (2008): dimension 1 the van der
// Corput sequence, 2 to 4 from the primitive polynomials (s, a, m) = (1, 0, {1}), (2, 1, {1, 3}),
// (3, 1, {1, 3, 1}). Every pair of its dimensions is a (0, 2)-sequence in base 2.
struct SobolDirections {
  uint32_t v[4][32];
  SobolDirections() {
    struct Polynomial {
      int s;
      uint32_t a;
      uint32_t m[3];
    };
    const Polynomial p[3] = {{1, 0, {1}}, {2, 1, {1, 3}}, {3, 1, {1, 3, 1}}};
    for (int i = 0; i < 32; ++i) v[0][i] = 1u << (31 - i);
    for (int d = 1; d < 4; ++d) {
      const Polynomial& q = p[d - 1];
      for (int i = 0; i < 32; ++i) {
        if (i < q.s) {
          v[d][i] = q.m[i] << (31 - i);
          continue;
        }
        uint32_t x = v[d][i - q.s] ^ (v[d][i - q.s] >> q.s);
        for (int k = 1; k < q.s; ++k)
          if ((q.a >> (q.s - 1 - k)) & 1u) x ^= v[d][i - k];
        v[d][i] = x;
      }
    }
  }
};

uint32_t sobol(uint32_t index, int dim) {
  static const SobolDirections directions;
  uint32_t x = 0;
  for (int bit = 0; index; index >>= 1, ++bit)
    if (index & 1u) x ^= directions.v[dim][bit];
  return x;
}

uint32_t reverseBits(uint32_t x) {
  x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
  x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
  x = ((x >> 4) & 0x0F0F0F0Fu) | ((x & 0x0F0F0F0Fu) << 4);
  x = ((x >> 8) & 0x00FF00FFu) | ((x & 0x00FF00FFu) << 8);
  return (x >> 16) | (x << 16);
}

// Owen's nested uniform scramble by hashing (Burley 2020, "Practical Hash-based Owen
// Scrambling"): keeps the (0, 2) stratification, removes the structure a plain Sobol set has.
uint32_t owenScramble(uint32_t x, uint32_t seed) {
  x = reverseBits(x);
  x += seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return reverseBits(x);
}

uint32_t hashCombine(uint32_t seed, uint32_t v) {
  return seed ^ (v + (seed << 6) + (seed >> 2));
}

// Point i of the scrambled, index-shuffled 4-D Sobol set of `seed`, in [0, 1)⁴.
glm::dvec4 scrambledSobol(uint32_t i, uint32_t seed) {
  const uint32_t index = owenScramble(i, hashCombine(seed, 0x9E3779B9u));
  glm::dvec4 u;
  for (int d = 0; d < 4; ++d)
    u[d] =
        owenScramble(sobol(index, d), hashCombine(seed, 0x85EBCA6Bu * uint32_t(d + 1))) * 0x1.0p-32;
  return u;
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

std::vector<LensSample> apertureSamples(int count, int blades, double rotationDeg, uint32_t seed) {
  std::vector<LensSample> out(static_cast<size_t>(std::max(count, 0)));
  for (int i = 0; i < count; ++i) {
    const glm::dvec4 u = scrambledSobol(uint32_t(i), seed);
    const glm::dvec2 lens(u.x, u.y);
    out[i].lens = blades >= 3 ? polygon(lens, blades, rotationDeg) : concentricDisk(lens);
    out[i].jitter = glm::dvec2(u.z, u.w) - 0.5;
  }
  return out;
}

int samplesForCoc(double maxCocPx, int cap) {
  const double area = kPi * maxCocPx * maxCocPx / 4.0;
  return std::clamp(static_cast<int>(std::ceil(area / 4.0)), 1, std::max(cap, 1));
}

}  // namespace dof
