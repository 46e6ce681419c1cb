// splat: one bright node's sprite: shape, diameter, position and an energy of exactly one,
// at the border and beyond the point-size limit too.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>

#include "gl_environment.h"
#include "input_error.h"
#include "pixel_parts_io.h"
#include "shared/splat_list.h"
#include "splat_harness.h"
#include "test_paths.h"

namespace dof::test {
namespace {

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

TEST(SplatPass, ANearSpritePastTheImagesEdgesFoldsBackAsItsMirrorImages) {
  // In front of the focus plane, a sprite 2 px from the left edge and 3 px from the bottom at
  // CoC 20 folds what falls past each edge back in: pixel (k, l) takes the sprite's weight at
  // (k, l) and at its mirrors (−1 − k, l), (k, −1 − l) and (−1 − k, −1 − l), as the same
  // round sprite drawn whole inside the image gives them (64 px further along each axis).
  const int size = 128;
  PassHarness folded("splat", {{"format", "rgba32f"}, {"spread", "exact"}}, {size, size});
  runSplat(folded, {{2, 3, -20.0f}}, {}, {}, size);
  const ImageF near = folded.texture("near_accum");
  const ImageF whole = splat({{66, 67, 20.0f}}, {}, "rgba32f", "exact", size);
  double worst = 0, sum = 0;
  for (int l = 0; l < 16; ++l)
    for (int k = 0; k < 16; ++k) {
      double expected = 0;
      for (int mx : {64 + k, 63 - k})
        for (int my : {64 + l, 63 - l}) expected += glPixel(whole, mx, my)[3];
      worst = std::max(worst, std::abs(glPixel(near, k, l)[3] - expected));
      sum += glPixel(near, k, l)[3];
    }
  EXPECT_LT(worst, 1e-5);
  EXPECT_NEAR(sum, 1.0, 1e-4);  // all of it within 16 px of the corner, none lost past the edges
  EXPECT_NEAR(energy(near), 1.0, 1e-4);
}

TEST(SplatPass, BeyondThePointSizeLimitTheSpriteKeepsItsTrueSize) {
  // CoC 300 px around (32, 32): the 64×64 image lies inside the disk, each pixel weighing
  // Kn/CoC²; a point sprite clamped to 255 px would weigh (255/300)⁻² more.
  const double expected = 64.0 * 64.0 * (4.0 / M_PI) / (300.0 * 300.0);
  EXPECT_NEAR(energy(splat({{32, 32, 300.0f}})), expected, expected * 1e-3);
}

TEST(SplatPass, SpritesDrawnAsPointsOrQuadsAddTheSameSums) {
  // Sprites go as points where the list's widest fits the point size, else as quads: the same
  // splats (CoC up to 8 px, on the borders too, both sides of the focus plane) in a list that
  // says its largest CoC is 300 px are drawn as quads, and sum to the same, bit for bit.
  std::vector<Splat> splats;
  const float cocs[] = {0.4f, 1.0f, 1.7f, 2.5f, 3.0f, 5.5f, 7.77f, -2.2f, -6.0f, -8.0f};
  for (int i = 0; i < 40; ++i) splats.push_back({(i * 37) % kSize, (i * 23) % kSize, cocs[i % 10]});
  splats.push_back({0, 0, 6.0f});
  splats.push_back({kSize - 1, kSize - 1, -7.0f});
  ImageF sums[2];
  for (int quads = 0; quads < 2; ++quads) {
    PassHarness pass("splat", {{"spread", "exact"}}, {kSize, kSize});
    runSplat(pass, splats, {}, {}, kSize, quads ? 300.0f : 0.0f);
    EXPECT_EQ(pass.report("sprite_points"), quads ? 0.0 : 1.0);
    sums[quads] = pass.texture("accum");
    const ImageF near = pass.texture("near_accum");
    sums[quads].rgba.insert(sums[quads].rgba.end(), near.rgba.begin(), near.rgba.end());
  }
  EXPECT_GT(energy(sums[0]), 30.0);
  EXPECT_EQ(sums[0].rgba, sums[1].rgba);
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
  // Each of the sprite's ~14 000 weights of 8.8e-5 rounded to 11 bits: the sum off by about
  // 2e-4 of itself (measured −2.08e-4), where 32 bits stay within 1e-7.
  EXPECT_GT(std::abs(half16 - full) / full, 5e-5);
  EXPECT_LT(std::abs(half16 - full) / full, 1e-3);
}

// Coverage of a pixel (GL coordinates) by a square [lo, hi)² of sources each spread over a
// disc of radius r, worked out apart from the pass: the pixel's area averaged over the disc,
// of the share of it whose offset lands in the square.
double squareCoverage(int x, int y, double lo, double hi, double r) {
  const int sub = 8, steps = 48;
  int inside = 0, total = 0;
  for (int a = 0; a < sub; ++a)
    for (int b = 0; b < sub; ++b)
      for (int i = 0; i < steps; ++i)
        for (int j = 0; j < steps; ++j) {
          const double dx = -r + 2 * r * (i + 0.5) / steps, dy = -r + 2 * r * (j + 0.5) / steps;
          if (dx * dx + dy * dy > r * r) continue;
          const double u = x + (a + 0.5) / sub + dx, v = y + (b + 0.5) / sub + dy;
          ++total;
          inside += u >= lo && u < hi && v >= lo && v < hi;
        }
  return double(inside) / total;
}

// A 24 px white square of splats in front of the focus (CoC 16) over a sharp blue background,
// known behind the square too (as hidden nodes bring it), through splat and normalize: as a
// layer of its own the square spreads half its CoC past its silhouette both ways, with the
// profile of the disc convolved with its edge.
ImageF composite(const char* nearField, const char* spread = "exact", float coc = -16.0f) {
  ImageF sharp{kSize, kSize, std::vector<float>(kSize * kSize * 4, 0.0f)};
  std::vector<Splat> square;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      if (x >= 20 && x < 44 && y >= 20 && y < 44) square.push_back({x, y, coc});
      float* p = sharp.at(x, kSize - 1 - y);  // blue in place, weight one (ImageF is top-down)
      p[2] = p[3] = 1.0f;
    }
  PassHarness splatPass("splat", {{"near_field", nearField}, {"spread", spread}}, {kSize, kSize});
  runSplat(splatPass, square, {}, sharp);
  PassHarness normalize("normalize", nlohmann::json::object(), {kSize, kSize}, {},
                        Background{.color = {0, 0, 1}});
  normalize.share("accum", splatPass.resource("accum"));
  normalize.share("focus_accum", splatPass.resource("focus_accum"));
  normalize.share("near_accum", splatPass.resource("near_accum"));
  normalize.run();
  return normalize.texture("color");
}

TEST(SplatPass, ANearFieldLayerSpreadsPastItsSilhouetteOverWhatIsBehind) {
  const ImageF layered = composite("layer");
  double worst = 0;
  for (int x = 30; x < kSize; ++x) {  // across the square's right edge at x = 44, row 32
    const double coverage = squareCoverage(x, 32, 20.0, 44.0, 8.0);
    const float* p = glPixel(layered, x, 32);
    worst = std::max(worst, std::abs(p[0] - coverage));  // white over blue:
    worst = std::max(worst, std::abs(p[2] - 1.0));       // red = coverage,
    EXPECT_NEAR(p[1], p[0], 1e-5) << x;                  // green = red, blue = 1
  }
  EXPECT_LT(worst, 0.02);
  // Pixel 48's centre is 4.5 px out, t/R = 0.5625: the disc's segment past its chord,
  // (acos(0.5625) − 0.5625·√(1 − 0.5625²)) / π = 0.1618.
  EXPECT_NEAR(glPixel(layered, 48, 32)[0], 0.1618, 0.01);
  // Pixels 43 and 44 lie half a pixel either side of the silhouette: their coverages add to one.
  EXPECT_NEAR(glPixel(layered, 43, 32)[0] + glPixel(layered, 44, 32)[0], 1.0, 0.02);
  EXPECT_LT(glPixel(layered, 53, 32)[0], 1e-4);   // past the CoC's reach: background
  EXPECT_GT(glPixel(layered, 35, 32)[0], 0.999);  // deep inside: the square alone

  // Mixed into one normalization (the thesis), the blue behind counts as much as the square
  // wherever it is known: the square turns see-through all over, and its spread outside is
  // averaged down (a pixel half covered shows a third of it).
  const ImageF mixed = composite("mixed");
  EXPECT_LT(glPixel(mixed, 35, 32)[0], 0.6);
  EXPECT_NEAR(glPixel(mixed, 44, 32)[0], 0.46 / 1.46, 0.02);
}

TEST(SplatPass, TheInFocusNodesAreALayerOfTheirOwnOrMixedWithWhatIsBehind) {
  // An in-focus node (green, weight one) at (10, 10) beside a blurred one behind the focus at
  // (12, 10), CoC 6: its splat reaches the in-focus pixel.
  ImageF sharp{kSize, kSize, std::vector<float>(kSize * kSize * 4, 0.0f)};
  float* g = sharp.at(10, kSize - 1 - 10);
  g[1] = g[3] = 1.0f;
  for (const char* inFocus : {"layer", "mixed"}) {
    // The whole sprite: an in-focus node covering its pixel would hide it (behind_reach).
    PassHarness pass("splat",
                     {{"spread", "exact"}, {"in_focus", inFocus}, {"behind_reach", "sprite"}},
                     {kSize, kSize});
    runSplat(pass, {{12, 10, 6.0f}}, {}, sharp);
    const ImageF accum = pass.texture("accum"), focus = pass.texture("focus_accum");
    const bool layer = std::string(inFocus) == "layer";
    const float splatWeight = glPixel(accum, 10, 10)[3] - (layer ? 0.0f : 1.0f);
    EXPECT_GT(splatWeight, 0.01f) << inFocus;  // the blurred splat lands there either way
    EXPECT_NEAR(glPixel(accum, 10, 10)[1], layer ? splatWeight : splatWeight + 1.0f, 1e-5f);
    EXPECT_EQ(glPixel(focus, 10, 10)[1], layer ? 1.0f : 0.0f) << inFocus;
    EXPECT_EQ(glPixel(focus, 10, 10)[3], layer ? 1.0f : 0.0f) << inFocus;
    EXPECT_NEAR(energy(focus), layer ? 1.0 : 0.0, 1e-6) << inFocus;
  }
}

TEST(SplatPass, AnEmptyListLeavesEachLayerAsItStartedAndSaysWhatItsAlphaIs) {
  // Nothing to draw: the in-focus layer is sharp as it came (its own or, mixed, the sums), with
  // the alpha ppll_sort said sharp has; the other layers weigh nothing. A splat, or the in-focus
  // light spread over its neighbours (a parted pixel), and none of it is known.
  ImageF sharp{kSize, kSize, std::vector<float>(kSize * kSize * 4, 1.0f)};
  sharp.at(10, 20)[2] = 0.5f;
  for (const char* inFocus : {"layer", "mixed"}) {
    SCOPED_TRACE(inFocus);
    const bool layer = std::string(inFocus) == "layer";
    const char* started = layer ? "focus_accum" : "accum";
    const char* empty = layer ? "accum" : "focus_accum";
    PassHarness pass("splat", {{"in_focus", inFocus}}, {kSize, kSize});
    runSplat(pass, {}, {}, sharp, kSize, 0.0f, 1.0f);
    EXPECT_EQ(pass.resource(started).uniformAlpha, 1.0f);
    EXPECT_EQ(pass.texture(started).rgba, sharp.rgba);
    for (const char* nothing : {empty, "near_accum"}) {
      EXPECT_EQ(pass.resource(nothing).uniformAlpha, 0.0f) << nothing;
      EXPECT_EQ(energy(pass.texture(nothing)), 0.0) << nothing;
    }
    runSplat(pass, {}, {}, sharp);  // sharp's alpha not said
    EXPECT_FALSE(pass.resource(started).uniformAlpha.has_value());
    EXPECT_EQ(pass.resource(empty).uniformAlpha, 0.0f);
    runSplat(pass, {{12, 10, 6.0f}}, {}, sharp, kSize, 0.0f, 1.0f);
    for (const char* slot : {"accum", "focus_accum", "near_accum"})
      EXPECT_FALSE(pass.resource(slot).uniformAlpha.has_value()) << slot;
  }
}

// Forward's parts of every pixel alike: its sharper part (the near one, `nearPart` its colour ×
// coverage and coverage) of CoC `coc` fills the whole pixel (sides √2: the pixel's own box and
// the receiver's, in variance), unless `count` says the list holds fewer records (a frame that
// parted none).
PartsInput wholePixelParts(float coc, uint32_t count = uint32_t(kSize * kSize),
                           glm::vec4 nearPart = {0.0f, 1.0f, 0.0f, 1.0f}) {
  PartsInput parts = everyPixelParted(kSize, kSize, nearPart, {coc, 5.0f});
  const uint32_t wholeBox = packHalf2(1.4142136f, 1.4142136f);
  for (size_t i = 0; i < size_t(kSize) * kSize; ++i)
    std::memcpy(parts.list.data() + kPixelPartsHeaderBytes + i * kPixelPartsRecordBytes + 20,
                &wholeBox, 4);
  std::memcpy(parts.list.data(), &count, 4);
  return parts;
}

// Every pixel's signed CoC alike (one surface), as the coc pass gives it.
ImageF uniformCoc(float coc) {
  ImageF image{kSize, kSize, std::vector<float>(kSize * kSize * 4, 0.0f)};
  for (size_t i = 0; i < image.rgba.size(); i += 4) image.rgba[i] = coc;
  return image;
}

// The in-focus layer the splat pass starts from: a node resolved in its pixel (10, 10), green
// of weight one unless `light` says otherwise, spread as `parts` and `coc` say.
ImageF spreadInFocusNode(const PartsInput& parts, const ImageF& coc = uniformCoc(0.0f),
                         glm::vec4 light = {0.0f, 1.0f, 0.0f, 1.0f}, glm::ivec2 at = {10, 10}) {
  ImageF sharp{kSize, kSize, std::vector<float>(kSize * kSize * 4, 0.0f)};
  float* g = sharp.at(at.x, kSize - 1 - at.y);
  for (int c = 0; c < 4; ++c) g[c] = light[c];
  PassHarness pass("splat", {{"sharp_spread", true}, {"part_shapes", true}}, {kSize, kSize});
  pass.setTexture("part_index", Format::R32UI, parts.index);
  pass.setBuffer("parts", parts.list.data(), parts.list.size());
  pass.setTexture("coc", Format::R16F, coc);
  runSplat(pass, {}, {}, sharp);
  return pass.texture("focus_accum");
}

TEST(SplatPass, AnInFocusPartSpreadsOverItsNeighboursByItsOwnCocUnderAPixel) {
  // The part fills its pixel, so a neighbour gets the disc integrated over both pixels. Along
  // an axis the disc is a box of its variance, b = c·√3/2 wide, which sends b/8 to each side and
  // keeps 1 − b/4. At c = 0.98 (b = 0.8487) the pixel keeps 0.6207, an edge neighbour gets
  // 0.0836, a corner 0.0113 (the disc itself, sampled: 0.6224, 0.0850, 0.0095). CoC 0 stays in
  // its pixel; past a pixel a CoC counts as one (what ppll_sort resolves in place is under it).
  for (const float coc : {0.0f, 0.98f, 3.0f}) {
    SCOPED_TRACE(coc);
    const ImageF focus = spreadInFocusNode(wholePixelParts(-coc));
    const double b = 0.8660254 * std::min(coc, 1.0f), kept = 1.0 - b / 4.0, side = b / 8.0;
    const double expected[3] = {kept * kept, side * kept, side * side};  // by |dx| + |dy|
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) {
        const float* p = glPixel(focus, 10 + dx, 10 + dy);
        const int away = std::abs(dx) + std::abs(dy);
        const double want = std::abs(dx) > 1 || std::abs(dy) > 1 ? 0.0 : expected[away];
        EXPECT_NEAR(p[3], want, 2e-4) << dx << ", " << dy;
        EXPECT_NEAR(p[1], want, 2e-4) << dx << ", " << dy;
        EXPECT_EQ(p[0], 0.0f);
      }
    EXPECT_NEAR(energy(focus), 1.0, 1e-5);
  }
  EXPECT_NEAR(std::pow(1.0 - 0.98 * 0.8660254 / 4.0, 2.0), 0.6207, 1e-4);  // worked by hand
}

