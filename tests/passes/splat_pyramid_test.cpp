// splat, spread "pyramid": coarse splats merged by block keep their energy, shape and
// orientation, and a source its block does not stand for (a highlight among dim neighbours, an
// object smaller than the block) keeps its own sprite.
#include "splat_harness.h"

namespace dof::test {
namespace {

TEST(SplatPass, PyramidSpritesKeepEnergyShapeAndOrientationAtEveryLevel) {
  // A pentagon (a vertex left behind the focus plane, right in front) at a CoC that stays on
  // level 0 (8, the default sprite_px), merges on level 3 and is drawn on level 2 (64: 16
  // texels of 4 px), merges on level 6 and is drawn on level 5 (300: 9.4 texels of 32 px),
  // against the exact sprite of the same and of the opposite side of the focus plane.
  PsfSpec pentagon;
  pentagon.blades = 5;
  const int size = 320;
  for (float coc : {8.0f, 64.0f, 300.0f}) {
    ImageF exact[2], pyramid[2];
    for (int side = 0; side < 2; ++side) {
      const std::vector<Splat> one = {{160, 160, side == 0 ? coc : -coc}};
      exact[side] = splat(one, pentagon, "rgba32f", "exact", size);
      pyramid[side] = splat(one, pentagon, "rgba32f", "pyramid", size);
    }
    for (int side = 0; side < 2; ++side) {
      SCOPED_TRACE(testing::Message() << "CoC " << coc << (side == 0 ? " behind" : " in front"));
      const Moments e = moments(exact[side]), p = moments(pyramid[side]);
      EXPECT_NEAR(p.mass, 1.0, 1e-4);
      // Within 0.12 px, a 270th of the 32-px texel a CoC of 300 is drawn on (measured 0.009 px at
      // CoC 64 and 0.10 at 300 along x, the pentagon's lopsided axis).
      EXPECT_NEAR(p.cx, e.cx, 0.12);
      EXPECT_NEAR(p.cy, e.cy, 0.05);
      // Drawn narrower by the blur of the texels and of the upsampling, and by as much as the
      // pentagon's own spread asks: as wide as the exact sprite (measured +0.07 % to +0.23 %;
      // without the narrowing +1.1 % and +2.8 %).
      EXPECT_NEAR(p.sdX / e.sdX, 1.0, 0.005);
      const double right = misplaced(pyramid[side], exact[side]);
      const double flipped = misplaced(pyramid[side], exact[1 - side]);
      if (coc <= 8.0f) {
        EXPECT_EQ(right, 0.0);  // level 0 is the exact splat
      }
      EXPECT_LT(right, 0.12);  // measured 6.0 % at CoC 64, 11.0 % at 300
      // Oriented as its side of the focus plane has it: far from the point-reflected shape.
      EXPECT_GT(flipped, right + 0.025) << right;
    }
  }
}

TEST(SplatPass, PyramidMergesABlockOfSplatsIntoSpritesOfTheSameSum) {
  // A 24 px square of splats at CoC 40 (merged on level 3) and a ring of CoC 20 (level 2)
  // around it, over 128²: each block of 8×8 (or 4×4) merges into one sprite, and the sum is
  // the exact one's, blurred a little, with every splat's energy.
  std::vector<Splat> splats;
  for (int y = 40; y < 88; ++y)
    for (int x = 40; x < 88; ++x) {
      const bool inner = x >= 52 && x < 76 && y >= 52 && y < 76;
      splats.push_back({x, y, inner ? 40.0f : 20.0f});
    }
  // The whole sprite reaches every pixel, here where the ring is nearer than the square.
  const ImageF exact = splat(splats, {}, "rgba32f", "exact", 128, "sprite");
  const ImageF pyramid = splat(splats, {}, "rgba32f", "pyramid", 128, "sprite");
  EXPECT_NEAR(energy(pyramid), double(splats.size()), 1e-3 * double(splats.size()));
  EXPECT_LT(misplaced(pyramid, exact) / double(splats.size()), 0.01);
  const Moments e = moments(exact), p = moments(pyramid);
  EXPECT_NEAR(p.cx, e.cx, 0.05);
  EXPECT_NEAR(p.cy, e.cy, 0.05);
  EXPECT_NEAR(p.sdX / e.sdX, 1.0, 0.02);
}

TEST(SplatPass, APyramidSpriteAtTheCornerKeepsItsEnergy) {
  // One splat in the corner pixel at CoC 38: merged on level 3, drawn on level 2 about 0.125
  // texels from its edge, a sprite 9.5 texels wide whose box's centre is the level's corner
  // (sprite_quad.glsl moves a point's centre in from there). In front of the focus plane the
  // near field folds what falls outside back in: energy one. Behind, the image keeps what the
  // exact sprite keeps of it, a quarter and two half-pixel strips.
  EXPECT_NEAR(energy(splat({{0, 0, -38.0f}}, {}, "rgba32f", "pyramid")), 1.0, 1e-4);
  const double exact = energy(splat({{0, 0, 38.0f}}));
  EXPECT_NEAR(exact, 0.25 + 1.0 / (M_PI * 19.0), 5e-3);
  EXPECT_NEAR(energy(splat({{0, 0, 38.0f}}, {}, "rgba32f", "pyramid")), exact, 0.01);
}

// The red channel's mass and centroid (GL coordinates), and where it falls to half its value at
// (x, y) along the row and the column through that pixel, either side (linear between pixels).
struct Rim {
  double mass = 0, cx = 0, cy = 0;
  double left = 0, right = 0, down = 0, up = 0;
};
Rim redRim(const ImageF& image, int x, int y) {
  const Moments red = moments(image, 0);
  Rim r{.mass = red.mass, .cx = red.cx, .cy = red.cy};
  const double half = 0.5 * glPixel(image, x, y)[0];
  auto crossing = [&](int dx, int dy) {
    double before = glPixel(image, x, y)[0];
    for (int k = 1;; ++k) {
      const double v = glPixel(image, x + k * dx, y + k * dy)[0];
      if (v < half) return k - 1 + (before - half) / (before - v) + 0.5;  // from (x, y)'s centre
      before = v;
    }
  };
  r.left = crossing(-1, 0), r.right = crossing(1, 0), r.down = crossing(0, -1),
  r.up = crossing(0, 1);
  return r;
}

TEST(SplatPass, AHighlightAmongDimNeighboursKeepsItsOwnSprite) {
  // A red highlight (100) in a 16×16 patch of dim green splats (luminance 0.72 against 30), at
  // a CoC that stays on level 0 (8), merges on level 2 (24: 4×4 blocks) and on level 4 (100:
  // 16×16), behind the focus plane and in front, round and with six blades. Merged with its
  // block it would stand at the block's centroid (0.5 and 3 px off) with the block's footprint;
  // kept apart it is drawn where it is, at full resolution up to unmerged_px (32), the CoC of
  // 100 on level 2 (4-px texels). The red is the highlight's alone.
  PsfSpec hexagon;
  hexagon.blades = 6;
  const int size = 256, at = 125;
  for (const PsfSpec& spec : {PsfSpec{}, hexagon})
    for (float coc : {8.0f, 24.0f, 100.0f, -24.0f, -100.0f}) {
      SCOPED_TRACE(testing::Message() << "CoC " << coc << ", blades " << spec.blades);
      std::vector<Splat> splats;
      for (int y = at - 8; y < at + 8; ++y)
        for (int x = at - 8; x < at + 8; ++x) {
          const bool highlight = x == at && y == at;
          splats.push_back(
              {x, y, coc, false, highlight ? 100.0f : 0.0f, highlight ? 100.0f : 0.0f});
        }
      const Rim exact = redRim(splat(splats, spec, "rgba32f", "exact", size), at, at);
      const Rim apart = redRim(splat(splats, spec, "rgba32f", "pyramid", size), at, at);
      const Rim merged = redRim(
          splat(splats, spec, "rgba32f", "pyramid", size, "receiver", {{"merge_contrast", 0}}), at,
          at);
      EXPECT_NEAR(apart.mass / exact.mass, 1.0, 1e-4);
      EXPECT_NEAR(apart.cx, exact.cx, 0.02);
      EXPECT_NEAR(apart.cy, exact.cy, 0.02);
      // Drawn on the image the rim is the exact sprite's (measured within 1e-3 px); on level 2
      // where it falls in a texel moves its half-value crossing by up to a ninth of the 4-px
      // texel (measured 0.02 to 0.26 px round, 0.37 to 0.43 with six blades), the bilinear
      // upsampling of the texels' integrals.
      const double rimPx = std::abs(coc) <= 32.0f ? 0.1 : 0.5;
      for (auto side : {&Rim::left, &Rim::right, &Rim::down, &Rim::up})
        EXPECT_NEAR(apart.*side, exact.*side, rimPx) << exact.*side;
      // Merged, the highlight stood at its block's centroid: what keeping it apart mends.
      // Merged with its block the rim stood 0.4 to 2.8 px off where the CoC passes 8.
      double mergedOff = 0;
      for (auto side : {&Rim::left, &Rim::right, &Rim::down, &Rim::up})
        mergedOff = std::max(mergedOff, std::abs(merged.*side - exact.*side));
      if (std::abs(coc) > 8.0f) {
        EXPECT_GT(mergedOff, 0.3);
      }
    }
}

TEST(SplatPass, ThePyramidsShadersOverSourcesRunOverItsCoarseSourcesAlone) {
  // The shaders over the pyramid's sources (block stats, contrast, gather) run a thread a
  // listed coarse source, not a splat. Of 256 splats over 128², the 128 at CoC 6 (level 0,
  // drawn exactly) and one at CoC 24 that weighs nothing are not listed; the 63 others at 24
  // behind the focus plane and the 64 at −40 in front (among them, interleaved) are, and
  // every splat's energy is splatted (the whole sprite reaching every pixel).
  std::vector<Splat> splats;
  for (int i = 0; i < 256; ++i) {
    Splat s{16 + i % 96, 16 + 24 * (i / 96) + i % 7,
            i % 2 == 0   ? 6.0f
            : i % 4 == 1 ? 24.0f
                         : -40.0f};
    if (i == 1) s.weight = 0.0f;
    splats.push_back(s);
  }
  PassHarness pass("splat",
                   {{"format", "rgba32f"}, {"spread", "pyramid"}, {"behind_reach", "sprite"}},
                   {128, 128});
  runSplat(pass, splats, {}, {}, 128);
  EXPECT_EQ(pass.report("coarse_sources"), 127.0);
  const ImageF far = pass.texture("accum"), near = pass.texture("near_accum");
  EXPECT_NEAR(energy(far), 128.0 + 63.0, 0.02);
  EXPECT_NEAR(energy(near), 64.0, 1e-3);  // folded back in at the edges
}

TEST(SplatPass, ABlockMergedOnTheImageSpreadsOverTheBoxItsSourcesFill) {
  // A 3×3 light at CoC 12 (level 1: 2×2 blocks, drawn on the image) across four blocks that it
  // fills one, two, two and four pixels of. Each merged sprite integrates the PSF over the box
  // its sources fill (1 × 1, 2 × 1, 1 × 2, 2 × 2 about their centre): the sum of their own
  // sprites, exactly. As points with one pixel's box they misplaced 0.25 of the 9.
  std::vector<Splat> light;
  for (int y = 63; y < 66; ++y)
    for (int x = 63; x < 66; ++x) light.push_back({x, y, 12.0f});
  const ImageF exact = splat(light, {}, "rgba32f", "exact", 128);
  const ImageF pyramid = splat(light, {}, "rgba32f", "pyramid", 128);
  EXPECT_LT(misplaced(pyramid, exact), 1e-5);  // measured 4e-7
  EXPECT_NEAR(energy(pyramid), 9.0, 1e-4);
}

TEST(SplatPass, TheSourcesKeptApartAreTheBrightestTheBudgetAllows) {
  // 64 bright (red and blue 40: luminance 12) and 64 brighter (80: 24) highlights at CoC 24,
  // each in a 4×4 block of its own among dim green splats (0.72), on 128² whose budget of a
  // 64th is 256 sources: all 128 kept apart. With a budget of 64 the contrast is raised past
  // the bright ones (an octave below, the buckets a quarter octave wide): the brighter 64 alone;
  // with 63 not even those.
  std::vector<Splat> splats;
  for (int by = 0; by < 16; ++by)
    for (int bx = 0; bx < 16; ++bx)
      for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
          const int block = by * 16 + bx;
          const bool highlight = x == 1 && y == 2 && block % 2 == 0;
          const float red = highlight ? (block % 4 == 0 ? 80.0f : 40.0f) : 0.0f;
          splats.push_back({32 + bx * 4 + x, 32 + by * 4 + y, 24.0f, false, red, red});
        }
  auto kept = [&](double budget) {
    PassHarness pass("splat", {{"spread", "pyramid"}, {"unmerged_budget", budget}}, {128, 128});
    runSplat(pass, splats, {}, {}, 128);
    return pass.report("unmerged");
  };
  EXPECT_EQ(kept(1.0 / 64.0), 128.0);
  EXPECT_EQ(kept(64.0 / (128.0 * 128.0)), 64.0);
  EXPECT_EQ(kept(63.0 / (128.0 * 128.0)), 0.0);  // not even the brighter ones all fit
}

}  // namespace
}  // namespace dof::test
