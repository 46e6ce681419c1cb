// splat: one bright node's sprite: shape, diameter, position and an energy of exactly one,
// at the border and beyond the point-size limit too.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "half_float.h"
#include "pass_harness.h"
#include "psf/psf.h"

namespace dof::test {
namespace {

constexpr int kSize = 64;

struct Splat {
  int x, y;
  float coc;  // signed: negative in front of the focus plane
};

uint32_t half(float v) {
  return floatToHalf(v);
}

// Runs the splat pass on the given splats (white, weight one) over an empty `sharp`.
ImageF splat(const std::vector<Splat>& splats, const PsfSpec& spec = {},
             const char* format = "rgba32f") {
  PassHarness pass("splat", {{"format", format}}, {kSize, kSize});
  float largest = 0.0f;
  for (const auto& s : splats) largest = std::max(largest, std::abs(s.coc));
  uint32_t largestBits;
  std::memcpy(&largestBits, &largest, 4);
  std::vector<uint32_t> list = {6, uint32_t(splats.size()), 0, 0, largestBits, 0, 0, 0};
  for (const auto& s : splats) {
    uint32_t coc;
    std::memcpy(&coc, &s.coc, 4);
    list.insert(list.end(), {uint32_t(s.x) | uint32_t(s.y) << 16, half(1.0f) | half(1.0f) << 16,
                             half(1.0f) | half(1.0f) << 16, coc});
  }
  pass.setBuffer("splats", list.data(), list.size() * 4);
  pass.setTexture("sharp", ImageF{kSize, kSize, std::vector<float>(kSize * kSize * 4, 0.0f)});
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
  return pass.texture("accum");
}

double energy(const ImageF& image) {
  double sum = 0;
  for (size_t i = 3; i < image.rgba.size(); i += 4) sum += image.rgba[i];
  return sum;
}

// GL row `glY` of an ImageF (rows top-down).
const float* glPixel(const ImageF& image, int x, int glY) {
  return image.at(x, image.height - 1 - glY);
}

TEST(SplatPass, OneNodeSpreadsToItsCocWithEnergyOne) {
  const float coc = 20.3f;
  const ImageF image = splat({{32, 32, coc}});
  EXPECT_NEAR(energy(image), 1.0, 1e-4);
  // Uniform inside: Kn / CoC² = (4/π) / 20.3² per pixel.
  const double inside = 4.0 / M_PI / (coc * coc);
  for (int d : {0, 3, -5, 7})
    EXPECT_NEAR(glPixel(image, 32 + d, 32)[3], inside, inside * 0.01) << d;
  // Nothing past the rim (radius 10.15 around the pixel centre 32.5).
  EXPECT_EQ(glPixel(image, 32 + 11, 32)[3], 0.0f);
  EXPECT_EQ(glPixel(image, 32 - 11, 32)[3], 0.0f);
  EXPECT_EQ(glPixel(image, 32, 32 + 11)[3], 0.0f);
  // Diameter: the row through the centre is lit over 21 pixels (22.3.. to 42.6..).
  int lit = 0;
  for (int x = 0; x < kSize; ++x) lit += glPixel(image, x, 32)[3] > 0.0f;
  EXPECT_EQ(lit, 21);
  // Position: the weighted centroid is the node's pixel centre.
  double cx = 0, cy = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      cx += (x + 0.5) * glPixel(image, x, y)[3];
      cy += (y + 0.5) * glPixel(image, x, y)[3];
    }
  EXPECT_NEAR(cx, 32.5, 1e-3);
  EXPECT_NEAR(cy, 32.5, 1e-3);
  // Colour is white × weight.
  EXPECT_FLOAT_EQ(glPixel(image, 32, 32)[0], glPixel(image, 32, 32)[3]);
}

TEST(SplatPass, SubPixelSizesKeepEnergyOne) {
  for (float coc : {0.4f, 1.0f, 1.7f, 2.5f, 7.77f})
    EXPECT_NEAR(energy(splat({{20, 40, coc}})), 1.0, 1e-4) << coc;
}

TEST(SplatPass, AtTheBorderTheImageKeepsItsShareOfTheDisk) {
  // Centre 0.5 px inside the left edge: the image holds all but the segment beyond x = 0.
  const double r = 10.15, d = 0.5;
  const double segment = r * r * std::acos(d / r) - d * std::sqrt(r * r - d * d);
  const double expected = 1.0 - segment / (M_PI * r * r);
  EXPECT_NEAR(energy(splat({{0, 32, 20.3f}})), expected, 2e-3);
  // A corner keeps about a quarter.
  EXPECT_NEAR(energy(splat({{0, 0, 40.0f}})), 0.25 + 2 * 0.5 * 40 * 0.5 / (M_PI * 400), 5e-3);
}

TEST(SplatPass, BeyondThePointSizeLimitTheSpriteKeepsItsTrueSize) {
  // CoC 300 px around (32, 32): the 64×64 image lies inside the disk, each pixel weighing
  // Kn/CoC²; a point sprite clamped to 255 px would weigh (255/300)⁻² more.
  const double expected = 64.0 * 64.0 * (4.0 / M_PI) / (300.0 * 300.0);
  EXPECT_NEAR(energy(splat({{32, 32, 300.0f}})), expected, expected * 1e-3);
}

TEST(SplatPass, ApertureUprightBehindFocusPointReflectedInFront) {
  // Five blades at rotation 0: vertices at 36° + 72°k, so one points left (180°) and a flat
  // edge faces right. Behind the focus plane (CoC > 0) the bokeh is so; in front it flips.
  PsfSpec pentagon;
  pentagon.blades = 5;
  const ImageF behind = splat({{32, 32, 40.0f}}, pentagon);
  const ImageF front = splat({{32, 32, -40.0f}}, pentagon);
  // 18 px left of the centre: inside, near the vertex (radius 20); 18 px right: past the edge
  // (the apothem is 20·cos 36° = 16.2 px).
  EXPECT_GT(glPixel(behind, 32 - 18, 32)[3], 0.0f);
  EXPECT_EQ(glPixel(behind, 32 + 18, 32)[3], 0.0f);
  EXPECT_EQ(glPixel(front, 32 - 18, 32)[3], 0.0f);
  EXPECT_GT(glPixel(front, 32 + 18, 32)[3], 0.0f);
  EXPECT_NEAR(energy(behind), 1.0, 1e-4);
  EXPECT_NEAR(energy(front), 1.0, 1e-4);
}

TEST(SplatPass, HalfFloatTargetLosesPrecisionAtLargeCoc) {
  // The thesis' observation, measured: rgba16f accumulates a 120 px sprite's tiny weights
  // with visible error; rgba32f does not.
  const double full = energy(splat({{32, 32, 120.0f}}));
  const double half16 = energy(splat({{32, 32, 120.0f}}, {}, "rgba16f"));
  const double expected = 64.0 * 64.0 * (4.0 / M_PI) / (120.0 * 120.0);
  EXPECT_NEAR(full, expected, expected * 1e-3);
  EXPECT_GT(std::abs(half16 - full), 0.0);
}

}  // namespace
}  // namespace dof::test
