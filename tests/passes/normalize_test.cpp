// normalize: colour over weight; the background where no weight arrived, never NaN; the
// in-focus layer and the near field composited over that, far to near, each with its coverage.
#include <gtest/gtest.h>

#include <cmath>

#include "pass_harness.h"

namespace dof::test {
namespace {

TEST(NormalizePass, DividesByAlphaAndFillsEmptyPixelsWithTheBackground) {
  PassHarness pass("normalize", nlohmann::json::object(), {4, 1}, {},
                   Background{{0.1f, 0.2f, 0.3f}, ""});
  ImageF accum{4,
               1,
               {2.0f, 1.0f, 0.5f, 2.0f,    // weight 2
                0.0f, 0.0f, 0.0f, 0.0f,    // nothing arrived
                1e-8f, 0.0f, 0.0f, 1e-9f,  // under min_alpha: counts as nothing
                3.0f, 3.0f, 3.0f, 0.5f}};
  pass.setTexture("accum", accum);
  pass.setTexture("focus_accum", ImageF{4, 1, std::vector<float>(16, 0.0f)});
  pass.setTexture("near_accum", ImageF{4, 1, std::vector<float>(16, 0.0f)});
  pass.run();
  const ImageF out = pass.texture("color");
  const float expected[4][3] = {
      {1.0f, 0.5f, 0.25f}, {0.1f, 0.2f, 0.3f}, {0.1f, 0.2f, 0.3f}, {6.0f, 6.0f, 6.0f}};
  for (int x = 0; x < 4; ++x)
    for (int c = 0; c < 3; ++c) {
      EXPECT_TRUE(std::isfinite(out.at(x, 0)[c]));
      EXPECT_NEAR(out.at(x, 0)[c], expected[x][c], 1e-6f) << x << " " << c;
    }
}

TEST(NormalizePass, CompositesTheNearFieldOverTheRestWithItsCoverage) {
  PassHarness pass("normalize", nlohmann::json::object(), {4, 1}, {},
                   Background{.color = {0.1f, 0.2f, 0.3f}});
  // Behind: blue, with weight 2, 0.5 (a hidden node's 1 − Phi: known all the same) and 2;
  // nothing arrived behind the last pixel.
  pass.setTexture("accum", ImageF{4, 1, {0, 0, 2, 2, 0, 0, 0.5f, 0.5f, 0, 0, 2, 2, 0, 0, 0, 0}});
  pass.setTexture("focus_accum", ImageF{4, 1, std::vector<float>(16, 0.0f)});
  // In front: red covering nothing, a quarter, all (weight 1.5: clamped to 1) and half.
  pass.setTexture(
      "near_accum",
      ImageF{4, 1, {0, 0, 0, 0, 0.25f, 0, 0, 0.25f, 1.5f, 0, 0, 1.5f, 0.5f, 0, 0, 0.5f}});
  pass.run();
  const ImageF out = pass.texture("color");
  // Blue alone; a quarter red over blue; red; red filling what nothing behind reached.
  const float expected[4][3] = {{0, 0, 1}, {0.25f, 0, 0.75f}, {1, 0, 0}, {1, 0, 0}};
  for (int x = 0; x < 4; ++x)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(out.at(x, 0)[c], expected[x][c], 1e-6f) << x << c;
}

TEST(NormalizePass, PutsTheInFocusLayerBetweenTheNearFieldAndWhatIsBehind) {
  PassHarness pass("normalize", nlohmann::json::object(), {5, 1}, {},
                   Background{.color = {0.1f, 0.2f, 0.3f}});
  // Behind: blue with weight 2 (a blurred background's splats) in the first three pixels, 0.1
  // in the last (the edge of a blurred splat's reach).
  pass.setTexture("accum", ImageF{5, 1, {0, 0, 2,    2,   0, 0, 2, 2, 0, 0, 2, 2, 0, 0, 0, 0,  //
                                         0, 0, 0.1f, 0.1f}});
  // In focus: green covering all (its weight one), a quarter, all, all of a pixel nothing
  // behind reached, and half (a hidden node's 1 − Phi).
  pass.setTexture("focus_accum", ImageF{5, 1, {0, 1, 0, 1, 0, 0.25f, 0, 0.25f, 0, 1, 0, 1,  //
                                               0, 1, 0, 1, 0, 0.5f,  0, 0.5f}});
  // In front: red over the third pixel, half of it.
  pass.setTexture("near_accum", ImageF{5, 1, {0, 0, 0, 0, 0, 0, 0, 0, 0.5f, 0, 0, 0.5f,  //
                                              0, 0, 0, 0, 0, 0, 0, 0}});
  pass.run();
  const ImageF out = pass.texture("color");
  // Green hides the blue behind it wholly (one normalization of both gave a third blue); a
  // quarter green over blue; half red over the green; green alone; where the two layers
  // cover 0.5 + 0.5 · 0.1 of the pixel, each its share of that: 0.5 / 0.55 green.
  const float expected[5][3] = {
      {0, 1, 0}, {0, 0.25f, 0.75f}, {0.5f, 0.5f, 0}, {0, 1, 0}, {0, 0.5f / 0.55f, 0.05f / 0.55f}};
  for (int x = 0; x < 5; ++x)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(out.at(x, 0)[c], expected[x][c], 1e-6f) << x << c;
}

TEST(NormalizePass, FillsWhatTheSplatsLeaveOfASkyPixelWithTheSky) {
  // Six pixels whose splats behind sum red with weight 0.6, but the fifth's weight 2: the first,
  // fifth and sixth see the sky (their CoC the lens' at infinity or more), the others a surface.
  // The rays of a pixel at or beside the sky that no splat accounts for meet the sky: 0.6 red
  // and 0.4 of the background (the first, second, fourth and sixth); a surface's with no sky
  // beside it are normalized as before (what its splats leave is not known to be sky), and so
  // is a sky pixel that its splats cover (the fifth). Without sky_fill, every one normalized.
  const Background background{.color = {0.1f, 0.2f, 0.3f}};
  for (const bool fill : {true, false}) {
    SCOPED_TRACE(fill);
    PassHarness pass("normalize", {{"sky_fill", fill}}, {6, 1}, {}, background);
    std::vector<float> accum;
    for (int x = 0; x < 6; ++x)
      accum.insert(accum.end(), {x == 4 ? 1.0f : 0.3f, 0, 0, x == 4 ? 2.0f : 0.6f});
    pass.setTexture("accum", ImageF{6, 1, accum});
    pass.setTexture("focus_accum", ImageF{6, 1, std::vector<float>(24, 0.0f)});
    pass.setTexture("near_accum", ImageF{6, 1, std::vector<float>(24, 0.0f)});
    if (fill) {
      const float sky = float(Lens::of(pass.camera(), 6).cocPixelsAtInfinity());
      const float coc[6] = {2.0f * sky, 0.5f * sky, 0.5f * sky, 0.5f * sky, sky, sky};
      std::vector<float> cocs;
      for (float c : coc) cocs.insert(cocs.end(), {c, 0, 0, 0});
      pass.setTexture("coc", Format::R16F, ImageF{6, 1, cocs});
    }
    pass.run();
    const ImageF out = pass.texture("color");
    const float filled[3] = {0.3f + 0.4f * 0.1f, 0.4f * 0.2f, 0.4f * 0.3f};
    const float normalized[3] = {0.5f, 0.0f, 0.0f};
    const bool fills[6] = {true, true, false, true, false, true};
    for (int x = 0; x < 6; ++x)
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(out.at(x, 0)[c], fill && fills[x] ? filled[c] : normalized[c], 1e-6f) << x << c;
  }
}

TEST(NormalizePass, AnInFocusPixelBesideTheSkyTakesTheSkyForTheWeightItLeaves) {
  // Four pixels: the first sees the sky, the others a surface in focus, each of those holding
  // green 0.45 of weight 0.9 in the in-focus layer and nothing behind. The second, beside the
  // sky, spread a tenth of its light over it (splat's sharp_spread): that tenth of its rays meets
  // the sky, 0.9 · 0.5 green + 0.1 of the background. The third and fourth see no sky beside
  // them and are normalized, green 0.5, as every one is without sky_fill.
  const Background background{.color = {0.1f, 0.2f, 0.3f}};
  for (const bool fill : {true, false}) {
    SCOPED_TRACE(fill);
    PassHarness pass("normalize", {{"sky_fill", fill}}, {4, 1}, {}, background);
    pass.setTexture("accum", ImageF{4, 1, std::vector<float>(16, 0.0f)});
    pass.setTexture(
        "focus_accum",
        ImageF{4, 1, {0, 0, 0, 0, 0, 0.45f, 0, 0.9f, 0, 0.45f, 0, 0.9f, 0, 0.45f, 0, 0.9f}});
    pass.setTexture("near_accum", ImageF{4, 1, std::vector<float>(16, 0.0f)});
    if (fill) {
      const float sky = float(Lens::of(pass.camera(), 4).cocPixelsAtInfinity());
      pass.setTexture(
          "coc", Format::R16F,
          ImageF{
              4, 1, {sky, 0, 0, 0, 0.5f * sky, 0, 0, 0, 0.5f * sky, 0, 0, 0, 0.5f * sky, 0, 0, 0}});
    }
    pass.run();
    const ImageF out = pass.texture("color");
    const float beside[3] = {0.1f * 0.1f, 0.45f + 0.1f * 0.2f, 0.1f * 0.3f};
    const float normalized[3] = {0.0f, 0.5f, 0.0f};
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(out.at(1, 0)[c], fill ? beside[c] : normalized[c], 1e-6f) << c;
      EXPECT_NEAR(out.at(2, 0)[c], normalized[c], 1e-6f) << c;
      EXPECT_NEAR(out.at(3, 0)[c], normalized[c], 1e-6f) << c;
    }
  }
}

TEST(NormalizePass, ALayerSaidToWeighOneEverywhereOverLayersSaidEmptyIsTheImageUnread) {
  // What splat says of its layers is taken without reading them: here the splats behind hold
  // blue of weight 0.5 (splat would not say they are empty; the test does, to see them unread)
  // and the in-focus layer is opaque. Said so, the image is the in-focus layer as it is;
  // the near field not said to be empty (red, half), every layer is read and composited.
  PassHarness pass("normalize", nlohmann::json::object(), {3, 1}, {},
                   Background{.color = {0.1f, 0.2f, 0.3f}});
  pass.setTexture("accum", ImageF{3, 1, {0, 0, 0.5f, 0.5f, 0, 0, 0.5f, 0.5f, 0, 0, 0.5f, 0.5f}});
  const ImageF focus{3, 1, {0.25f, 0.5f, 0.75f, 1, 1, 0, 0, 1, 0, 1, 0, 1}};
  pass.setTexture("focus_accum", focus);
  pass.setTexture("near_accum", ImageF{3, 1, {0.5f, 0, 0, 0.5f, 0, 0, 0, 0, 0, 0, 0, 0}});
  pass.resource("accum").uniformAlpha = 0.0f;
  pass.resource("focus_accum").uniformAlpha = 1.0f;
  pass.resource("near_accum").uniformAlpha = 0.0f;
  pass.run();
  EXPECT_EQ(pass.texture("color").rgba, focus.rgba);
  pass.resource("near_accum").uniformAlpha.reset();
  pass.run();
  const ImageF out = pass.texture("color");
  const float composited[3] = {0.5f * 1.0f + 0.5f * 0.25f, 0.5f * 0.5f, 0.5f * 0.75f};
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(out.at(0, 0)[c], composited[c], 1e-6f) << c;
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(out.at(1, 0)[c], focus.at(1, 0)[c], 1e-6f) << c;
}

}  // namespace
}  // namespace dof::test
