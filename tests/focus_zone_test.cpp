// The zone around the focus end to end: builtin:rows (small turned cubes in rows from 1.5 to
// 8 m before a black sky, focused at 2 m, 50 mm at f/1.4 on 256 px: CoC 0 to 4.7 px, the sky
// 6.3), where an edge pixel is part cube, part sky, against the accumulation reference. Each
// part of such a pixel must blur by its own CoC (forward's parts, ppll_sort's edge_parts).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "image/image_io.h"
#include "image/metrics.h"
#include "render_helpers.h"

namespace dof::test {
namespace {

const std::vector<std::string> kRowsCamera = {"camera.f_number=1.4"};

ImageF rowsBy(const std::string& graph, std::vector<std::string> overrides = {}) {
  overrides.insert(overrides.begin(), kRowsCamera.begin(), kRowsCamera.end());
  return renderOnce(graphRequest(graph, "builtin:rows", {256, 256}, std::move(overrides)));
}

ImageF rowsReference() {
  return rowsBy("accumulation.json", {"accumulation.samples=256", "accumulation.progress=false"});
}

// The mean of sRGB-encoded b − a over every pixel and colour, in 8-bit steps.
double meanSignedError(const ImageF& a, const ImageF& b) {
  double sum = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int c = 0; c < 3; ++c)
        sum += srgbEncode(std::clamp(b.at(x, y)[c], 0.0f, 1.0f)) -
               srgbEncode(std::clamp(a.at(x, y)[c], 0.0f, 1.0f));
  return 255.0 * sum / (3.0 * a.width * a.height);
}

// Measured 47.2 dB and -0.04/255 against these 256 samples, 48.0 with the edges where the image
// is sharp drawn again at 64 samples a pixel (46.7 and 47.5 before a part's box lay where its
// light is, weighted by its samples' luminance; 45.0 before a whole pixel's light crossed from its
// box where its surface ends and its sprite started where its light is; 43.0 before a pixel
// not parted spread into a neighbour on another surface; 38.7 before a parted pixel's sharper
// part spread by its own CoC, the sky filled what the splats leave of its pixels and a parted
// pixel's own part hid what is behind by its share; a pixel's nearest node in the pinhole's
// colour, splatted at its own CoC: 33.2 dB, +0.53/255). Against 1024 samples the benchmark reads
// both within 3 dB of 256 samples (docs/benchmark/focus_zone).
TEST(FocusZone, TheRowsAcrossTheFocusComeOutUnbiased) {
  const ImageF truth = rowsReference();
  const ImageF image = rowsBy("ppll_dof.json");
  const double psnr = compareImages(image, truth).psnr;
  const double bias = meanSignedError(truth, image);
  std::cout << "builtin:rows f/1.4: " << psnr << " dB, mean signed error " << bias << "/255\n";
  EXPECT_GT(psnr, 46.8);
  EXPECT_LT(std::abs(bias), 0.5);
  const ImageF edges = rowsBy("ppll_dof.json", {"pinhole.edge_supersample=4"});
  const double finer = compareImages(edges, truth).psnr;
  std::cout << "  the edges at 64 samples a pixel: " << finer << " dB\n";
  EXPECT_GT(finer, 47.6);
  EXPECT_LT(std::abs(meanSignedError(truth, edges)), 0.5);
}

TEST(FocusZone, AnEdgePixelGivesTheBlurredSkyNoneOfTheSharpCubesColour) {
  // The row at the focus (2 m; image rows 116 to 139): its cubes are sharp, so where the
  // reference is black in the row's band the lens gives the sky between them nothing of theirs.
  // An edge pixel centred on the sky there is part cube: splatted whole at the sky's CoC it
  // spread the cube's colour up to 6 px into the gap (at most 0.068, mean 0.0012); parted, the
  // cube's part stays in place and the sky's carries none of it.
  const ImageF truth = rowsReference();
  const ImageF image = rowsBy("ppll_dof.json");
  double most = 0, sum = 0;
  int gap = 0;
  for (int y = 116; y < 140; ++y)
    for (int x = 0; x < 256; ++x) {
      const float* t = truth.at(x, y);
      if (t[0] + t[1] + t[2] >= 3e-3f) continue;
      const float* p = image.at(x, y);
      const double v = (p[0] + p[1] + p[2]) / 3.0;
      most = std::max(most, v);
      sum += v;
      ++gap;
    }
  ASSERT_GT(gap, 4000);  // most of the band is sky
  EXPECT_LT(most, 2e-3);
  EXPECT_LT(sum / gap, 1e-4);
}

TEST(FocusZone, ACubesEdgeOnThePixelGridSpillsOntoTheSkyAsTheLensDoes) {
  // A cube of the row before the focus (CoC −0.9 px) ends on the line between pixel columns 159
  // and 160 (image rows 176 to 179): no pixel there is part cube, part sky, so none is parted.
  // The lens spills 0.09 of the cube's red onto the sky pixel and takes as much from the cube's
  // (0.947 of 1.065). Kept in place, the sky pixel got none and the cube's kept it all; a pixel
  // not parted now spreads into a neighbour on another surface and takes the sky for what it
  // sent.
  const ImageF truth = rowsReference();
  const ImageF image = rowsBy("ppll_dof.json");
  for (int y = 176; y < 180; ++y) {
    SCOPED_TRACE(y);
    EXPECT_GT(truth.at(160, y)[0], 0.07f);
    EXPECT_GT(image.at(160, y)[0], 0.07f);
    EXPECT_NEAR(image.at(160, y)[0], truth.at(160, y)[0], 0.03f);
    EXPECT_NEAR(image.at(159, y)[0], truth.at(159, y)[0], 0.03f);
  }
}

}  // namespace
}  // namespace dof::test