TEST(SplatPass, AnInFocusLayerSpreadOverItsNeighboursIsNotSaidToWeighOne) {
  // Every pixel parted, its sharper part (CoC 0.9) filling it, over a sharp of weight one
  // everywhere: the border's pixels send light off the image, and nothing comes back.
  const PartsInput parts = wholePixelParts(-0.9f);
  PassHarness pass("splat", {{"sharp_spread", true}, {"part_shapes", true}}, {kSize, kSize});
  pass.setTexture("part_index", Format::R32UI, parts.index);
  pass.setBuffer("parts", parts.list.data(), parts.list.size());
  pass.setTexture("coc", Format::R16F, uniformCoc(-0.9f));
  runSplat(pass, {}, {}, ImageF{kSize, kSize, std::vector<float>(kSize * kSize * 4, 1.0f)}, kSize,
           0.0f, 1.0f);
  EXPECT_FALSE(pass.resource("focus_accum").uniformAlpha.has_value());
  EXPECT_EQ(pass.resource("accum").uniformAlpha, 0.0f);
  EXPECT_LT(glPixel(pass.texture("focus_accum"), 0, 0)[3], 0.9f);
}

TEST(SplatPass, TheInFocusLightSpreadsOverNeighboursInOtherTilesAndNothingElseChanges) {
  // The spread is drawn over the 8-px tiles within a pixel of in-focus light, the rest copied:
  // a node at a tile's corner, (15, 15), gives its neighbours in the three tiles beyond theirs,
  // as at (10, 10) inside one, and every other pixel of the image nothing.
  const PartsInput parts = wholePixelParts(-0.98f);
  const ImageF inside = spreadInFocusNode(parts);
  const ImageF corner = spreadInFocusNode(parts, uniformCoc(0.0f), {0, 1, 0, 1}, {15, 15});
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      for (int c = 0; c < 4; ++c)
        EXPECT_EQ(glPixel(corner, 15 + dx, 15 + dy)[c], glPixel(inside, 10 + dx, 10 + dy)[c])
            << dx << ", " << dy;
  EXPECT_NEAR(energy(corner), 1.0, 1e-5);
  EXPECT_EQ(energy(corner), energy(inside));
}

