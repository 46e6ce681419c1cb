// Image metrics against values worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "base/error.h"
#include "image/metrics.h"

namespace dof {
namespace {

ImageF constant(int w, int h, float v) {
  return {w, h, std::vector<float>(size_t(w) * h * 4, v)};
}

TEST(Metrics, IdenticalImages) {
  const ImageF a = constant(32, 32, 0.3f);
  const ImageMetrics m = compareImages(a, a);
  EXPECT_TRUE(std::isinf(m.psnr));
  EXPECT_DOUBLE_EQ(m.ssim, 1.0);
  EXPECT_EQ(m.mae, 0.0);
}

TEST(Metrics, PsnrOfOneChangedValue) {
  ImageF a = constant(20, 10, 0.5f), b = a;
  b.at(3, 4)[1] = 0.6f;  // linear: one of 600 values off by 0.1
  const ImageMetrics m = compareImages(a, b, true);
  EXPECT_NEAR(m.psnr, 10.0 * std::log10(600.0 / 0.01), 1e-4);  // 47.7815 dB
  EXPECT_NEAR(m.mae, 0.1 / 600.0, 1e-9);
  EXPECT_NEAR(m.maxError, 0.1, 1e-6);
}

TEST(Metrics, TheTemporalFigureComparesChangesNotFrames) {
  // Values binary fractions hold exactly, so that equal changes are equal.
  const std::vector<ImageF> reference = {constant(10, 10, 0.25f), constant(10, 10, 0.5f),
                                         constant(10, 10, 0.75f)};
  // Identical sequences, and one wrong by the same amount in every frame: no change differs.
  EXPECT_TRUE(std::isinf(temporalPsnr(reference, reference, true)));
  const std::vector<ImageF> biased = {constant(10, 10, 0.375f), constant(10, 10, 0.625f),
                                      constant(10, 10, 0.875f)};
  EXPECT_TRUE(std::isinf(temporalPsnr(biased, reference, true)));
  // A frame late: changes 0 and 0.25 where the reference changes 0.25 and 0.25, so the squared
  // error is 0.0625 over half the values: MSE 0.03125, 10·log10(32) = 15.0515 dB.
  const std::vector<ImageF> late = {constant(10, 10, 0.25f), constant(10, 10, 0.25f),
                                    constant(10, 10, 0.5f)};
  EXPECT_NEAR(temporalPsnr(late, reference, true), 10.0 * std::log10(32.0), 1e-9);
  // One pixel of one pair: its green changes by 0.1 where the reference's holds (of 600 values
  // over two pairs), the same figure as PsnrOfOneChangedValue's over twice the values.
  std::vector<ImageF> still = {constant(20, 10, 0.5f), constant(20, 10, 0.5f),
                               constant(20, 10, 0.5f)};
  std::vector<ImageF> flicker = still;
  flicker[2].at(3, 4)[1] = 0.6f;
  EXPECT_NEAR(temporalPsnr(flicker, still, true), 10.0 * std::log10(1200.0 / 0.01), 1e-4);
  EXPECT_THROW(temporalPsnr({reference[0]}, {reference[0]}), InputError);
  EXPECT_THROW(temporalPsnr(late, still), InputError);
}

TEST(Metrics, SsimOfConstantImages) {
  // No variance: SSIM = (2ab + C1) / (a² + b² + C1), C1 = 0.01² — in every window alike.
  const ImageMetrics m = compareImages(constant(32, 32, 0.2f), constant(32, 32, 0.3f), true);
  EXPECT_NEAR(m.ssim, (2 * 0.2 * 0.3 + 1e-4) / (0.04 + 0.09 + 1e-4), 1e-6);  // 0.923136
  EXPECT_NEAR(m.mae, 0.1, 1e-6);
  // sRGB-encoded by default: 0.2 → 0.484529, 0.3 → 0.583749.
  const double ea = 1.055 * std::pow(0.2, 1 / 2.4) - 0.055,
               eb = 1.055 * std::pow(0.3, 1 / 2.4) - 0.055;
  const ImageMetrics s = compareImages(constant(32, 32, 0.2f), constant(32, 32, 0.3f));
  EXPECT_NEAR(s.mae, eb - ea, 1e-6);
  EXPECT_NEAR(s.psnr, 10 * std::log10(1.0 / ((eb - ea) * (eb - ea))), 1e-4);
}

TEST(Metrics, SsimWithStructureOnASmallImage) {
  // Under one 11×11 window the statistics are global: A = [0, 1], B = [0, 0.5] per channel:
  // μa = 0.5, μb = 0.25, σa² = 0.25, σb² = 0.0625, σab = 0.125.
  ImageF a = constant(2, 1, 0.0f), b = constant(2, 1, 0.0f);
  for (int c = 0; c < 3; ++c) {
    a.at(1, 0)[c] = 1.0f;
    b.at(1, 0)[c] = 0.5f;
  }
  const double c1 = 1e-4, c2 = 9e-4;
  const double expected =
      (2 * 0.5 * 0.25 + c1) * (2 * 0.125 + c2) / ((0.25 + 0.0625 + c1) * (0.25 + 0.0625 + c2));
  EXPECT_NEAR(compareImages(a, b, true).ssim, expected, 1e-9);  // 0.640513
}

TEST(Metrics, SizesMustMatch) {
  EXPECT_THROW(compareImages(constant(4, 4, 0), constant(4, 5, 0)), InputError);
}

TEST(Metrics, HeatmapIsBrightestWhereTheErrorIs) {
  ImageF a = constant(8, 8, 0.5f), b = a;
  b.at(2, 3)[0] = 1.0f;
  const ImageF h = errorHeatmap(a, b, true);
  float hot[3], cold[3];
  falseColor(1.0, hot);
  falseColor(0.0, cold);
  for (int c = 0; c < 3; ++c) {
    EXPECT_FLOAT_EQ(h.at(2, 3)[c], hot[c]);
    EXPECT_FLOAT_EQ(h.at(0, 0)[c], cold[c]);
  }
}

}  // namespace
}  // namespace dof
