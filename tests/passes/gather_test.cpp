// gather: the far field's edge against the disc convolved with the edge, no bleeding of a
// sharp object into a blurred background, the near field spreading past its silhouette with
// the coverage of the disc convolved with its edge, half resolution, the tile statistics; the
// tap pattern's shape and equal areas.
#include <gtest/gtest.h>

#include "coc_frames.h"
#include "pass_harness.h"
#include "shared/aperture_taps.h"

namespace dof::test {
namespace {

constexpr int kW = 128, kH = 48, kRow = 24;

// A kW × kH frame.
struct Frame : CocFrame {
  Frame() : CocFrame{kW, kH} {}
};

struct Gathered {
  ImageF far, near, hidden;
  double tiles, tilesNear, tilesFar, taps;
};

Gathered gather(const Frame& frame, const char* resolution = "full") {
  PassHarness pass("gather", {{"resolution", resolution}, {"rings", 4}}, {kW, kH});
  pass.setTexture("color", frame.color);
  pass.setTexture("coc", Format::R32F, frame.coc);
  pass.run();
  return {pass.texture("far"),
          pass.texture("near"),
          pass.texture("hidden"),
          pass.report("tiles"),
          pass.report("tiles_near_blurred"),
          pass.report("tiles_far_blurred"),
          pass.report("taps")};
}

TEST(GatherPass, FarEdgeIsTheDiscConvolvedWithTheEdge) {
  Frame f;  // white left, black right, all 20 px behind the focus
  f.columns(0, kW / 2, glm::vec3(1.0f), 20.0f);
  f.columns(kW / 2, kW, glm::vec3(0.0f), 20.0f);
  const Gathered g = gather(f);
  EXPECT_EQ(g.taps, 81.0);
  double worst = 0.0;
  for (int x = 40; x < 88; ++x) {
    const double expected = discOverEdge(kW / 2 - (x + 0.5), 10.0);
    worst = std::max(worst, std::abs(g.far.at(x, kRow)[1] - expected));
    EXPECT_NEAR(g.far.at(x, kRow)[3], 1.0, 1e-3) << x;  // all far: all found
  }
  EXPECT_LT(worst, 0.04);
  EXPECT_NEAR(g.far.at(kW / 2, kRow)[1], 0.5 - 1 / (10 * std::numbers::pi), 0.01);  // ½ px past
  EXPECT_NEAR(g.far.at(30, kRow)[1], 1.0, 1e-3);  // a radius clear of it
  EXPECT_EQ(g.tilesFar, g.tiles);
  EXPECT_EQ(g.tilesNear, 0.0);
}

TEST(GatherPass, ASharpObjectNeverBleedsIntoTheBlurredBackground) {
  Frame f;  // a white background 24 px behind the focus, a red bar in focus before it
  f.columns(0, kW, glm::vec3(1.0f), 24.0f);
  f.columns(60, 68, glm::vec3(1.0f, 0.0f, 0.0f), 0.0f);
  const Gathered g = gather(f);
  for (int x = 30; x < 100; ++x) {
    if (x >= 60 && x < 68) {
      EXPECT_FLOAT_EQ(g.far.at(x, kRow)[3], 0.0f) << x;  // the focus field: none of it far
      continue;
    }
    EXPECT_GT(g.far.at(x, kRow)[1], 0.995f) << x;  // no red: green stays that of the white
    EXPECT_GT(g.far.at(x, kRow)[2], 0.995f) << x;
  }
}

TEST(GatherPass, TheNearFieldSpreadsPastItsSilhouette) {
  Frame f;  // red 20 px in front of the focus on the left, grey in focus on the right
  f.columns(0, kW / 2, glm::vec3(1.0f, 0.0f, 0.0f), -20.0f);
  f.columns(kW / 2, kW, glm::vec3(0.2f), 0.0f);
  const Gathered g = gather(f);
  double worst = 0.0;
  for (int x = 40; x < 88; ++x) {
    const double coverage = discOverEdge(kW / 2 - (x + 0.5), 10.0);
    worst = std::max(worst, std::abs(g.near.at(x, kRow)[3] - coverage));
    EXPECT_NEAR(g.near.at(x, kRow)[0], g.near.at(x, kRow)[3], 1e-3) << x;  // premultiplied red
    EXPECT_NEAR(g.near.at(x, kRow)[1], 0.0, 1e-4) << x;
  }
  EXPECT_LT(worst, 0.015);  // the reach, bilinear between tiles, is a little short at its step
  EXPECT_GT(g.near.at(70, kRow)[3], 0.1f);        // six pixels past the silhouette
  EXPECT_FLOAT_EQ(g.near.at(76, kRow)[3], 0.0f);  // beyond the radius: nothing
  // Behind the red within its reach of the grey, the grey is guessed; deeper in, nothing is.
  EXPECT_FLOAT_EQ(g.hidden.at(58, kRow)[3], 1.0f);
  EXPECT_NEAR(g.hidden.at(58, kRow)[0], 0.2, 1e-3);
  EXPECT_FLOAT_EQ(g.hidden.at(50, kRow)[3], 0.0f);
  // 8 × 3 tiles of 16 px: the left four columns hold the near field.
  EXPECT_EQ(g.tiles, 24.0);
  EXPECT_EQ(g.tilesNear, 12.0);
}

TEST(GatherPass, HalfResolutionFieldsGiveTheSameCoverageOnAQuarterOfTheTexels) {
  Frame f;
  f.columns(0, kW / 2, glm::vec3(1.0f, 0.0f, 0.0f), -20.0f);
  f.columns(kW / 2, kW, glm::vec3(0.2f), 0.0f);
  const Gathered g = gather(f, "half");
  ASSERT_EQ(g.near.width, kW / 2);
  ASSERT_EQ(g.near.height, kH / 2);
  for (int x = 20; x < 44; ++x) {
    const double centre = 2.0 * x + 1.0;  // the field texel's centre, output pixels
    EXPECT_NEAR(g.near.at(x, kRow / 2)[3], discOverEdge(kW / 2 - centre, 10.0), 0.03) << x;
  }
}

// The taps' shape's norm, independently: the disk's radius, or the N-gon's (vertices at
// π/N + rotation + 2πk/N) distance to its rim along the offset's direction.
double shapeNorm(glm::vec2 o, int blades, double rotationDeg) {
  const double r = std::hypot(o.x, o.y);
  if (blades < 3 || r == 0) return r;
  const double sector = 2 * std::numbers::pi / blades;
  const double first = std::numbers::pi / blades + rotationDeg * std::numbers::pi / 180;
  double best = 0;
  for (int k = 0; k < blades; ++k) {  // the largest projection on an edge's normal
    const double normal = first + (k + 0.5) * sector;
    best = std::max(best, (o.x * std::cos(normal) + o.y * std::sin(normal)) / std::cos(sector / 2));
  }
  return best;
}

TEST(GatherTaps, RingsFillTheShapeWithEqualAreas) {
  for (const auto& [blades, rotation] : {std::pair{0, 0.0}, {5, 0.0}, {6, 15.0}}) {
    const std::vector<GatherTap> taps = gatherTaps(3, blades, rotation);
    ASSERT_EQ(taps.size(), 49u);
    glm::dvec2 mean(0.0);
    double outermost = 0;
    for (const GatherTap& t : taps) {
      mean += glm::dvec2(t.offset) / double(taps.size());
      EXPECT_NEAR(shapeNorm(t.offset, blades, rotation), t.gauge, 1e-5) << blades;
      EXPECT_NEAR(shapeNorm(-t.offset, blades, rotation), t.mirrorGauge, 1e-5) << blades;
      outermost = std::max(outermost, double(t.gauge));
    }
    EXPECT_NEAR(mean.x, 0.0, 1e-3);  // centred: no drift of the blur
    EXPECT_NEAR(mean.y, 0.0, 1e-3);
    EXPECT_NEAR(outermost, 3.0 / 3.5, 1e-6);  // ring 3 at 3/(3 + ½)
  }
  // Each ring's 8i taps stand for the annulus between its neighbours' midpoints: equal areas.
  const std::vector<GatherTap> disc = gatherTaps(4, 0, 0.0);
  EXPECT_EQ(disc.size(), 81u);
  const double spacing = ringSpacing(4);
  EXPECT_NEAR(spacing, 1.0 / 4.5, 1e-6);
  for (int ring = 0; ring <= 4; ++ring) {
    // The taps at ring i's radius: one at the centre, 8i on ring i.
    int onRing = 0;
    for (const GatherTap& t : disc)
      if (std::abs(glm::length(glm::dvec2(t.offset)) - ring * spacing) < 1e-5) ++onRing;
    EXPECT_EQ(onRing, ring == 0 ? 1 : 8 * ring) << "ring " << ring;
    if (ring == 0) continue;
    const double annulus = std::numbers::pi * spacing * spacing * 2.0 * ring;
    EXPECT_NEAR(annulus / onRing, std::numbers::pi / 81.0, 1e-9);
  }
}

}  // namespace
}  // namespace dof::test