TEST(SplatPass, AnIndexPastThePartsListsCountNamesNoPart) {
  // A frame that parts no pixel leaves forward's index as it was and its list empty: here every
  // index names a record whose sharper part, of CoC 0.9, fills its pixel, but the list counts
  // none, and the node stays in its pixel, as one not parted does (where its light lies in it is
  // not known). Counted, the record spreads it.
  EXPECT_EQ(glPixel(spreadInFocusNode(wholePixelParts(-0.9f, 0)), 10, 10)[3], 1.0f);
  EXPECT_NEAR(glPixel(spreadInFocusNode(wholePixelParts(-0.9f)), 10, 10)[3],
              std::pow(1.0 - 0.9 * 0.8660254 / 4.0, 2.0), 1e-3);
}

TEST(SplatPass, APixelNotPartedSpreadsOnlyIntoNeighboursOnAnotherSurface) {
  // No pixel parted (the list counts none); the node's pixel (10, 10) and the column left of it
  // are one surface at CoC −0.98, the rest another at 6. Along an axis the whole pixel's box and
  // the disc's (b = 0.98·√3/2 = 0.8487 wide) send b/8 = 0.10609 to each side and keep
  // 1 − b/4 = 0.78783: an edge neighbour gets 0.10609 · 0.78783 = 0.08358, a corner 0.01126.
  // It sends to the three edge and two corner neighbours on the other surface and keeps the
  // rest, 1 − 3 · 0.08358 − 2 · 0.01126 = 0.72675; none crosses to its own surface.
  ImageF coc = uniformCoc(6.0f);
  for (int y = 0; y < kSize; ++y)
    for (int x : {9, 10}) {
      if (x == 10 && y != kSize - 1 - 10) continue;
      coc.at(x, y)[0] = -0.98f;
    }
  const ImageF focus = spreadInFocusNode(wholePixelParts(-0.98f, 0), coc);
  const double edge = 0.08358, corner = 0.01126;
  const double expected[3][3] = {{0.0, edge, corner}, {0.0, 0.72675, edge}, {0.0, edge, corner}};
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const float* p = glPixel(focus, 10 + dx, 10 + dy);
      EXPECT_NEAR(p[3], expected[dy + 1][dx + 1], 2e-4) << dx << ", " << dy;
      EXPECT_NEAR(p[1], expected[dy + 1][dx + 1], 2e-4) << dx << ", " << dy;
    }
  EXPECT_NEAR(energy(focus), 1.0, 1e-4);
  // All one surface, it stays where it is.
  EXPECT_EQ(glPixel(spreadInFocusNode(wholePixelParts(-0.98f, 0), uniformCoc(-0.98f)), 10, 10)[3],
            1.0f);
}

