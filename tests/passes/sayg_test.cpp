// sayg: a frame with nothing blurred comes back as it went in; a blurred background's edge is
// the disc convolved with the edge; a sharp object neither bleeds into the blurred background
// nor takes it; a blurred foreground spreads past its silhouette.
#include <gtest/gtest.h>

#include "coc_frames.h"
#include "pass_harness.h"

namespace dof::test {
namespace {

constexpr int kW = 128, kH = 48, kRow = 24;

// A kW × kH frame.
struct Frame : CocFrame {
  Frame() : CocFrame{kW, kH} {}
};

ImageF sayg(const Frame& frame) {
  PassHarness pass("sayg", {{"rings", 4}}, {kW, kH});
  pass.setTexture("color", frame.color);
  pass.setTexture("coc", Format::R32F, frame.coc);
  pass.run();
  return pass.texture("color_out");
}

TEST(SaygPass, NothingBlurredComesBackUnchanged) {
  Frame f;
  for (int x = 0; x < kW; ++x)
    f.columns(x, x + 1, glm::vec3(x / 127.0f, 0.5f, 1.0f - x / 127.0f), x % 2 ? 0.4f : -0.4f);
  const ImageF out = sayg(f);
  for (int x = 0; x < kW; ++x)
    for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(out.at(x, kRow)[c], f.color.at(x, kRow)[c]);
}

TEST(SaygPass, ABlurredBackgroundsEdgeIsTheDiscConvolvedWithTheEdge) {
  Frame f;
  f.columns(0, kW / 2, glm::vec3(1.0f), 20.0f);
  f.columns(kW / 2, kW, glm::vec3(0.0f), 20.0f);
  const ImageF out = sayg(f);
  double worst = 0.0;
  for (int x = 40; x < 88; ++x)
    worst = std::max(worst, std::abs(out.at(x, kRow)[1] - discOverEdge(kW / 2 - (x + 0.5), 10)));
  EXPECT_LT(worst, 0.05);
}

// A sharp red bar before a white background blurred 24 px: the bar takes none of the
// background; the background next to it leaks some red, sayg's typical artefact (a coarse
// texel mixing the bar and the background counts as nearer, with their mean CoC), measured
// under 5 % and within the background's CoC radius of the bar. The gather has none.
TEST(SaygPass, ASharpObjectTakesNoneOfTheBlurredBackgroundAndLeaksLittle) {
  Frame f;
  f.columns(0, kW, glm::vec3(1.0f), 24.0f);
  f.columns(60, 68, glm::vec3(1.0f, 0.0f, 0.0f), 0.0f);
  const ImageF out = sayg(f);
  for (int x = 30; x < 100; ++x) {
    EXPECT_NEAR(out.at(x, kRow)[0], 1.0f, 1e-5f) << x;
    if (x >= 60 && x < 68)
      EXPECT_LT(out.at(x, kRow)[1], 1e-5f) << x;
    else if (x < 48 || x >= 80)
      EXPECT_GT(out.at(x, kRow)[1], 0.995f) << x;
    else
      EXPECT_GT(out.at(x, kRow)[1], 0.95f) << x;
  }
}

TEST(SaygPass, ABlurredForegroundSpreadsPastItsSilhouette) {
  Frame f;  // red 20 px in front of the focus on the left, black in focus on the right
  f.columns(0, kW / 2, glm::vec3(1.0f, 0.0f, 0.0f), -20.0f);
  f.columns(kW / 2, kW, glm::vec3(0.0f), 0.0f);
  const ImageF out = sayg(f);
  double worst = 0.0;
  for (int x = kW / 2; x < 88; ++x)  // outside the silhouette red is the coverage
    worst = std::max(worst, std::abs(out.at(x, kRow)[0] - discOverEdge(kW / 2 - (x + 0.5), 10)));
  EXPECT_LT(worst, 0.06);
  EXPECT_GT(out.at(70, kRow)[0], 0.08f);  // six pixels past it
  EXPECT_FLOAT_EQ(out.at(80, kRow)[0], 0.0f);
}

}  // namespace
}  // namespace dof::test
