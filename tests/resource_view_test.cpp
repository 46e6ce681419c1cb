// What the viewer's Tab shows: every 2D texture of a compiled graph, the output as render
// writes it, single-channel textures in false colour over their range, "nothing" grey.
#include <gtest/gtest.h>

#include "graph/renderer.h"
#include "image/metrics.h"
#include "lens/lens_uniforms.h"
#include "test_paths.h"
#include "viewer/resource_view.h"

namespace dof::test {
namespace {

using viewer::displayTexture;

ImageF scalarImage(const std::vector<float>& values) {
  ImageF image{static_cast<int>(values.size()), 1, {}};
  for (float v : values) image.rgba.insert(image.rgba.end(), {v, v, v, 1.0f});
  return image;
}

void expectColour(const float* px, double t) {
  float expected[3];
  falseColor(t, expected);
  for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(px[c], expected[c]) << "t = " << t;
}

TEST(ResourceView, ListsTheOutputFirstThenEveryLiveTextureThenThePassesInternalOnes) {
  PassRegistry registry = PassRegistry::withBuiltins();
  GraphFile file = loadGraphFile(sourceDir() + "/graphs/ppll_dof.json", {}, registry);
  const CompiledGraph graph = compileGraph(std::move(file), registry, {{64, 64}});
  std::vector<std::string> names;
  for (const auto& v : viewer::viewableTextures(graph)) names.push_back(v.name);
  const std::vector<std::string> expected = {
      "normalize.color", "depth.linear_depth", "depth.depth", "coc.coc", "occlusion.occlusion",
      "build.heads", "pinhole.color", "pinhole.depth", "pinhole.part_index", "sort.sharp",
      "sort.complexity", "psf.psf", "psf.psf_sat", "splat.accum", "splat.focus_accum",
      "splat.near_accum",
      // the passes' scratch, declared as internal slots
      "build.early_depth", "pinhole.ms_color", "pinhole.ms_depth", "pinhole.ss_color",
      "pinhole.ss_depth", "splat.pyramid_sums", "splat.pyramid_near_sums", "splat.receivers",
      "splat.coarse_receivers", "splat.spread_tiles"};
  EXPECT_EQ(names, expected);
  const auto views = viewer::viewableTextures(graph);
  EXPECT_TRUE(views[0].output);
  EXPECT_FALSE(views[1].output);
  EXPECT_FALSE(views[15].internal);
  EXPECT_TRUE(views[16].internal);
  EXPECT_TRUE(views[16].image);   // early_depth: the pass' image size
  EXPECT_FALSE(views[21].image);  // pyramid_sums: an atlas sized while running
  EXPECT_FALSE(views[11].image);  // psf.psf: a table of its own size, not cropped
}

TEST(ResourceView, ScalarsSpanTheirRangeInFalseColour) {
  const auto d = displayTexture(scalarImage({2.0f, 4.0f, 3.0f, kSkyDepth}), Format::R32F, false);
  EXPECT_EQ(d.low, 2.0);
  EXPECT_EQ(d.high, 4.0);
  expectColour(d.image.at(0, 0), 0.0);
  expectColour(d.image.at(1, 0), 1.0);
  expectColour(d.image.at(2, 0), 0.5);
  EXPECT_FLOAT_EQ(d.image.at(3, 0)[0], 0.2f);  // the sky: grey, outside the range
  EXPECT_EQ(d.legend, "r32f, false colour 2 .. 4, grey: nothing there");
}

TEST(ResourceView, EachFormatsNothingIsGrey) {
  const auto depth = displayTexture(scalarImage({0.0f, 0.5f, 0.25f}), Format::Depth32F, false);
  EXPECT_EQ(depth.low, 0.25);
  EXPECT_FLOAT_EQ(depth.image.at(0, 0)[1], 0.2f);
  const auto heads = displayTexture(scalarImage({4294967295.0f, 7.0f, 1.0f}), Format::R32UI, false);
  EXPECT_EQ(heads.high, 7.0);
  EXPECT_FLOAT_EQ(heads.image.at(0, 0)[2], 0.2f);
  const auto flat = displayTexture(scalarImage({3.0f, 3.0f}), Format::R32F, false);
  expectColour(flat.image.at(0, 0), 0.5);
  EXPECT_EQ(flat.legend, "r32f, false colour 3 .. 3");
  const auto empty = displayTexture(scalarImage({kSkyDepth}), Format::R32F, false);
  EXPECT_EQ(empty.low, 0.0);
  EXPECT_EQ(empty.high, 0.0);
}

TEST(ResourceView, TheOutputIsShownAsRenderWritesIt) {
  ImageF colour{2, 1, {0.25f, 3.0f, 0.5f, 1.0f, 0.1f, 0.2f, 0.3f, 1.0f}};
  const auto output = displayTexture(colour, Format::RGBA32F, true);
  EXPECT_EQ(output.image.rgba, colour.rgba);
  EXPECT_EQ(output.legend, "rgba32f");
  // Any other colour texture is scaled so its largest value shows as 1.
  const auto other = displayTexture(colour, Format::RGBA32F, false);
  EXPECT_FLOAT_EQ(other.image.at(0, 0)[1], 1.0f);
  EXPECT_FLOAT_EQ(other.image.at(1, 0)[2], 0.1f);
  EXPECT_EQ(other.legend, "rgba32f, colour scaled by 1/3");
}

}  // namespace
}  // namespace dof::test