TEST(SplatPass, APixelHoldingMoreThanItsSharperPartSpreadsOnlyThatPart) {
  // A pixel with no list keeps the pinhole's whole colour: here its near part, green, covers
  // 0.6 of it, and the sky (black) the rest, weight one in all. The part spreads (the pixel's
  // box, CoC 0.98: kept 0.78783² = 0.62068, an edge neighbour 0.08358, as above) in its own
  // colour, green one a weight; the sky's 0.4 of weight stays in the pixel. Spread whole, the
  // neighbours got the pixel's mixed colour, 0.6 a weight, and darkened the cube beside it.
  const PartsInput parts = wholePixelParts(-0.98f, uint32_t(kSize * kSize), {0, 0.6f, 0, 0.6f});
  const ImageF focus = spreadInFocusNode(parts, uniformCoc(-0.98f), {0.0f, 0.6f, 0.0f, 1.0f});
  const float* centre = glPixel(focus, 10, 10);
  EXPECT_NEAR(centre[1], 0.6 * 0.62068, 2e-4);
  EXPECT_NEAR(centre[3], 0.4 + 0.6 * 0.62068, 2e-4);
  const float* side = glPixel(focus, 11, 10);
  EXPECT_NEAR(side[3], 0.6 * 0.08358, 2e-4);
  EXPECT_NEAR(side[1] / side[3], 1.0, 1e-3);
  EXPECT_NEAR(energy(focus), 1.0, 1e-4);
}

