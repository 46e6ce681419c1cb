// ppll_sort on the PPLL test stack: the K nearest kept in depth order, in-focus ones resolved
// in place, blurred ones splatted.
#include <gtest/gtest.h>

#include <optional>

#include "pixel_parts_io.h"
#include "ppll_stack.h"
#include "splat_list_reader.h"
#include "test_scenes.h"

namespace dof::test {
namespace {

struct Sorted {
  ImageF sharp;
  ImageF complexity;
  double splats;
  std::vector<ListedSplat> list;
};

// A pixel's parts as forward's part_index and parts give them (edge_parts).
struct Parts {
  glm::vec4 near;  // colour × coverage, coverage
  glm::vec2 cocs;  // the near part's mean CoC, the far part's
};

// The lists' own colours unless `nearestColor` says "pinhole"; the pinhole render is `pinhole`
// in every pixel (magenta where not given). With `parts` given, every pixel is parted so.
Sorted sortStack(PpllStack& stack, int keep, const Camera& camera,
                 const char* nearestColor = "node", glm::vec4 pinhole = {1, 0, 1, 1},
                 std::optional<Parts> parts = std::nullopt) {
  PassHarness sort(
      "ppll_sort",
      {{"keep", keep}, {"nearest_color", nearestColor}, {"edge_parts", parts.has_value()}},
      {64, 64});
  sort.camera() = camera;
  for (const char* slot : {"heads", "nodes", "counter"})
    sort.share(slot, stack.build.resource(slot));
  auto filled = [](glm::vec4 v) {
    ImageF image{64, 64, std::vector<float>(64 * 64 * 4)};
    for (size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = v[int(i % 4)];
    return image;
  };
  sort.setTexture("pinhole", filled(pinhole));  // where a pixel has no list
  if (parts) {
    const PartsInput listed = everyPixelParted(64, 64, parts->near, parts->cocs);
    sort.setTexture("pinhole_part_index", listed.index);
    sort.setBuffer("pinhole_parts", listed.list.data(), listed.list.size());
  }
  sort.run();
  return {sort.texture("sharp"), sort.texture("complexity"), sort.report("splats"),
          readSplatList(sort.buffer("splats"))};
}

void expectPixel(const ImageF& image, int x, glm::vec4 expected) {
  for (int c = 0; c < 4; ++c)
    EXPECT_NEAR(image.at(x, 31)[c], expected[c], 1e-3f) << "x " << x << " c " << c;
}

TEST(PpllSortPass, KeepsTheKNearestInDepthOrder) {
  PpllStack stack(0.25);
  // f/1e6: every CoC far under a pixel, so every kept node lands in `sharp`.
  const Camera pinhole = originCamera(50, 1e6, 3);
  const Sorted two = sortStack(stack, 2, pinhole);
  EXPECT_EQ(two.splats, 0.0);
  // ImageF rows are top-down: GL row 32 is row 31 here.
  expectPixel(two.sharp, 5, {0.2f, 0.2f, 0.2f, 1.0f});     // the sky alone
  expectPixel(two.sharp, 16, {1.0f, 0.0f, 0.75f, 1.75f});  // A + 0.75·C
  expectPixel(two.sharp, 30, {1.0f, 0.75f, 0.0f, 1.75f});  // A + 0.75·B: C and the sky dropped
  expectPixel(two.sharp, 45, {0.0f, 1.0f, 0.75f, 1.75f});  // B + 0.75·C
  EXPECT_EQ(two.complexity.at(30, 31)[0], 4.0f);
  EXPECT_EQ(two.complexity.at(45, 31)[0], 3.0f);
  EXPECT_EQ(two.complexity.at(5, 31)[0], 1.0f);

  const Sorted one = sortStack(stack, 1, pinhole);
  expectPixel(one.sharp, 30, {1.0f, 0.0f, 0.0f, 1.0f});  // the nearest alone: A
  const Sorted four = sortStack(stack, 4, pinhole);
  expectPixel(four.sharp, 30, {1.15f, 0.9f, 0.9f, 3.25f});  // A, B, C and the grey sky
}

TEST(PpllSortPass, APixelWithNoListTakesThePinholeRender) {
  // B is in focus at f/0.25 and nothing hides behind it (Phi 1): ppll_build gave its pixels no
  // list, so they take the pinhole render (magenta here), with weight one; A's pixels do not.
  PpllStack stack(1.0, 16.0, 1.0, 0.25);
  const Sorted s = sortStack(stack, 2, stack.depth.camera());
  expectPixel(s.sharp, 45, {1.0f, 0.0f, 1.0f, 1.0f});
  EXPECT_EQ(s.complexity.at(45, 31)[0], 0.0f);
  expectPixel(s.sharp, 30, {0.0f, 0.0f, 0.0f, 0.0f});  // A, blurred: a splat
  EXPECT_EQ(s.complexity.at(30, 31)[0], 1.0f);
}

TEST(PpllSortPass, AFrameWithNoListTakesThePinholeRenderAndWhatItsPassKnowsOfItsAlpha) {
  // ppll_build appended nothing (every pixel in focus, nothing hidden): sharp is the pinhole
  // render, and where forward says its alpha is one everywhere, so is sharp's; not otherwise.
  PassHarness sort("ppll_sort", {{"keep", 2}, {"edge_parts", false}}, {8, 8});
  sort.setTexture("heads", Format::R32UI, ImageF{8, 8, std::vector<float>(8 * 8 * 4, 0.0f)});
  const uint32_t none = 0;
  sort.setBuffer("counter", &none, 4);
  sort.setBuffer("nodes", std::vector<uint8_t>(256).data(), 256);
  ImageF pinhole{8, 8, std::vector<float>(8 * 8 * 4, 1.0f)};
  pinhole.at(3, 4)[0] = 0.25f;
  sort.setTexture("pinhole", pinhole);
  for (const std::optional<float> alpha : {std::optional<float>(1.0f), std::optional<float>()}) {
    sort.resource("pinhole").uniformAlpha = alpha;
    sort.run();
    EXPECT_EQ(sort.resource("sharp").uniformAlpha, alpha);
    EXPECT_EQ(sort.report("splats"), 0.0);
    EXPECT_EQ(sort.texture("sharp").rgba, pinhole.rgba);
  }
}

TEST(PpllSortPass, APixelWithNoListThatThePinholePartedKeepsItsInFocusPartAlone) {
  // B's pixels of the test above have no list; here the pinhole render (grey 0.5) parted each:
  // three quarters in focus (CoC 0.1) in grey 0.4 (0.3 premultiplied), a quarter a background
  // blurred 6 px. The in-focus part resolves in place with coverage 0.75, and the quarter
  // splats on its own as the far part, in its colour (0.5 - 0.3) / 0.25 = 0.8, behind the
  // nearest. Kept whole, the background's quarter stayed sharp on the in-focus pixel.
  PpllStack stack(1.0, 16.0, 1.0, 0.25);
  const glm::vec4 grey(0.5f, 0.5f, 0.5f, 1.0f), nearPart(0.3f, 0.3f, 0.3f, 0.75f);
  const Sorted s =
      sortStack(stack, 2, stack.depth.camera(), "pinhole", grey, Parts{nearPart, {0.1f, 6.0f}});
  EXPECT_EQ(s.complexity.at(45, 31)[0], 0.0f);  // no list
  expectPixel(s.sharp, 45, {0.3f, 0.3f, 0.3f, 0.75f});
  int found = 0;
  for (const ListedSplat& splat : s.list) {
    if (splat.x != 45 || splat.y != 32) continue;
    ++found;
    EXPECT_NEAR(splat.color.r, 0.8f, 1e-3f);
    EXPECT_NEAR(splat.weight, 0.25f, 1e-3f);
    EXPECT_NEAR(splat.coc, 6.0f, 1e-3f);
    EXPECT_TRUE(splat.behind);
    EXPECT_EQ(splat.part, kFarPartSplat);
  }
  EXPECT_EQ(found, 1);
}

TEST(PpllSortPass, TheNearestNodeCanTakeThePinholeColour) {
  // At the pinhole limit every kept node is sharp: with nearest_color "pinhole" each pixel's
  // nearest takes the pinhole render's colour (magenta), the hidden ones keep their own.
  PpllStack stack(0.25);
  const Sorted s = sortStack(stack, 2, originCamera(50, 1e6, 3), "pinhole");
  expectPixel(s.sharp, 5, {1.0f, 0.0f, 1.0f, 1.0f});     // the sky's node: magenta
  expectPixel(s.sharp, 30, {1.0f, 0.75f, 1.0f, 1.75f});  // magenta for A + 0.75·B (green)
  // Alpha zero: forward left the pixels undrawn (outside_aa "none"); the nodes keep their own.
  const Sorted undrawn = sortStack(stack, 2, originCamera(50, 1e6, 3), "pinhole", glm::vec4(0.0f));
  expectPixel(undrawn.sharp, 5, {0.2f, 0.2f, 0.2f, 1.0f});
  expectPixel(undrawn.sharp, 30, {1.0f, 0.75f, 0.0f, 1.75f});
}

// The splats of pixel (30, GL row 32), by whether they are behind and which part they are.
std::vector<ListedSplat> splatsAt30(const Sorted& s) {
  std::vector<ListedSplat> out;
  for (const ListedSplat& splat : s.list)
    if (splat.x == 30 && splat.y == 32) out.push_back(splat);
  return out;
}

TEST(PpllSortPass, APartedPixelSplatsEachPartWithItsOwnCoc) {
  // f/0.5 focused at 1 m: A (red, 2 m) is every centre's nearest at pixel 30, blurred behind
  // the focus by 8.9·(1 − 1/2) = 4.4 px. The pinhole render is grey 0.5 over each pixel; its
  // near part covers three quarters of it in grey 0.4 (0.3 premultiplied), in focus (CoC 0.2),
  // its far part is at A's CoC: the centre is on the far part. The near part resolves in place
  // with coverage 0.75; A splats a quarter of its weight in the colour of the far quarter,
  // (0.5 − 0.3) / 0.25 = 0.8, as the far part, and the node behind it a quarter of its own.
  PpllStack stack(0.25);
  const Camera camera = originCamera(50, 0.5, 1);
  const float coc = 8.89f * 0.5f;
  const glm::vec4 grey(0.5f, 0.5f, 0.5f, 1.0f), nearPart(0.3f, 0.3f, 0.3f, 0.75f);
  const Sorted s = sortStack(stack, 2, camera, "pinhole", grey, Parts{nearPart, {0.2f, coc}});
  expectPixel(s.sharp, 30, {0.3f, 0.3f, 0.3f, 0.75f});
  const auto atEdge = splatsAt30(s);
  ASSERT_EQ(atEdge.size(), 2u);
  for (const ListedSplat& splat : atEdge) {
    if (!splat.behind) {
      EXPECT_NEAR(splat.color.r, 0.8f, 1e-3f);
      EXPECT_NEAR(splat.weight, 0.25f, 1e-3f);
      EXPECT_EQ(splat.part, kFarPartSplat);
    } else {
      EXPECT_NEAR(splat.weight, 0.75f * 0.25f, 1e-3f);  // B's 1 − Phi, times the share
      EXPECT_EQ(splat.part, 0);
    }
  }
  // The near part blurred in front of the focus (CoC −3): a splat of its own, 0.3 / 0.75 = 0.4
  // with weight 0.75 at CoC −3, the near part; nothing resolves in place.
  const Sorted blurred =
      sortStack(stack, 2, camera, "pinhole", grey, Parts{nearPart, {-3.0f, coc}});
  expectPixel(blurred.sharp, 30, {0.0f, 0.0f, 0.0f, 0.0f});
  const auto blurredEdge = splatsAt30(blurred);
  ASSERT_EQ(blurredEdge.size(), 3u);
  int nearSplats = 0;
  for (const ListedSplat& splat : blurredEdge)
    if (splat.part == kNearPartSplat) {
      ++nearSplats;
      EXPECT_NEAR(splat.color.r, 0.4f, 1e-3f);
      EXPECT_NEAR(splat.weight, 0.75f, 1e-3f);
      EXPECT_FLOAT_EQ(splat.coc, -3.0f);
      EXPECT_FALSE(splat.behind);
    }
  EXPECT_EQ(nearSplats, 1);
  // The centre on the near part (the far one at CoC 8): A takes the near part's colour 0.4 and
  // weight 0.75, the far quarter splats 0.8 at CoC 8 behind it, and B three quarters of its own.
  const Sorted onNear = sortStack(stack, 2, camera, "pinhole", grey, Parts{nearPart, {coc, 8.0f}});
  const auto onNearEdge = splatsAt30(onNear);
  ASSERT_EQ(onNearEdge.size(), 3u);
  for (const ListedSplat& splat : onNearEdge) {
    if (splat.part == kNearPartSplat) {
      EXPECT_NEAR(splat.color.r, 0.4f, 1e-3f);
      EXPECT_NEAR(splat.weight, 0.75f, 1e-3f);
      EXPECT_NEAR(splat.coc, coc, 1e-2f);
    } else if (splat.part == kFarPartSplat) {
      EXPECT_NEAR(splat.color.r, 0.8f, 1e-3f);
      EXPECT_NEAR(splat.weight, 0.25f, 1e-3f);
      EXPECT_FLOAT_EQ(splat.coc, 8.0f);
      EXPECT_TRUE(splat.behind);
    } else {
      EXPECT_NEAR(splat.weight, 0.75f * 0.75f, 1e-3f);
    }
  }
  // A pixel wholly one part (coverage 0 or 1) is not parted: A carries it all.
  for (float coverage : {0.0f, 1.0f}) {
    const Sorted whole = sortStack(stack, 2, camera, "pinhole", grey,
                                   Parts{{0.5f, 0.5f, 0.5f, coverage}, {0.2f, coc}});
    expectPixel(whole.sharp, 30, {0.0f, 0.0f, 0.0f, 0.0f});
    for (const ListedSplat& splat : splatsAt30(whole)) {
      EXPECT_EQ(splat.part, 0);
      if (!splat.behind) {
        EXPECT_NEAR(splat.weight, 1.0f, 1e-3f);
      }
    }
  }
  // Nor where the pinhole render left the pixel undrawn (alpha zero), whatever its parts say.
  const Sorted undrawn =
      sortStack(stack, 2, camera, "pinhole", glm::vec4(0.0f), Parts{nearPart, {0.2f, coc}});
  expectPixel(undrawn.sharp, 30, {0.0f, 0.0f, 0.0f, 0.0f});
}

TEST(PpllSortPass, BlurredNodesBecomeSplats) {
  PpllStack stack(0.25);
  // Focus at 10 m with f/0.5 (A = 100 mm): the quads at 2, 3 and 4 m blur by 3.6, 2.1 and
  // 1.3 px; only the sky (CoC limit 0.1·0.05/10·64/0.036 = 0.89 px) stays under one pixel.
  const Sorted s = sortStack(stack, 2, originCamera(50, 0.5, 10));
  expectPixel(s.sharp, 5, {0.2f, 0.2f, 0.2f, 1.0f});
  expectPixel(s.sharp, 30, {0.0f, 0.0f, 0.0f, 0.0f});
  // Every pixel's two nearest quad nodes are splats: count them from the lists.
  double expected = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      expected += std::min(2.0f, s.complexity.at(x, y)[0] - 1.0f);  // less the sky
  EXPECT_EQ(s.splats, expected);
  EXPECT_GT(expected, 4000.0);
}

}  // namespace
}  // namespace dof::test
