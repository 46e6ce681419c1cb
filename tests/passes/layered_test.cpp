// layered: where the layers are cut; a frame with nothing blurred comes back as it went in; a
// far layer's edge is the disc convolved with the edge; a blurred foreground spreads past its
// silhouette and turns see-through over what it hides.
#include <gtest/gtest.h>

#include "coc_frames.h"
#include "layered/layer_planes.h"
#include "pass_harness.h"

namespace dof::test {
namespace {

constexpr int kW = 128, kH = 48, kRow = 24;

struct Frame : CocFrame {
  Frame() : CocFrame{kW, kH} {}
};

ImageF layered(const Frame& frame, int layers = 9) {
  PassHarness pass("layered", {{"layers", layers}, {"rings", 4}}, {kW, kH});
  pass.setTexture("color", frame.color);
  pass.setTexture("coc", Format::R32F, frame.coc);
  pass.run();
  return pass.texture("color_out");
}

TEST(LayerCentres, OneAtTheFocusTheRestSharedByReach) {
  // 8 beyond the focus: a quarter of the reach is in front, so 2 near and 6 far.
  const std::vector<float> both = layerCentres(9, -20.0f, 60.0f, 0.5f);
  const std::vector<float> expected = {-20, -10, 0, 10, 20, 30, 40, 50, 60};
  ASSERT_EQ(both.size(), expected.size());
  for (size_t i = 0; i < both.size(); ++i) EXPECT_FLOAT_EQ(both[i], expected[i]) << i;
  const std::vector<float> farOnly = layerCentres(5, -0.2f, 30.0f, 0.5f);
  EXPECT_EQ(farOnly, (std::vector<float>{0, 7.5f, 15, 22.5f, 30}));
  EXPECT_EQ(layerCentres(9, -0.3f, 0.4f, 0.5f), std::vector<float>{0});  // nothing blurred
  EXPECT_EQ(layerCentres(3, -8.0f, 0.0f, 0.5f), (std::vector<float>{-8, -4, 0}));
}

TEST(LayeredPass, NothingBlurredComesBackUnchanged) {
  Frame f;
  for (int x = 0; x < kW; ++x)
    f.columns(x, x + 1, glm::vec3(x / 127.0f, 0.5f, 1.0f - x / 127.0f), x % 2 ? 0.4f : -0.4f);
  const ImageF out = layered(f);
  for (int x = 0; x < kW; ++x)
    for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(out.at(x, kRow)[c], f.color.at(x, kRow)[c]);
}

TEST(LayeredPass, AFarLayersEdgeIsTheDiscConvolvedWithTheEdge) {
  Frame f;  // white and black, both 20 px behind the focus: wholly the farthest layer
  f.columns(0, kW / 2, glm::vec3(1.0f), 20.0f);
  f.columns(kW / 2, kW, glm::vec3(0.0f), 20.0f);
  const ImageF out = layered(f, 3);
  double worst = 0.0;
  for (int x = 40; x < 88; ++x)
    worst = std::max(worst, std::abs(out.at(x, kRow)[1] - discOverEdge(kW / 2 - (x + 0.5), 10)));
  EXPECT_LT(worst, 0.04);
}

TEST(LayeredPass, BlurredBarsTurnSeeThroughAndKeepTheirLight) {
  Frame f;  // red bars 4 px wide every 19 px, 19 px in front of a grey wall in focus
  f.columns(0, kW, glm::vec3(0.2f), 0.0f);
  for (int x = 10; x + 4 <= kW; x += 19) f.columns(x, x + 4, glm::vec3(1, 0, 0), -19.0f);
  const ImageF out = layered(f);
  double mean = 0.0;
  for (int x = 29; x < 48; ++x) mean += out.at(x, kRow)[0] / 19.0;  // one period, inside
  EXPECT_NEAR(mean, (4 * 1.0 + 15 * 0.2) / 19.0, 0.03);  // the light of bars and wall, kept
  for (int x = 29; x < 33; ++x) EXPECT_LT(out.at(x, kRow)[0], 0.55f) << x;  // see-through
  EXPECT_GT(out.at(38, kRow)[0], 0.29f);  // between the bars, some of their red
  EXPECT_NEAR(out.at(38, kRow)[1], 0.2f * (1.0f - (out.at(38, kRow)[0] - 0.2f) / 0.8f), 0.02f);
}

}  // namespace
}  // namespace dof::test