// One node at (10, 10), CoC `coc` behind the focus, where forward sampled every pixel whole
// (kSampledWhole, the node's pixel's light `lightX` of a pixel right of its centre; `marked`:
// the list's header says this frame marked them) and coc gives the columns right of 10
// `rightCoc`, the rest `coc`: the sums behind the focus.
std::unique_ptr<PassHarness> wholePixelSplat(float coc, float rightCoc, bool marked = true,
                                             float lightX = 0.0f) {
  PartsInput parts{ImageF{kSize, kSize, std::vector<float>(kSize * kSize * 4, 0.0f)},
                   std::vector<uint8_t>(kPixelPartsHeaderBytes, 0)};
  for (size_t i = 0; i < parts.index.rgba.size(); i += 4)
    parts.index.rgba[i] = float(kSampledWhole);
  // The index's x bits, 1/1024 of a pixel in two's complement: exact as a float.
  const uint32_t xBits = uint32_t(std::lround(lightX * 1024.0f)) & 1023u;
  parts.index.at(10, kSize - 1 - 10)[0] = float(kSampledWhole | xBits << 10);
  const uint32_t mark = marked ? 1u : 0u;
  std::memcpy(parts.list.data() + 4, &mark, 4);
  ImageF cocs = uniformCoc(coc);
  for (int y = 0; y < kSize; ++y)
    for (int x = 11; x < kSize; ++x) cocs.at(x, y)[0] = rightCoc;
  auto pass = std::make_unique<PassHarness>("splat",
                                            nlohmann::json{{"spread", "exact"},
                                                           {"sharp_spread", true},
                                                           {"part_shapes", true},
                                                           {"behind_reach", "sprite"}},
                                            glm::ivec2(kSize, kSize));
  pass->setTexture("part_index", Format::R32UI, parts.index);
  pass->setBuffer("parts", parts.list.data(), parts.list.size());
  pass->setTexture("coc", Format::R16F, cocs);
  runSplat(*pass, {{10, 10, coc}});
  return pass;
}

ImageF wholePixelSprite(float coc, float rightCoc, bool marked = true, float lightX = 0.0f) {
  return wholePixelSplat(coc, rightCoc, marked, lightX)->texture("accum");
}

