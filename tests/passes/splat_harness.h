#pragma once
// What the splat pass' tests share: a splat list made from a few splats, the pass run on it, and
// the measures of what it drew (energy, moments, the share of weight two images put apart).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <optional>

#include "half_float.h"
#include "pass_harness.h"
#include "psf/psf.h"

namespace dof::test {

inline constexpr int kSize = 64;

struct Splat {
  int x, y;
  float coc;            // signed: negative in front of the focus plane
  bool hidden = false;  // not its pixel's nearest node
  float red = 1.0f;     // white unless said: red and blue
  float blue = 1.0f;
  float weight = 1.0f;
  uint32_t part = 0;  // of a parted pixel: 1 near, 2 far (include/splat_list.glsl)
};

// Runs the splat pass on the given splats (white, weight one unless said) over `sharp` (empty
// where not given; `sharpAlpha`: what ppll_sort said of its alpha). The list's header gives
// their largest |CoC|, or `listedLargest` where that is set.
inline void runSplat(PassHarness& pass, const std::vector<Splat>& splats, const PsfSpec& spec = {},
                     const ImageF& sharp = {}, int size = kSize, float listedLargest = 0.0f,
                     std::optional<float> sharpAlpha = std::nullopt) {
  float largest = listedLargest;
  for (const auto& s : splats)
    if (listedLargest == 0.0f) largest = std::max(largest, std::abs(s.coc));
  uint32_t largestBits;
  std::memcpy(&largestBits, &largest, 4);
  std::vector<uint32_t> list = {6, uint32_t(splats.size()), 0, 0, largestBits, 0, 0, 0};
  for (const auto& s : splats) {
    uint32_t coc;
    std::memcpy(&coc, &s.coc, 4);
    list.insert(list.end(),
                {uint32_t(s.x) | uint32_t(s.y) << 15 | s.part << 29 | (s.hidden ? 1u << 31 : 0u),
                 packHalf2(s.red, 1.0f), packHalf2(s.blue, s.weight), coc});
  }
  pass.setBuffer("splats", list.data(), list.size() * 4);
  pass.setTexture("sharp",
                  sharp.rgba.empty()
                      ? ImageF{size, size, std::vector<float>(size_t(size) * size * 4, 0.0f)}
                      : sharp);
  pass.resource("sharp").uniformAlpha = sharpAlpha;
  const Psf psf = makePsf(spec);
  const auto sat = summedAreaTable(psf);
  ImageF table{psf.n + 1, psf.n + 1, std::vector<float>(sat.size() * 4)};
  for (int y = 0; y <= psf.n; ++y)  // the table is bottom-up; ImageF top-down
    for (int x = 0; x <= psf.n; ++x)
      std::memcpy(table.at(x, psf.n - y), &sat[size_t(y) * (psf.n + 1) + x], 16);
  pass.setTexture("psf_sat", table);
  // Bilinear, as the psf pass sets it.
  glTextureParameteri(pass.resource("psf_sat").id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(pass.resource("psf_sat").id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  pass.run();
}

// All that was splatted: behind the focus plane (accum) and in front of it (near_accum).
// `spread` exact unless asked: the sprite's own geometry, pixel for pixel. `more`: other
// parameters of the pass.
inline ImageF splat(const std::vector<Splat>& splats, const PsfSpec& spec = {},
                    const char* format = "rgba32f", const char* spread = "exact", int size = kSize,
                    const char* behindReach = "receiver",
                    const nlohmann::json& more = nlohmann::json::object()) {
  nlohmann::json params = {{"format", format}, {"spread", spread}, {"behind_reach", behindReach}};
  params.update(more);
  PassHarness pass("splat", params, {size, size});
  runSplat(pass, splats, spec, {}, size);
  ImageF sum = pass.texture("accum");
  const ImageF near = pass.texture("near_accum");
  for (size_t i = 0; i < sum.rgba.size(); ++i) sum.rgba[i] += near.rgba[i];
  return sum;
}

inline double energy(const ImageF& image) {
  double sum = 0;
  for (size_t i = 3; i < image.rgba.size(); i += 4) sum += image.rgba[i];
  return sum;
}

// GL row `glY` of an ImageF (rows top-down).
inline const float* glPixel(const ImageF& image, int x, int glY) {
  return image.at(x, image.height - 1 - glY);
}

// The mass, centroid, and spread and skew along x (GL coordinates) of the weight, or of another
// channel.
struct Moments {
  double mass = 0, cx = 0, cy = 0, sdX = 0, skewX = 0;
};
inline Moments moments(const ImageF& image, int channel = 3) {
  Moments m;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const double w = glPixel(image, x, y)[channel];
      m.mass += w;
      m.cx += (x + 0.5) * w;
      m.cy += (y + 0.5) * w;
    }
  m.cx /= m.mass;
  m.cy /= m.mass;
  double var = 0, third = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const double w = glPixel(image, x, y)[channel], d = x + 0.5 - m.cx;
      var += d * d * w;
      third += d * d * d * w;
    }
  m.sdX = std::sqrt(var / m.mass);
  m.skewX = third / m.mass / std::pow(m.sdX, 3);
  return m;
}

// The share of the weight one image has where the other has not: half their L1 distance.
inline double misplaced(const ImageF& a, const ImageF& b) {
  double d = 0;
  for (size_t i = 3; i < a.rgba.size(); i += 4) d += std::abs(a.rgba[i] - b.rgba[i]);
  return 0.5 * d;
}

}  // namespace dof::test
