// forward: the pinhole render's shading against values worked by hand: an unlit quad gives its
// base colour, a lit one the glTF BRDF of its light, the background its colour (the rest of the
// shading: tests/pbr_shading_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <tuple>

#include "input_error.h"
#include "pass_harness.h"
#include "pixel_parts_io.h"
#include "test_scenes.h"

namespace dof::test {
namespace {

// A quad 2 m in front of the camera, filling the middle of a 32² image.
Scene quadAt2m(glm::vec3 color) {
  return quadScene({{{-0.3f, -0.3f}, {0.3f, 0.3f}, -2.0f, color}});
}

TEST(ForwardPass, AnUnlitQuadGivesExactlyItsBaseColourAndTheRestTheBackground) {
  PassHarness forward("forward", nlohmann::json::object(), {32, 32}, quadAt2m({0.2f, 0.5f, 0.8f}),
                      Background{.color = {0.05f, 0.1f, 0.15f}});
  forward.camera() = originCamera(50, 2, 2);
  forward.run();
  const ImageF c = forward.texture("color");
  // rgba16f: half floats hold these to 1 part in 2048.
  EXPECT_NEAR(c.at(16, 16)[0], 0.2f, 2e-4f);
  EXPECT_NEAR(c.at(16, 16)[1], 0.5f, 2e-4f);
  EXPECT_NEAR(c.at(16, 16)[2], 0.8f, 4e-4f);
  EXPECT_NEAR(c.at(0, 0)[0], 0.05f, 1e-4f);
  EXPECT_NEAR(c.at(0, 0)[1], 0.1f, 1e-4f);
  EXPECT_NEAR(c.at(0, 0)[2], 0.15f, 1e-4f);
}

TEST(ForwardPass, ALitQuadGivesTheGltfBrdfOfItsLight) {
  // Light of irradiance E = 2 from 60° off the normal, seen head on (v = n): n·l = 0.5, the half
  // vector 30° off the normal (n·h = v·h = cos 30°). The material's defaults: a dielectric
  // (F0 0.04) of roughness 0.5, α = 0.25. By the glTF specification's appendix:
  // D = α²/(π((n·h)²(α²−1)+1)²) = 0.225730, V = 0.5/(n·l·√(n·v²(1−α²)+α²) + n·v·√(n·l²(1−α²)+α²))
  // = 0.478533, F = 0.04 + 0.96(1 − v·h)⁵ = 0.0400415; radiance
  // ((1 − F)·base/π + F·D·V)·E·n·l. No ambient: the uniform sky is 0.
  const glm::vec3 base(0.6f, 0.4f, 0.2f);
  Scene scene = quadAt2m(base);
  scene.materials[0].unlit = false;
  const glm::vec3 toLight(std::sin(M_PI / 3), 0.0f, std::cos(M_PI / 3));
  scene.lights = {
      Light{.type = Light::Type::Directional, .color = glm::vec3(2.0f), .direction = -toLight}};
  const double nl = 0.5, E = 2.0, F = 0.0400415, D = 0.225730, V = 0.478533;
  PassHarness forward("forward", nlohmann::json::object(), {32, 32}, scene,
                      Background{.ambient = 0.0f});
  forward.camera() = originCamera(50, 2, 2);
  forward.run();
  const ImageF color = forward.texture("color");
  const float* c = color.at(16, 16);
  for (int ch = 0; ch < 3; ++ch)
    EXPECT_NEAR(c[ch], ((1.0 - F) * base[ch] / M_PI + F * D * V) * E * nl, 1e-3)
        << "channel " << ch;
}

TEST(ForwardPass, MultisampledEdgesCoverTheirPixelsInQuarters) {
  // A white quad's edges at ±0.3 m, 2 m away: 6.67 px either side of the centre (a pixel is
  // 2·2·0.36/32 = 0.045 m), so column 22 is two thirds covered and the quad is 13.33 px wide.
  auto render = [](int samples, int supersample = 1) {
    PassHarness forward("forward", {{"samples", samples}, {"supersample", supersample}}, {32, 32},
                        quadAt2m(glm::vec3(1.0f)), Background{.color = {0, 0, 0}});
    forward.camera() = originCamera(50, 2, 2);
    forward.run();
    return forward.texture("color");
  };
  const ImageF one = render(1), four = render(4);
  EXPECT_FLOAT_EQ(four.at(16, 16)[0], 1.0f);  // inside and outside, as one sample gives them
  EXPECT_FLOAT_EQ(four.at(2, 16)[0], 0.0f);
  double area = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      const float v = four.at(x, y)[0];
      area += v;
      EXPECT_FLOAT_EQ(v * 4.0f, std::round(v * 4.0f)) << x << "," << y;  // a mean of 4
      EXPECT_TRUE(one.at(x, y)[0] == 0.0f || one.at(x, y)[0] == 1.0f) << x << "," << y;
    }
  const float edge = four.at(22, 16)[0];  // two thirds covered: a half or three quarters
  EXPECT_TRUE(edge == 0.5f || edge == 0.75f) << edge;
  // 177.8 px²; four samples miss at most an eighth of each of the 4 × 14 edge pixels.
  EXPECT_NEAR(area, (0.6 / 0.045) * (0.6 / 0.045), 4 * 14 / 8.0);
  EXPECT_EQ(four.width, 32);
  // Supersampled 2×2 as well: 16 samples, the edge pixel within a sixteenth of its two thirds.
  const ImageF sixteen = render(4, 2);
  EXPECT_EQ(sixteen.width, 32);
  const float fine = sixteen.at(22, 16)[0];
  EXPECT_FLOAT_EQ(fine * 16.0f, std::round(fine * 16.0f));
  EXPECT_NEAR(fine, 2.0 / 3.0, 1.0 / 16.0);
  EXPECT_FLOAT_EQ(sixteen.at(16, 16)[0], 1.0f);
}

TEST(ForwardPass, EachPixelsSamplesArePartedByTheirCoc) {
  // The quad of the test above (grey 0.5), in focus at 2 m; at f/0.5 the sky behind it blurs
  // by A·f/Zf·W/S = 0.1·0.05/2·32/0.036 = 2.2 px. With part_coc_px 1 a pixel whose 16 samples
  // span that is parted: column 22's left two thirds are the quad, its near part (CoC 0) in
  // grey 0.5 × its share, its samples' mean x about the middle of [0, 2/3], a sixth left of the
  // centre, the far part's (the sky, CoC 2.2) the middle of [2/3, 1], a third right of it.
  auto render = [](double focusM, double fNumber = 0.5) {
    PassHarness forward("forward", {{"samples", 4}, {"supersample", 2}, {"part_coc_px", 1}},
                        {32, 32}, quadAt2m(glm::vec3(0.5f)), Background{.color = {0, 0, 0}});
    forward.camera() = originCamera(50, fNumber, focusM);
    forward.run();
    PartsImages p = readPixelParts(forward.texture("part_index"), forward.buffer("parts"));
    return std::tuple{p.nearPart, p.cocs, p.nearShape, p.farShape, p.count};
  };
  const auto [near, cocs, nearShape, farShape, parted] = render(2);
  const float edge = near.at(22, 16)[3];
  EXPECT_FLOAT_EQ(edge * 16.0f, std::round(edge * 16.0f));
  EXPECT_NEAR(edge, 2.0 / 3.0, 1.0 / 16.0);
  EXPECT_NEAR(near.at(22, 16)[0], 0.5f * edge, 1e-3f);
  EXPECT_NEAR(cocs.at(22, 16)[0], 0.0f, 1e-3f);
  EXPECT_NEAR(cocs.at(22, 16)[1], 2.22f, 0.01f);
  // A sample stands for a sixteenth of the pixel: means within one sample's spacing.
  EXPECT_NEAR(nearShape.at(22, 16)[0], -1.0 / 6.0, 1.0 / 16.0);
  EXPECT_NEAR(nearShape.at(22, 16)[1], 0.0, 1.0 / 16.0);
  EXPECT_NEAR(farShape.at(22, 16)[0], 1.0 / 3.0, 1.0 / 16.0);
  // The near part's box: 12·variance of x uniform over 2/3 of the pixel is (2/3)², plus a
  // sample's sixteenth and the receiving pixel's one; along y the whole pixel's.
  EXPECT_NEAR(nearShape.at(22, 16)[2], std::sqrt(1.0 + 4.0 / 9.0 + 1.0 / 16.0), 0.06);
  EXPECT_NEAR(nearShape.at(22, 16)[3], std::sqrt(2.0), 0.06);
  // Inside and outside the quad no sample differs: nothing parted. The quad, rows and columns
  // 9.33 to 22.67, has 52 pixels partly covered, each parted.
  EXPECT_FLOAT_EQ(near.at(16, 16)[3], 0.0f);
  EXPECT_FLOAT_EQ(near.at(2, 16)[3], 0.0f);
  EXPECT_EQ(parted, 52u);
  // Focused at 10 m the quad is the near part still (nearer, its CoC the lesser: in front of
  // the focus, negative), the sky the far one.
  const auto [farNear, farCocs, farNearShape, farFarShape, farParted] = render(10);
  EXPECT_NEAR(farNear.at(22, 16)[3], 2.0 / 3.0, 1.0 / 16.0);
  EXPECT_LT(farCocs.at(22, 16)[0], -1.0f);
  EXPECT_GT(farCocs.at(22, 16)[1], 0.0f);
  EXPECT_EQ(farParted, 52u);
  // At f/16 no CoC the view holds reaches a pixel: the pass knows it from the scene's
  // bounds and parts nothing.
  const auto [sharpNear, sharpCocs, sharpNearShape, sharpFarShape, sharpParted] = render(2, 16);
  for (int x : {2, 16, 22}) EXPECT_FLOAT_EQ(sharpNear.at(x, 16)[3], 0.0f) << x;
  EXPECT_EQ(sharpParted, 0u);
}

TEST(ForwardPass, APartLiesWhereItsLightIs) {
  // The quad of the tests above in two: dark (0) from x = -0.3 m to 0.285 m, 6.33 px right of
  // the centre, and bright (1) from there to the edge at 6.67 px. Column 22's near part is its
  // left two thirds, the dark third and then the bright one: its light lies in the middle of
  // the bright third, the pixel's centre, where its samples' mean is a sixth left of it. Of the
  // 8 columns of samples, the bright third holds 2 (x = 7/16 and 9/16 of the pixel): a box of
  // 12·variance (1/8)² + a sample's sixteenth + the receiving pixel's one.
  PassHarness forward("forward", {{"samples", 4}, {"supersample", 2}, {"part_coc_px", 1}}, {32, 32},
                      quadScene({{{-0.3f, -0.3f}, {0.285f, 0.3f}, -2.0f, glm::vec3(0.0f)},
                                 {{0.285f, -0.3f}, {0.3f, 0.3f}, -2.0f, glm::vec3(1.0f)}}),
                      Background{.color = {0, 0, 0}});
  forward.camera() = originCamera(50, 0.5, 2);
  forward.run();
  const PartsImages p = readPixelParts(forward.texture("part_index"), forward.buffer("parts"));
  EXPECT_NEAR(p.nearPart.at(22, 16)[3], 2.0 / 3.0, 1.0 / 16.0);
  EXPECT_NEAR(p.nearPart.at(22, 16)[0], 1.0 / 4.0, 1.0 / 16.0);  // 2 columns of 8 bright
  EXPECT_NEAR(p.nearShape.at(22, 16)[0], 0.0, 1e-3);
  EXPECT_NEAR(p.nearShape.at(22, 16)[2], std::sqrt(1.0 + 3.0 / 64.0 + 1.0 / 16.0), 0.01);
  EXPECT_NEAR(p.nearShape.at(22, 16)[3],
              std::sqrt(1.0 + 6.0 * (0.3125 * 0.3125 + 0.1875 * 0.1875) + 1.0 / 16.0), 0.01);
  // A part all black lies where its samples are: the sky's far part, a third right.
  EXPECT_NEAR(p.farShape.at(22, 16)[0], 1.0 / 3.0, 1.0 / 16.0);
}

// The quad of the tests above in grey 0.5, parted at f/0.5 in focus at 2 m, on an image `size`
// px square drawn in tiles of `tilePx`.
std::unique_ptr<PassHarness> partedQuadInTiles(int size, int tilePx) {
  auto forward = std::make_unique<PassHarness>(
      "forward",
      nlohmann::json{{"samples", 4}, {"supersample", 2}, {"part_coc_px", 1}, {"tile_px", tilePx}},
      glm::ivec2(size, size), quadAt2m(glm::vec3(0.5f)), Background{.color = {0, 0, 0}});
  forward->camera() = originCamera(50, 0.5, 2);
  forward->run();
  return forward;
}

TEST(ForwardPass, AnImageJustPastATileIsDrawnInLargerTilesNotASliverMore) {
  // An overscan of a pixel each side of 32 px is 34: in 16-px tiles a third row and column of
  // 2 px, five more scene draws. A last tile of an eighth of one or less is shared out: two
  // tiles of 17 a side.
  EXPECT_EQ(tileSide(34, 16), 17);
  EXPECT_EQ(tileSide(32, 16), 16);
  EXPECT_EQ(tileSide(36, 16), 16);  // a last tile of 4 px is drawn
  EXPECT_EQ(tileSide(12, 16), 12);
  EXPECT_EQ(tileSide(516, 256), 258);
  EXPECT_EQ(tileSide(1932, 256), 256);
  const auto whole = partedQuadInTiles(34, 512), tiled = partedQuadInTiles(34, 16);
  EXPECT_EQ(tiled->report("aa_tiles"), 4.0);
  EXPECT_EQ(tiled->resource("ms_color").width, 34);
  EXPECT_EQ(tiled->resource("ms_color").height, 34);
  const ImageF a = whole->texture("color"), b = tiled->texture("color");
  float largest = 0.0f;
  for (size_t i = 0; i < a.rgba.size(); ++i)
    largest = std::max(largest, std::abs(a.rgba[i] - b.rgba[i]));
  // The halving blit's linear filter, over 68 texels and over 34, rounds an edge row a step of
  // half float apart (0.06247 against 0.0625); a sample covered or not would be 0.03.
  EXPECT_LE(largest, 3.1e-5f);
  EXPECT_GT(a.at(10, 17)[0], 0.0f);  // the quad is there
}

TEST(ForwardPass, ATiledRenderIsTheWholeFramesWithScratchATile) {
  // The parted quad above, drawn in 8-px tiles (16 of them; the quad's edges at 9.33 and 22.67
  // lie inside tiles, the seams at 8, 16 and 24 cross it and the sky): each output as the
  // frame drawn whole gives it, the multisampled target a tile of 16² supersampled texels.
  const auto whole = partedQuadInTiles(32, 512), tiled = partedQuadInTiles(32, 8);
  EXPECT_EQ(whole->resource("ms_color").width, 64);
  EXPECT_EQ(tiled->resource("ms_color").width, 16);
  EXPECT_EQ(tiled->resource("ss_depth").height, 16);
  EXPECT_EQ(tiled->report("aa_tiles"), 16.0);
  auto largestDifference = [](const ImageF& a, const ImageF& b) {
    float largest = 0.0f;
    for (size_t i = 0; i < a.rgba.size(); ++i)
      largest = std::max(largest, std::abs(a.rgba[i] - b.rgba[i]));
    return largest;
  };
  for (const char* slot : {"color", "depth"})
    EXPECT_LE(largestDifference(whole->texture(slot), tiled->texture(slot)), 1e-6f) << slot;
  // The records listed tile by tile, in another order: each pixel's the same.
  const PartsImages a = readPixelParts(whole->texture("part_index"), whole->buffer("parts"));
  const PartsImages b = readPixelParts(tiled->texture("part_index"), tiled->buffer("parts"));
  EXPECT_LE(largestDifference(a.nearPart, b.nearPart), 1e-6f);
  EXPECT_LE(largestDifference(a.cocs, b.cocs), 1e-6f);
  EXPECT_LE(largestDifference(a.nearShape, b.nearShape), 1e-6f);
  EXPECT_LE(largestDifference(a.farShape, b.farShape), 1e-6f);
  EXPECT_EQ(a.count, b.count);
  EXPECT_GT(a.nearPart.at(22, 16)[3], 0.5f);  // parted: the test has an edge
  // The list holds the pixels parted and no more, however many tiles grew it.
  EXPECT_EQ(tiled->resource("parts").bytes,
            kPixelPartsHeaderBytes + size_t(b.count) * kPixelPartsRecordBytes);
}

TEST(ForwardPass, AntiAliasedOnlyOverTheBoxOfWhatIsSharp) {
  // The quad of the tests above in focus at 2 m (f/0.5), and one at 5 m to its right, blurred
  // by 1.3 px (2.2 · (1 − 2/5)), its left edge at column 26.67. With aa_coc_px 1 the 16-sample
  // render covers the box of the sharp quad's pixels, columns and rows 9 to 22, widened by 2:
  // 7 to 24, 18² px. There the edge is anti-aliased as without the box; outside it the far
  // quad's edge is one sample a pixel, or (outside_aa "none") not drawn at all.
  const Scene scene = quadScene({{{-0.3f, -0.3f}, {0.3f, 0.3f}, -2.0f, {1, 1, 1}},
                                 {{1.2f, -0.5f}, {1.7f, 0.5f}, -5.0f, {1, 1, 1}}});
  const Camera camera = originCamera(50, 0.5, 2);
  PassHarness depth("depth", nlohmann::json::object(), {32, 32}, scene);
  depth.camera() = camera;
  depth.run();
  auto render = [&](nlohmann::json params) {
    PassHarness forward("forward", params, {32, 32}, scene, Background{.color = {0, 0, 0}});
    forward.camera() = camera;
    if (params.contains("aa_coc_px")) forward.share("linear_depth", depth.resource("linear_depth"));
    forward.run();
    // Each of these draws every pixel, opaque, and says so (what normalize may take unread).
    const ImageF color = forward.texture("color");
    EXPECT_EQ(forward.resource("color").uniformAlpha, 1.0f) << params.dump();
    for (size_t i = 3; i < color.rgba.size(); i += 4) EXPECT_EQ(color.rgba[i], 1.0f) << i;
    return std::pair{color, params.contains("aa_coc_px") ? forward.report("aa_pixels") : 0.0};
  };
  const auto [boxed, pixels] = render({{"samples", 4}, {"supersample", 2}, {"aa_coc_px", 1}});
  const ImageF everywhere = render({{"samples", 4}, {"supersample", 2}}).first;
  const ImageF one = render(nlohmann::json::object()).first;
  EXPECT_EQ(pixels, 18.0 * 18.0);
  for (int x : {8, 9, 16, 22, 23})
    EXPECT_FLOAT_EQ(boxed.at(x, 16)[0], everywhere.at(x, 16)[0]) << x;
  EXPECT_NEAR(everywhere.at(22, 16)[0], 2.0 / 3.0, 1.0 / 16.0);
  EXPECT_NEAR(everywhere.at(26, 16)[0], 1.0 / 3.0, 1.0 / 16.0);  // the far edge, 16 samples
  for (int x : {25, 26, 27, 31}) EXPECT_FLOAT_EQ(boxed.at(x, 16)[0], one.at(x, 16)[0]) << x;
  EXPECT_TRUE(one.at(26, 16)[0] == 0.0f || one.at(26, 16)[0] == 1.0f);
  // outside_aa "none": the box as before, nothing outside it (alpha zero, not the sky's one),
  // though a frame before (at f/16, sharp everywhere) drew every pixel of the same targets.
  PassHarness forward(
      "forward", {{"samples", 4}, {"supersample", 2}, {"aa_coc_px", 1}, {"outside_aa", "none"}},
      {32, 32}, scene, Background{.color = {0, 0, 0}});
  forward.share("linear_depth", depth.resource("linear_depth"));
  forward.camera() = originCamera(50, 16, 2);
  forward.run();
  EXPECT_EQ(forward.texture("color").at(31, 16)[3], 1.0f);
  EXPECT_EQ(forward.resource("color").uniformAlpha, 1.0f);  // the box is the whole frame
  forward.camera() = camera;
  forward.run();
  const ImageF undrawn = forward.texture("color");
  EXPECT_FALSE(forward.resource("color").uniformAlpha.has_value());
  for (int x : {8, 16, 22, 23})
    for (int c = 0; c < 4; ++c) EXPECT_EQ(undrawn.at(x, 16)[c], boxed.at(x, 16)[c]) << x;
  for (int x : {4, 25, 26, 31}) {
    EXPECT_EQ(boxed.at(x, 16)[3], 1.0f) << x;
    for (int c = 0; c < 4; ++c) EXPECT_EQ(undrawn.at(x, 16)[c], 0.0f) << x;
  }
}

TEST(ForwardPass, APixelItSampledAndDidNotPartIsMarkedWholeAndOneItDidNotSampleIsNot) {
  // The two quads above, parting at 1 px (the sharp quad's edges before the sky at 2.2 px):
  // inside the sharp quad its samples are one surface, kSampledWhole; column 22 is parted;
  // the blurred quad at column 28 lies outside the anti-aliased box (7 to 24), where no sample
  // says what the pixel holds: zero. The list's header says this frame marked its pixels; at
  // f/16 none can be parted, the index is left as it was, and the header says so.
  const Scene scene = quadScene({{{-0.3f, -0.3f}, {0.3f, 0.3f}, -2.0f, {1, 1, 1}},
                                 {{1.2f, -0.5f}, {1.7f, 0.5f}, -5.0f, {1, 1, 1}}});
  PassHarness depth("depth", nlohmann::json::object(), {32, 32}, scene);
  PassHarness forward("forward",
                      {{"samples", 4},
                       {"supersample", 2},
                       {"aa_coc_px", 1},
                       {"part_coc_px", 1},
                       {"outside_aa", "none"}},
                      {32, 32}, scene, Background{.color = {0, 0, 0}});
  forward.share("linear_depth", depth.resource("linear_depth"));
  auto run = [&](double fNumber) {
    depth.camera() = forward.camera() = originCamera(50, fNumber, 2);
    depth.run();
    forward.run();
    uint32_t header[2];
    std::memcpy(header, forward.buffer("parts").data(), sizeof(header));
    return std::pair{forward.texture("part_index"), header[1]};
  };
  const auto [index, marked] = run(0.5);
  EXPECT_EQ(marked, 1u);
  EXPECT_EQ(uint32_t(index.at(16, 16)[0]), kSampledWhole);
  EXPECT_EQ(uint32_t(index.at(8, 16)[0]), kSampledWhole);  // the sky, inside the box
  const uint32_t edge = uint32_t(index.at(22, 16)[0]);
  EXPECT_GE(edge, 1u);
  EXPECT_LT(edge, kSampledWhole);
  EXPECT_EQ(uint32_t(index.at(28, 16)[0]), 0u);
  EXPECT_EQ(run(16).second, 0u);
}

TEST(ForwardPass, AWholePixelThatIsBlurredSaysWhereItsLightLies) {
  // Two quads side by side at 2 m, white left of x = 0.0225 m (half a pixel: column 16's middle)
  // and black right of it, focused at 1 m (f/0.5: CoC 2.3 px): column 16 is one surface, not
  // parted, its left half white. Its 16 samples lie in 8 columns of it, the white ones at 1/16,
  // 3/16, 5/16 and 7/16: its light lies a quarter pixel left of its centre, -256/1024 in the
  // index's x bits, 0 in y. Inside the white quad it lies at the centre. In focus (at 2 m) the
  // index says nothing of it: a pixel under a pixel of CoC is not splatted.
  const Scene scene = quadScene({{{-0.3f, -0.3f}, {0.0225f, 0.3f}, -2.0f, {1, 1, 1}},
                                 {{0.0225f, -0.3f}, {0.3f, 0.3f}, -2.0f, {0, 0, 0}}});
  auto indexAt = [&](double focusM, glm::ivec2 texel) {
    PassHarness forward("forward", {{"samples", 4}, {"supersample", 2}, {"part_coc_px", 1}},
                        {32, 32}, scene, Background{.color = {0, 0, 0}});
    forward.camera() = originCamera(50, 0.5, focusM);
    forward.run();
    std::vector<uint32_t> index(32 * 32);
    glGetTextureImage(forward.resource("part_index").id(), 0, GL_RED_INTEGER, GL_UNSIGNED_INT,
                      GLsizei(index.size() * 4), index.data());
    return index[size_t(texel.y) * 32 + size_t(texel.x)];
  };
  auto offset = [](uint32_t bits) {  // 10 bits, two's complement
    return int(bits & 1023u) - int(bits & 512u) * 2;
  };
  const uint32_t edge = indexAt(1.0, {16, 16});
  EXPECT_EQ(edge & kSampledWhole, kSampledWhole);
  EXPECT_EQ(offset(edge >> 10), -256);
  EXPECT_EQ(offset(edge), 0);
  EXPECT_EQ(indexAt(1.0, {12, 16}), kSampledWhole);
  EXPECT_EQ(indexAt(2.0, {16, 16}), kSampledWhole);  // in focus: resolved in its pixel
}

TEST(ForwardPass, EdgePixelsWhereTheImageIsSharpAreDrawnAgainFiner) {
  // The two quads above: the sharp one's right edge 2/3 into column 22, the far one (CoC 1.3)
  // 2/3 into column 26 from its right. 16 samples a pixel lie in 8 columns of it (2
  // supersamples × the 4 multisample columns at 1/8, 3/8, 5/8, 7/8 of a texel): 5 of the 8 are
  // left of 2/3, 0.625. Drawn again at edge_supersample 4, 64 samples in 16 columns: 11 of 16,
  // 0.6875, and the near part's coverage the same. With ms_coc_px 1 the far quad's edge is not
  // sharp: drawn as before (3/8), as is what is not an edge.
  const Scene scene = quadScene({{{-0.3f, -0.3f}, {0.3f, 0.3f}, -2.0f, {1, 1, 1}},
                                 {{1.2f, -0.5f}, {1.7f, 0.5f}, -5.0f, {1, 1, 1}}});
  PassHarness depth("depth", nlohmann::json::object(), {32, 32}, scene);
  depth.camera() = originCamera(50, 0.5, 2);
  depth.run();
  auto render = [&](int edgeSupersample) {
    auto forward =
        std::make_unique<PassHarness>("forward",
                                      nlohmann::json{{"samples", 4},
                                                     {"supersample", 2},
                                                     {"aa_coc_px", 8},
                                                     {"part_coc_px", 1},
                                                     {"edge_supersample", edgeSupersample},
                                                     {"edge_coc_px", 1}},
                                      glm::ivec2(32, 32), scene, Background{.color = {0, 0, 0}});
    forward->camera() = originCamera(50, 0.5, 2);
    forward->share("linear_depth", depth.resource("linear_depth"));
    forward->run();
    return forward;
  };
  const auto sixteen = render(1), fine = render(4);
  const ImageF coarse = sixteen->texture("color"), refined = fine->texture("color");
  EXPECT_FLOAT_EQ(coarse.at(22, 16)[0], 0.625f);
  EXPECT_FLOAT_EQ(refined.at(22, 16)[0], 0.6875f);
  const PartsImages parts = readPixelParts(fine->texture("part_index"), fine->buffer("parts"));
  EXPECT_FLOAT_EQ(parts.nearPart.at(22, 16)[3], 0.6875f);
  EXPECT_FLOAT_EQ(coarse.at(26, 16)[0], 0.375f);
  for (int x : {2, 16, 26, 30}) EXPECT_EQ(refined.at(x, 16)[0], coarse.at(x, 16)[0]) << x;
  // The quad's 52 pixels partly covered, and some beside them (an edge near their side).
  const double edges = fine->report("edge_pixels");
  EXPECT_GE(edges, 52.0);
  EXPECT_LE(edges, 52.0 + 4 * 16.0);
  const std::string message = inputErrorOf([] {
    PassHarness("forward", {{"samples", 4}, {"supersample", 1}, {"edge_supersample", 4}}, {32, 32});
  });
  EXPECT_NE(message.find("field 'edge_supersample': 4 must be 4, 6 or 8, with supersample 2 "),
            std::string::npos)
      << message;
}

TEST(ForwardPass, MultisampledOnlyOverTheBoxOfWhatIsSharperStill) {
  // 64², 88.9 px a unit of tangent: a quad ±0.15 m in focus at 2 m (f/0.5), pixels 25 to 38,
  // and one 1.2 to 1.7 m right at 5 m, blurred by 2.6 px, columns 53 to 62, rows 23 to 40;
  // the sky's CoC is 4.4. With aa_coc_px 3 the box holds both quads, 41 × 22 px widened by 2;
  // with ms_coc_px 1 only the near quad's 18² (a third of it) is multisampled: its edges as at
  // 16 samples, the far quad's left edge (2/3 of pixel 53 covered) at the 2x2 supersamples
  // alone, one of its two columns: 1/2. Not split where the sharper box is over half the box
  // (the near quad ±0.25 m: 26² of 45 × 26) or the box is the whole frame (aa_coc_px 5).
  const Camera camera = originCamera(50, 0.5, 2);
  auto render = [&](float nearHalf, double msCocPx, double aaCocPx) {
    const Scene scene = quadScene({{{-nearHalf, -nearHalf}, {nearHalf, nearHalf}, -2.0f, {1, 1, 1}},
                                   {{1.2f, -0.5f}, {1.7f, 0.5f}, -5.0f, {1, 1, 1}}});
    PassHarness depth("depth", nlohmann::json::object(), {64, 64}, scene);
    depth.camera() = camera;
    depth.run();
    PassHarness forward("forward",
                        {{"samples", 4},
                         {"supersample", 2},
                         {"aa_coc_px", aaCocPx},
                         {"ms_coc_px", msCocPx},
                         {"outside_aa", "none"}},
                        {64, 64}, scene, Background{.color = {0, 0, 0}});
    forward.camera() = camera;
    forward.share("linear_depth", depth.resource("linear_depth"));
    forward.run();
    return std::tuple{forward.texture("color"), forward.report("aa_pixels"),
                      msCocPx > 0 ? forward.report("ms_pixels") : 0.0};
  };
  const auto [split, aaPixels, msPixels] = render(0.15f, 1, 3);
  const ImageF sixteen = std::get<0>(render(0.15f, 0, 3));
  EXPECT_EQ(aaPixels, 41.0 * 22.0);
  EXPECT_EQ(msPixels, 18.0 * 18.0);
  for (int x : {24, 25, 32, 38, 39}) EXPECT_FLOAT_EQ(split.at(x, 32)[0], sixteen.at(x, 32)[0]) << x;
  EXPECT_NEAR(sixteen.at(53, 32)[0], 2.0 / 3.0, 1.0 / 16.0);
  EXPECT_FLOAT_EQ(split.at(53, 32)[0], 0.5f);
  for (int x : {52, 54}) EXPECT_FLOAT_EQ(split.at(x, 32)[0], sixteen.at(x, 32)[0]) << x;
  const auto [wider, widerAaPixels, widerMsPixels] = render(0.25f, 1, 3);
  EXPECT_EQ(widerAaPixels, 45.0 * 26.0);
  EXPECT_EQ(widerMsPixels, widerAaPixels);
  EXPECT_FLOAT_EQ(wider.at(53, 32)[0], sixteen.at(53, 32)[0]);
  const auto [whole, wholeAaPixels, wholeMsPixels] = render(0.15f, 1, 5);
  EXPECT_EQ(wholeMsPixels, 64.0 * 64.0);
  EXPECT_FLOAT_EQ(whole.at(53, 32)[0], sixteen.at(53, 32)[0]);
}

TEST(ForwardPass, AViewAllSharpOrAllBlurredTakesItsBoxFromTheSceneWithoutTheDepth) {
  // The two quads above. At f/16 every CoC the view can see (quads and sky) is under 1 px: the
  // 16 samples cover the whole frame, though the depth given says every pixel is blurred (at
  // 0.1 m). Focused at 0.3 m, at f/0.5, none is under 1 px: one sample everywhere, though the
  // depth given says every pixel is at the focus. Neither reads the depth.
  const Scene scene = quadScene({{{-0.3f, -0.3f}, {0.3f, 0.3f}, -2.0f, {1, 1, 1}},
                                 {{1.2f, -0.5f}, {1.7f, 0.5f}, -5.0f, {1, 1, 1}}});
  auto aaPixels = [&](const Camera& camera, float depthGiven) {
    PassHarness forward("forward", {{"samples", 4}, {"supersample", 2}, {"aa_coc_px", 1}}, {32, 32},
                        scene, Background{.color = {0, 0, 0}});
    forward.camera() = camera;
    forward.setTexture("linear_depth", ImageF{32, 32, std::vector<float>(32 * 32 * 4, depthGiven)});
    forward.run();
    return forward.report("aa_pixels");
  };
  EXPECT_EQ(aaPixels(originCamera(50, 16, 2), 0.1f), 32.0 * 32.0);
  EXPECT_EQ(aaPixels(originCamera(50, 0.5, 0.3), 0.3f), 0.0);
}

}  // namespace
}  // namespace dof::test