double columnsWeight(const ImageF& image, int fromX, int toX) {
  double sum = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = fromX; x <= toX; ++x) sum += glPixel(image, x, y)[3];
  return sum;
}

TEST(SplatPass, AWholePixelsLightCrossesWhereItsSurfaceEndsAsFromItsBox) {
  // A whole pixel holds its light over its box. Its surface (CoC 1.24, a disc of radius
  // r = 0.62) ends on its right side, where the sky (CoC 6) begins: the light crosses that
  // edge as from the box, E[max(X, 0)] = 2r/(3π) = 0.1316 of it (X the disc's offset along x,
  // over a source uniform across the pixel), where from its centre it is the segment past
  // 0.5 px, 0.0496. Leftwards the surface goes on, and light crosses as from the centre, as
  // the neighbour's comes back: those columns are the centred sprite's exactly. The pixel's
  // own column keeps the rest.
  const ImageF centred = wholePixelSprite(1.24f, 1.24f), edged = wholePixelSprite(1.24f, 6.0f);
  EXPECT_NEAR(columnsWeight(centred, 11, kSize - 1), 0.0496, 0.004);
  EXPECT_NEAR(columnsWeight(edged, 11, kSize - 1), 0.1316, 0.005);
  for (int y = 8; y <= 12; ++y)
    for (int x = 8; x <= 9; ++x)
      EXPECT_NEAR(glPixel(edged, x, y)[3], glPixel(centred, x, y)[3], 1e-6) << x << ", " << y;
  EXPECT_NEAR(energy(edged), 1.0, 1e-4);
  EXPECT_NEAR(glPixel(edged, 11, 10)[0], glPixel(edged, 11, 10)[3], 1e-6);  // its white light
  // A frame whose pixels forward did not mark (it parted none) knows no surface's edge.
  const ImageF unmarked = wholePixelSprite(1.24f, 6.0f, false);
  EXPECT_NEAR(columnsWeight(unmarked, 11, kSize - 1), columnsWeight(centred, 11, kSize - 1), 1e-6);
  // Only the splat whose surface ends is drawn again for it (the list of those: one, none).
  EXPECT_EQ(wholePixelSplat(1.24f, 6.0f)->report("ends_splats"), 1.0);
  EXPECT_EQ(wholePixelSplat(1.24f, 1.24f)->report("ends_splats"), 0.0);
  EXPECT_EQ(wholePixelSplat(2.5f, 6.0f)->report("ends_splats"), 0.0);  // past 2 px of CoC
  EXPECT_NEAR(2.0 * 0.62 / (3.0 * M_PI), 0.1316, 1e-4);                // worked by hand
  const double r = 0.62, d = 0.5;
  EXPECT_NEAR((r * r * std::acos(d / r) - d * std::sqrt(r * r - d * d)) / (M_PI * r * r), 0.0496,
              1e-4);
}

TEST(SplatPass, AWholePixelsSpriteStartsWhereItsLightLies) {
  // Forward says the pixel's light lies a quarter pixel right of its centre (its right half the
  // brighter): the sprite's light is centred there, 10.75 (within the PSF table's sampling of
  // the disc), not at 10.5; the same energy.
  auto centreOf = [](const ImageF& image) {
    glm::dvec2 sum(0.0);
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x)
        sum += glm::dvec2(x + 0.5, y + 0.5) * double(glPixel(image, x, y)[3]);
    return sum / energy(image);
  };
  const ImageF centred = wholePixelSprite(6.0f, 6.0f);
  const ImageF off = wholePixelSprite(6.0f, 6.0f, true, 0.25f);
  EXPECT_NEAR(centreOf(centred).x, 10.5, 1e-3);
  EXPECT_NEAR(centreOf(off).x, 10.75, 0.01);
  EXPECT_NEAR(centreOf(off).y, 10.5, 1e-3);
  EXPECT_NEAR(energy(off), 1.0, 1e-4);
}

TEST(SplatPass, ASpreadWithoutThePartsIsRefusedNamingTheField) {
  const std::string message = inputErrorOf([] {
    PassHarness pass("splat", {{"sharp_spread", true}}, {kSize, kSize});
  });
  EXPECT_NE(message.find("field 'sharp_spread': true needs part_shapes true"), std::string::npos)
      << message;
}

