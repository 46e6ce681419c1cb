// camera.overscan_px: the graph runs on the image widened by a margin each side, the sensor as
// much wider, and the output is cropped back: nothing in the frame moves, and what lies past its
// edge can blur into it as the lens sees it.
#include <gtest/gtest.h>

#include <cmath>

#include "gl_environment.h"
#include "graph/renderer.h"
#include "image/metrics.h"
#include "render_helpers.h"

namespace dof::test {
namespace {

ImageF render(Renderer& renderer) {
  renderer.render();
  return renderer.output();
}

// The root-mean-square difference of the RGB of the pixels within `band` of the image's edge
// (border) or farther in.
double rms(const ImageF& a, const ImageF& b, int band, bool border) {
  double sum = 0.0;
  int count = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const bool inBand = x < band || y < band || x >= a.width - band || y >= a.height - band;
      if (inBand != border) continue;
      for (int c = 0; c < 3; ++c) sum += std::pow(a.at(x, y)[c] - b.at(x, y)[c], 2.0);
      count += 3;
    }
  return std::sqrt(sum / count);
}

TEST(Overscan, TheFrameIsWhereItWasAndCroppedToItsSize) {
  const glm::ivec2 size(64, 64);
  // One sample a pixel: the pixel grid itself compared, not where multisamples flip at edges.
  const std::vector<std::string> oneSample = {"forward.samples=1", "forward.supersample=1"};
  std::vector<std::string> oneSampleWide = oneSample;
  oneSampleWide.push_back("camera.overscan_px=5");
  Renderer plain(graphRequest("pinhole.json", "builtin:cubes", size, oneSample), gl());
  Renderer wide(graphRequest("pinhole.json", "builtin:cubes", size, oneSampleWide), gl());
  EXPECT_EQ(wide.graph().size, glm::ivec2(74, 74));
  const ImageF a = render(plain), b = render(wide);
  ASSERT_EQ(b.width, 64);
  ASSERT_EQ(b.height, 64);
  // The same pixel grid through the wider sensor: float rounding of the projection only.
  EXPECT_GT(compareImages(a, b).psnr, 80.0);
  // The accumulation buffer's lens already sees past the frame: the margin changes nothing.
  const std::vector<std::string> accumulation = {"camera.f_number=0.3", "accumulation.samples=16"};
  std::vector<std::string> widened = accumulation;
  widened.push_back("camera.overscan_px=8");
  Renderer lens(graphRequest("accumulation.json", "builtin:cubes", size, accumulation), gl());
  Renderer lensWide(graphRequest("accumulation.json", "builtin:cubes", size, widened), gl());
  EXPECT_GT(compareImages(render(lens), render(lensWide)).psnr, 60.0);
  // A half-resolution resource is cropped by half the margin.
  const ImageF half = wide.cropped(ImageF{37, 37, std::vector<float>(37 * 37 * 4, 0.0f)});
  EXPECT_EQ(half.width, 32);
  EXPECT_EQ(half.height, 32);
}

TEST(Overscan, AForegroundPastTheFrameEdgeBlursIntoItAsThroughTheLens) {
  // builtin:cubes at f/0.113: the nearest cubes run off the bottom of the frame, blurred 24 px
  // at 96²; their blur into the frame comes from what the frame does not show.
  const glm::ivec2 size(96, 96);
  const std::vector<std::string> lens = {"camera.f_number=0.113"};
  std::vector<std::string> reference = lens, narrow = lens, widened = lens;
  reference.push_back("accumulation.samples=256");
  narrow.push_back("camera.overscan_px=0");
  widened.push_back("camera.overscan_px=12");
  Renderer truth(graphRequest("accumulation.json", "builtin:cubes", size, reference), gl());
  Renderer plain(graphRequest("ppll_dof.json", "builtin:cubes", size, narrow), gl());
  Renderer wide(graphRequest("ppll_dof.json", "builtin:cubes", size, widened), gl());
  const ImageF expected = render(truth), without = render(plain), with = render(wide);
  // Measured 0.053 without and 0.031 with in the 8-px band; the rest of the frame 0.040 both.
  EXPECT_LT(rms(with, expected, 8, true), 0.7 * rms(without, expected, 8, true));
  EXPECT_NEAR(rms(with, expected, 8, false), rms(without, expected, 8, false), 0.002);
}

}  // namespace
}  // namespace dof::test
