// psf: the shapes' areas (hence Kn), symmetry, and that every channel integrates to one.
#include <gtest/gtest.h>

#include <cmath>

#include "pass_harness.h"
#include "psf/psf.h"

namespace dof::test {
namespace {

double integral(const Psf& psf, int channel) {
  double sum = 0;
  for (const auto& t : psf.texels) sum += t[channel];
  return sum / (double(psf.n) * psf.n);
}

float at(const Psf& psf, double u, double v, int channel = 3) {
  const int x = std::min(psf.n - 1, int(u * psf.n)), y = std::min(psf.n - 1, int(v * psf.n));
  return psf.texels[size_t(y) * psf.n + x][channel];
}

TEST(Psf, DiskAreaGivesKnFourOverPi) {
  const Psf disk = makePsf({});
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(disk.kn[c], 4.0 / M_PI, 2e-4);
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(integral(disk, c), 1.0, 1e-6);
  // Mirror-symmetric in x and y.
  for (double u : {0.1, 0.3, 0.45})
    for (double v : {0.2, 0.5, 0.9}) {
      EXPECT_FLOAT_EQ(at(disk, u, v), at(disk, 1.0 - u + 1e-9, v));
      EXPECT_FLOAT_EQ(at(disk, u, v), at(disk, u, 1.0 - v + 1e-9));
    }
}

TEST(Psf, HexagonInscribedWithVerticesTopAndBottom) {
  PsfSpec spec;
  spec.blades = 6;
  const Psf hex = makePsf(spec);
  // Area of a regular hexagon inscribed in a circle of radius ½: (3√3/2)·¼.
  EXPECT_NEAR(1.0 / hex.kn.g, 3.0 * std::sqrt(3.0) / 8.0, 5e-4);
  EXPECT_GT(at(hex, 0.5, 0.97), 0.0f);  // the top vertex reaches the circle
  EXPECT_EQ(at(hex, 0.97, 0.5), 0.0f);  // the side is flat at x = ±0.433
  EXPECT_GT(at(hex, 0.92, 0.5), 0.0f);
  spec.rotationDeg = 30.0;  // turned: vertices left and right
  const Psf turned = makePsf(spec);
  EXPECT_EQ(at(turned, 0.5, 0.97), 0.0f);
  EXPECT_GT(at(turned, 0.97, 0.5), 0.0f);
}

TEST(Psf, ChromaticChannelsEachIntegrateToOne) {
  PsfSpec spec;
  spec.channelScale = {1.0, 0.9, 0.8};
  const Psf psf = makePsf(spec);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(integral(psf, c), 1.0, 1e-6);
  EXPECT_NEAR(psf.kn.b / psf.kn.r, 1.0 / (0.8 * 0.8), 2e-3);  // smaller disk, brighter
  EXPECT_GT(at(psf, 0.5, 0.97, 0), 0.0f);                     // red reaches the rim
  EXPECT_EQ(at(psf, 0.5, 0.97, 2), 0.0f);                     // blue does not
}

TEST(Psf, SphericalAberrationShiftsIntensity) {
  PsfSpec rim;
  rim.spherical = 0.8;
  const Psf r = makePsf(rim);
  EXPECT_GT(at(r, 0.5, 0.93), 2.0f * at(r, 0.5, 0.5));
  PsfSpec centre;
  centre.spherical = -0.8;
  const Psf c = makePsf(centre);
  EXPECT_LT(at(c, 0.5, 0.93), 0.5f * at(c, 0.5, 0.5));
  EXPECT_NEAR(integral(c, 3), 1.0, 1e-6);
}

TEST(Psf, SummedAreaTableEndsAtOne) {
  const Psf psf = makePsf({});
  const auto sat = summedAreaTable(psf);
  EXPECT_EQ(sat.size(), size_t(psf.n + 1) * (psf.n + 1));
  EXPECT_EQ(sat[0], glm::vec4(0.0f));
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(sat.back()[c], 1.0f, 1e-6f);
  // Half the disk lies left of the middle.
  EXPECT_NEAR(sat[size_t(psf.n) * (psf.n + 1) + psf.n / 2].a, 0.5f, 1e-6f);
}

TEST(PsfPass, FollowsTheCameraApertureAndReportsKn) {
  PassHarness pass("psf", {{"shape", "camera"}, {"resolution", 64}}, {16, 16});
  pass.camera().apertureBlades = 6;
  pass.run();
  EXPECT_NEAR(pass.report("kn"), 8.0 / (3.0 * std::sqrt(3.0)), 5e-3);
  const ImageF psf = pass.texture("psf");
  EXPECT_EQ(psf.width, 64);
  EXPECT_EQ(pass.texture("psf_sat").width, 65);
}

}  // namespace
}  // namespace dof::test