TEST(SplatPass, APartOfAPixelHidesFartherSplatsByTheShareItCovers) {
  // A red splat of CoC 12 at (28, 32) behind receivers at (30, 32) to (32, 32), CoC 2, blue: its
  // rays to pixels 31 and 32 cross their depth at q = p + (s − p)·2/12, on pixel 31 (or 30).
  // Where the receivers are the parts of parted pixels their centres are on, covering 0.6 of
  // them, the red arrives by the 0.4 they leave; whole, none of it; translucent (weight 0.6, no
  // part), all of it (a translucent surface lets through what is behind it by its colour, in
  // ppll_sort's weights).
  auto redAt = [](float weight, uint32_t part, const char* behindReach, int x) {
    std::vector<Splat> splats = {{28, 32, 12.0f, false, 1.0f, 0.0f}};
    for (int rx : {30, 31, 32}) {
      Splat receiver{rx, 32, 2.0f, false, 0.0f, 1.0f, weight};
      receiver.part = part;
      splats.push_back(receiver);
    }
    PassHarness pass("splat", {{"spread", "exact"}, {"behind_reach", behindReach}}, {kSize, kSize});
    runSplat(pass, splats);
    return double(glPixel(pass.texture("accum"), x, 32)[0]);
  };
  for (int x : {31, 32}) {
    SCOPED_TRACE(x);
    const double whole = redAt(1.0f, 0, "sprite", x);
    ASSERT_GT(whole, 5e-3);
    EXPECT_NEAR(redAt(0.6f, 1, "receiver", x), 0.4 * whole, 0.004 * whole);
    EXPECT_EQ(redAt(1.0f, 0, "receiver", x), 0.0);
    EXPECT_NEAR(redAt(0.6f, 0, "receiver", x), whole, 1e-6);
  }
}

TEST(SplatPass, AFlatBackgroundsSplatsAreLeftOutWhereNothingElseReaches) {
  // Every pixel a splat of the background's colour (white here), CoC 4 behind the focus: its
  // reach is 3 px. An in-focus pixel at (10, 10) (reach 1) is something else: its 8-px tile
  // (1, 1) and those whose nearest pixels are within 4 px of it (the tiles around) keep their
  // splats, the other 55 of 64 tiles are flat.
  ImageF sharp{kSize, kSize, std::vector<float>(kSize * kSize * 4, 0.0f)};
  float* g = sharp.at(10, kSize - 1 - 10);
  g[1] = g[3] = 1.0f;
  std::vector<Splat> field;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x)
      if (x != 10 || y != 10) field.push_back({x, y, 4.0f});
  const Background white{.color = {1, 1, 1}};
  ImageF accum[2];
  for (bool flat : {false, true}) {
    // The whole sprite: the in-focus pixel would hide the field's (behind_reach).
    PassHarness pass("splat", {{"flat_background", flat}, {"behind_reach", "sprite"}},
                     {kSize, kSize}, {}, white);
    runSplat(pass, field, {}, sharp);
    EXPECT_EQ(pass.report("flat_background_tiles"), flat ? 55.0 : 0.0);
    accum[flat] = pass.texture("accum");
  }
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const float *all = glPixel(accum[0], x, y), *left = glPixel(accum[1], x, y);
      // Where a left-out splat could reach (x or y past 20), only the weight differs: every
      // pixel still sums white alone. Nearer the in-focus pixel nothing differs at all.
      ASSERT_GT(left[3], 0.25f) << x << ", " << y;  // a corner pixel has a quarter disc, 0.43
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(left[c] / left[3], 1.0f, 1e-5f) << x << ", " << y;
      if (x <= 20 && y <= 20) {
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(left[c], all[c], 1e-5f) << x << ", " << y;
      }
    }
}

// A red square of CoC 3 (24 px from x, y = 21: its edges between texels of level 1), nearest at
// its pixels, before a blue background of CoC 24: nearest everywhere else, hidden behind the
// square. In the background two in-focus pixels, one covered wholly, one half, and a translucent
// blue nearest splat of CoC 3 (weight a half).
struct ReachScene {
  std::vector<Splat> splats;
  ImageF sharp{kSize, kSize, std::vector<float>(kSize* kSize * 4, 0.0f)};
};

bool inReachSquare(int x, int y) {
  return x >= 21 && x < 45 && y >= 21 && y < 45;
}

ReachScene reachScene() {
  ReachScene scene;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const bool square = inReachSquare(x, y);
      if (square) scene.splats.push_back({x, y, 3.0f, false, 1.0f, 0.0f});
      if ((x == 6 && y == 6) || (x == 6 && y == 12)) continue;  // in focus
      if (x == 12 && y == 6) {
        scene.splats.push_back({x, y, 3.0f, false, 0.0f, 1.0f, 0.5f});
        scene.splats.push_back({x, y, 24.0f, true, 0.0f, 1.0f, 0.5f});
        continue;
      }
      scene.splats.push_back({x, y, 24.0f, square, 0.0f, 1.0f});
    }
  scene.sharp.at(6, kSize - 1 - 6)[3] = 1.0f;
  scene.sharp.at(6, kSize - 1 - 12)[3] = 0.5f;
  return scene;
}

ImageF reachSplat(const char* spread, const char* behindReach) {
  const ReachScene scene = reachScene();
  PassHarness pass("splat", {{"spread", spread}, {"behind_reach", behindReach}}, {kSize, kSize});
  runSplat(pass, scene.splats, {}, scene.sharp);
  return pass.texture("accum");
}

