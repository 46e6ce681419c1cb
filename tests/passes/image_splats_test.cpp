// image_splats: the splat list of a 2×2 pinhole image, every entry worked out by hand from the
// thin-lens CoC: positions, signed CoC, colours and weights, and the in-focus pixel kept sharp.
#include <gtest/gtest.h>

#include <algorithm>

#include "pass_harness.h"
#include "splat_list_reader.h"
#include "test_scenes.h"

namespace dof::test {
namespace {

std::vector<ListedSplat> readSplats(const std::vector<uint8_t>& buffer) {
  std::vector<ListedSplat> out = readSplatList(buffer);
  for (const ListedSplat& s : out)
    EXPECT_FALSE(s.behind) << "a single layer has nothing behind its pixels' nearest";
  std::sort(out.begin(), out.end(), [](const ListedSplat& a, const ListedSplat& b) {
    return a.y * 2 + a.x < b.y * 2 + b.x;
  });
  return out;
}

TEST(ImageSplatsPass, ATwoByTwoImageListsItsBlurredPixels) {
  // 100 mm f/0.5 (A = 0.2 m) focused at 2 m on a 1 mm sensor 2 px wide:
  // CoC(z) = A·f/Zf · W/S · (1 − Zf/z) = 0.2·0.1/2 · 2/0.001 · (1 − 2/z) = 20·(1 − 2/z) px.
  //   z = 1 m: −20 px (in front, negative); z = 2 m: 0 (in focus, kept sharp);
  //   z = 10 m: 16 px; no geometry (sky): the limit 20 px.
  Camera camera = originCamera(100, 0.5, 2);
  camera.sensorWidthMm = 1.0;
  const double n = camera.nearM, f = camera.farM;
  auto window = [&](double z) { return float(n * (f - z) / ((f - n) * z)); };  // reversed Z
  // Rows top-down as ImageF holds them: the top row is GL row 1.
  const ImageF color{2,
                     2,
                     {0.1f, 0.2f, 0.3f, 1, 0.4f, 0.5f, 0.6f, 1,  //
                      0.7f, 0.8f, 0.9f, 1, 1.0f, 0.5f, 0.25f, 1}};
  const ImageF depth{2,
                     2,
                     {window(1.0), 0, 0, 0, window(2.0), 0, 0, 0,  //
                      window(10.0), 0, 0, 0, 0.0f, 0, 0, 0}};
  PassHarness pass("image_splats", nlohmann::json::object(), {2, 2});
  pass.camera() = camera;
  pass.setTexture("color", Format::RGBA32F, color);
  pass.setTexture("depth", Format::Depth32F, depth);
  pass.run();

  const std::vector<ListedSplat> splats = readSplats(pass.buffer("splats"));
  ASSERT_EQ(splats.size(), 3u);
  EXPECT_EQ(pass.report("splats"), 3.0);
  EXPECT_NEAR(pass.report("max_coc_px"), 20.0, 1e-3);
  const ListedSplat expected[3] = {{0, 0, {0.7f, 0.8f, 0.9f}, 1.0f, 16.0f, false, 0},    // z = 10 m
                                   {1, 0, {1.0f, 0.5f, 0.25f}, 1.0f, 20.0f, false, 0},   // sky
                                   {0, 1, {0.1f, 0.2f, 0.3f}, 1.0f, -20.0f, false, 0}};  // z = 1 m
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(splats[i].x, expected[i].x) << i;
    EXPECT_EQ(splats[i].y, expected[i].y) << i;
    EXPECT_NEAR(splats[i].coc, expected[i].coc, 2e-3) << i;
    EXPECT_EQ(splats[i].weight, 1.0f) << i;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(splats[i].color[c], expected[i].color[c], 5e-4) << i;
  }
  // The in-focus pixel (top right) resolves in place with full weight; the others are empty.
  const ImageF sharp = pass.texture("sharp");
  EXPECT_NEAR(sharp.at(1, 0)[0], 0.4f, 1e-6f);
  EXPECT_NEAR(sharp.at(1, 0)[2], 0.6f, 1e-6f);
  EXPECT_EQ(sharp.at(1, 0)[3], 1.0f);
  for (const auto& [x, y] : {std::pair{0, 0}, {0, 1}, {1, 1}}) EXPECT_EQ(sharp.at(x, y)[3], 0.0f);
}

}  // namespace
}  // namespace dof::test