TEST(SplatPass, ASurfaceBehindTheFocusHidesFartherSplatsBeyondItsOwnCoc) {
  for (const char* spread : {"exact", "pyramid"}) {
    SCOPED_TRACE(spread);
    const ImageF limited = reachSplat(spread, "receiver"), whole = reachSplat(spread, "sprite");
    // Inside the square the blue comes from the hidden splats behind it and the background
    // beside it, up to 12 px away: seen through the square's own blur (1.5 px) it lies on the
    // square wherever the pixel is 2 px in, and none of it arrives. Merged, drawn on level 1
    // (2 px texels, each seeing as far as the farthest of its pixels) and upsampled, the same:
    // each pixel keeps no more than the share of its square's small disc (radius 1.5) off the
    // square, none 2 px in. The whole sprites bring it.
    for (int y = 23; y < 43; ++y)
      for (int x = 23; x < 43; ++x) {
        const float* p = glPixel(limited, x, y);
        ASSERT_EQ(p[2], 0.0f) << x << ", " << y;
        ASSERT_NEAR(p[0], p[3], 1e-5f) << x << ", " << y;  // the square alone
      }
    EXPECT_GT(glPixel(whole, 33, 33)[2], 0.5f);
    // The edge column (44, its centre 0.5 px in): the blue that the square's blur lets past
    // its edge, from the sources 4 px or more to the right: the disc of radius 12 past the
    // chord 4 from its centre, (acos(1/3) − (1/3)·√(8/9)) / π = 0.2918 of its weight (the
    // pyramid's 32 taps of the small disc: 10 off the square, 0.3125).
    EXPECT_NEAR(glPixel(limited, 44, 33)[2], 0.2918, 0.03);
    // Outside the square every pixel's nearest surface is the background itself: nothing is
    // hidden from it, the sums are the whole sprites' (the hidden splats behind the square among
    // them); where in focus wholly, no blue but its own pixel's (none); half in focus, or with a
    // translucent nearest splat, all of it. On level 1 the in-focus pixel's texel sees as far as
    // its neighbour does, but the pixel itself leaves the level out. The exact splat's sums
    // agree bit for bit; merged sprites' moments are float atomics summed in no fixed order (a
    // position by light is no whole number), so two renders of them agree to rounding.
    const float rounding = std::string(spread) == "exact" ? 0.0f : 1e-6f;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        if (inReachSquare(x, y)) continue;
        const float *l = glPixel(limited, x, y), *w = glPixel(whole, x, y);
        if (x == 6 && y == 6) {
          EXPECT_EQ(l[3], 0.0f);
          EXPECT_GT(w[3], 0.5f);  // the whole sprites around it (6 px from two edges)
          continue;
        }
        for (int c = 0; c < 4; ++c)
          ASSERT_NEAR(l[c], w[c], rounding) << x << ", " << y << " channel " << c;
      }
  }
}

TEST(SplatPass, APyramidNearFieldLayerSpreadsWithTheDiscsProfile) {
  // CoC 40 (merged 8×8, drawn on level 2): the same layered compositing from the coarse
  // level, within a few hundredths of the disc convolved with the square.
  const ImageF layered = composite("layer", "pyramid", -40.0f);
  double worst = 0;
  for (int x = 0; x < kSize; ++x) {
    const double coverage = squareCoverage(x, 32, 20.0, 44.0, 20.0);
    const float* p = glPixel(layered, x, 32);
    worst = std::max(worst, std::abs(p[0] - coverage));
    EXPECT_NEAR(p[2], 1.0, 1e-5) << x;
  }
  EXPECT_LT(worst, 0.025);
  EXPECT_NEAR(glPixel(layered, 32, 32)[0], 576.0 / (M_PI * 400.0), 0.02);  // the disc on the square
}

TEST(SplatLists, AListOfMillionsIsDispatchedWholeAThreadASplat) {
  // 3840x2160 lists hold ~8.7 million splats: groups of 64 past the 65535 of one axis. Every
  // index below the count is reached once, none past it.
  gl();  // current on this thread
  const std::string dir = scratchDir("splat-dispatch");
  std::ofstream(dir + "/count_splats.comp") << R"(#version 450 core
#include "include/splat_dispatch.glsl"
layout(std430, binding = 0) buffer Seen { uint seen; uint largest; };
uniform uint u_count;
void main() {
  uint i = splatInvocation();
  if (i >= u_count) return;
  atomicAdd(seen, 1u);
  atomicMax(largest, i);
})";
  ShaderLibrary shaders(ShaderLibrary::defaultDirectory());
  shaders.addDirectory(dir);
  const GLuint program = shaders.program({"count_splats.comp"});
  for (const GLuint count : {1u, 64u * 65535u + 7u}) {
    const GLuint zero[2] = {0, 0};
    GlBuffer seen = createBuffer(sizeof zero, zero);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, seen.id());
    glProgramUniform1ui(program, glGetUniformLocation(program, "u_count"), count);
    glUseProgram(program);
    dispatchOverSplats(count);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    GLuint result[2] = {0, 0};
    glGetNamedBufferSubData(seen.id(), 0, sizeof result, result);
    EXPECT_EQ(result[0], count);
    EXPECT_EQ(result[1], count - 1);
  }
}

}  // namespace
}  // namespace dof::test
