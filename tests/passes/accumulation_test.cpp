// accumulation: the ground truth converges, keeps the focus plane sharp, and spreads a point
// to the CoC the lens math predicts.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "accumulation/aperture_samples.h"
#include "gl_environment.h"
#include "graph/renderer.h"
#include "image/metrics.h"
#include "pass_harness.h"
#include "render_helpers.h"
#include "test_paths.h"
#include "test_scenes.h"

namespace dof::test {
namespace {

ImageF accumulate(const std::string& samples, glm::ivec2 size,
                  const std::string& scene = "builtin:cubes", std::vector<std::string> extra = {}) {
  extra.insert(extra.begin(), {"accumulation.samples=" + samples, "accumulation.progress=false"});
  return renderOnce(graphRequest("accumulation.json", scene, size, extra));
}

TEST(AccumulationPass, ConvergesAsSamplesGrow) {
  const ImageF reference = accumulate("1024", {64, 64});
  double previous = 0.0;
  for (const char* n : {"4", "16", "64", "256"}) {
    const double psnr = compareImages(accumulate(n, {64, 64}), reference).psnr;
    EXPECT_GT(psnr, previous + 1.0) << "N = " << n;
    previous = psnr;
  }
  EXPECT_GT(previous, 35.0);
}

TEST(AccumulationPass, AutoSamplesFollowTheLargestCoc) {
  Renderer renderer(
      graphRequest("accumulation.json", "builtin:cubes", {64, 64}, {"accumulation.progress=false"}),
      gl());
  renderer.render();
  double maxCoc = 0, samples = 0;
  for (const auto& rep : renderer.executor().reports()) {
    if (rep.key == "max_coc_px") maxCoc = rep.value;
    if (rep.key == "samples") samples = rep.value;
  }
  EXPECT_GT(maxCoc, 1.0);
  EXPECT_EQ(samples, samplesForCoc(maxCoc, 1024));
  EXPECT_EQ(samplesForCoc(8.0 * 2, 1024), 51);  // the seed: 8 px radius, ~200 px², ~50 passes
  EXPECT_EQ(samplesForCoc(1000.0, 300), 300);   // capped
}

TEST(AccumulationPass, ThePlaneAtTheFocusDistanceStaysSharp) {
  // A textured wall exactly at the focus distance, f/1: every lens sample sees it at the same
  // pixels, so the accumulation equals the pinhole render.
  PassHarness acc("accumulation", {{"samples", 64}, {"jitter", false}, {"progress", false}},
                  {64, 64}, makeBuiltinScene("plant"));
  PassHarness pin("forward", nlohmann::json::object(), {64, 64}, makeBuiltinScene("plant"));
  // The plant's checker wall is the plane z = −6; from z = −2 it fills the frame, the stems
  // behind the camera and the floor and pot below it.
  Camera c = originCamera(50, 1, 4);
  c.position = {0, 1.5, -2};
  c.target = {0, 1.5, -6};
  acc.camera() = pin.camera() = c;
  acc.run();
  pin.run();
  const ImageF a = acc.texture("color"), b = pin.texture("color");
  EXPECT_LT(maxAbsDifference(a, b, 3), 2e-3);
}

TEST(AccumulationPass, APointSpreadsToThePredictedCoc) {
  // A 1 px bright square at 2 m, focus at 5 m, 100 mm f/0.5 on 128 px: the lens predicts
  // A·f/Zf · |z − Zf|/z · W/S = 0.2·0.1/5 · 1.5 · 128/0.036 = 21.33 px.
  const Camera camera = originCamera(100, 0.5, 5);
  const double predicted = Lens::of(camera, 128).cocPixels(2.0);
  ASSERT_NEAR(predicted, 21.333, 1e-3);
  Scene point = quadScene({{{-0.0028f, -0.0028f}, {0.0028f, 0.0028f}, -2.0f, {1, 1, 1}}});
  PassHarness acc("accumulation", {{"samples", 1024}, {"jitter", false}, {"progress", false}},
                  {128, 128}, point);
  acc.camera() = camera;
  acc.run();
  const ImageF image = acc.texture("color");
  // A uniform disk of diameter D has Var(x) = D²/16.
  double sum = 0, mx = 0, my = 0;
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) {
      const double v = image.at(x, y)[0];
      sum += v;
      mx += v * (x + 0.5);
      my += v * (y + 0.5);
    }
  mx /= sum;
  my /= sum;
  double vx = 0;
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) vx += image.at(x, y)[0] * (x + 0.5 - mx) * (x + 0.5 - mx);
  vx /= sum;
  const double measured = 4.0 * std::sqrt(vx);
  EXPECT_NEAR(measured, predicted, 1.0);
  EXPECT_NEAR(mx, 64.0, 0.5);  // on the axis
  EXPECT_NEAR(my, 64.0, 0.5);
}

TEST(AccumulationPass, ProgressiveRunsReachTheCompleteResult) {
  // 24 samples, 5 a run: 5 runs, the last adding 4, then the same mean as one complete run.
  const RenderRequest r =
      inspectableRequest("accumulation.json", "builtin:cubes", {48, 48},
                         {"accumulation.samples=24", "accumulation.progressive_samples=5",
                          "accumulation.progress=false"});
  Renderer progressive(r, gl());
  progressive.render(false, RunKind::ProgressiveStart);
  EXPECT_EQ(progressive.executor().refinement().done, 5);
  EXPECT_EQ(progressive.executor().refinement().total, 24);
  const ImageF afterOne = progressive.output();
  int runs = 1;
  while (progressive.executor().refinement().unfinished()) {
    progressive.render(false, RunKind::ProgressiveContinue);
    ++runs;
  }
  EXPECT_EQ(runs, 5);
  EXPECT_EQ(progressive.executor().refinement().done, 24);

  Renderer complete(r, gl());
  complete.render();
  const ImageF a = progressive.output(), b = complete.output();
  EXPECT_LT(maxAbsDifference(a, b), 1e-6);
  // The first run is already a mean of its 5 samples: no darker, no brighter on the whole.
  double meanFirst = 0, meanAll = 0;
  for (size_t i = 0; i < a.rgba.size(); i += 4) {
    meanFirst += afterOne.rgba[i];
    meanAll += a.rgba[i];
  }
  EXPECT_NEAR(meanFirst / meanAll, 1.0, 0.05);
  EXPECT_GT(compareImages(afterOne, b).mae, 1e-4);  // and it is not yet the result

  // A new start begins again.
  progressive.render(false, RunKind::ProgressiveStart);
  EXPECT_EQ(progressive.executor().refinement().done, 5);
}

TEST(AccumulationPass, ContinuingRunsOnlyWhatDependsOnTheRefinement) {
  // accumulation → exposure (the sample plugin) and a forward pass apart: continuing reruns
  // the first two only.
  const std::string graph = binaryDir() + "/plugins/progressive.json";
  std::ofstream(graph) << R"({"name": "progressive", "plugins": ["exposure_plugin.so"],
    "passes": [
      {"name": "acc", "type": "accumulation", "params": {"samples": 8, "progressive_samples": 2,
                                                         "progress": false}},
      {"name": "brighter", "type": "exposure", "params": {"stops": 1}},
      {"name": "apart", "type": "forward"}],
    "connections": [{"from": "acc.color", "to": "brighter.color"}],
    "outputs": ["brighter.color_out", "apart.color"]})";
  RenderRequest r{
      .graphPath = graph, .scene = "builtin:cubes", .size = {32, 32}, .keepIntermediates = true};
  Renderer renderer(r, gl());
  auto ran = [&] {
    std::vector<std::string> names;
    for (const auto& t : renderer.executor().timings()) names.push_back(t.pass);
    return names;
  };
  renderer.render(true, RunKind::ProgressiveStart);
  EXPECT_EQ(ran(), (std::vector<std::string>{"acc", "brighter", "apart"}));
  renderer.render(true, RunKind::ProgressiveContinue);
  EXPECT_EQ(ran(), (std::vector<std::string>{"acc", "brighter"}));

  RenderRequest reusing = r;
  reusing.keepIntermediates = false;
  Renderer aliased(reusing, gl());
  aliased.render(false, RunKind::ProgressiveStart);
  EXPECT_THROW(aliased.render(false, RunKind::ProgressiveContinue), std::logic_error);
}

// The image of a 1-px square through a lens with jittered pixels, worked out apart from any
// sample design: E over the aperture (a disc, or the hexagon with vertices up and down, of
// diameter `cocPx`) of the area the shifted square shares with each pixel.
ImageF apertureConvolvedWithPixel(glm::ivec2 size, glm::dvec2 centre, double cocPx, int blades) {
  ImageF expected{size.x, size.y, std::vector<float>(size_t(size.x) * size.y * 4, 0.0f)};
  std::vector<double> sum(size_t(size.x) * size.y, 0.0);
  const double r = cocPx / 2.0;
  const int steps = 301;
  auto inside = [&](glm::dvec2 d) {
    if (blades == 0) return glm::length(d) <= r;
    // Regular hexagon inscribed in radius r, vertices at ±90°: flat sides at x = ±r·cos 30°.
    for (int k = 0; k < 6; ++k) {
      const double a = M_PI / 6.0 + k * M_PI / 3.0 + M_PI / 6.0;  // edge normals
      if (d.x * std::cos(a) + d.y * std::sin(a) > r * std::cos(M_PI / 6.0)) return false;
    }
    return true;
  };
  double count = 0;
  for (int i = 0; i < steps; ++i)
    for (int j = 0; j < steps; ++j) {
      const glm::dvec2 d(-r + 2.0 * r * (i + 0.5) / steps, -r + 2.0 * r * (j + 0.5) / steps);
      if (!inside(d)) continue;
      ++count;
      const glm::dvec2 lo = centre + d - 0.5, hi = centre + d + 0.5;
      for (int y = int(std::floor(lo.y)); y <= int(std::floor(hi.y)); ++y)
        for (int x = int(std::floor(lo.x)); x <= int(std::floor(hi.x)); ++x) {
          if (x < 0 || y < 0 || x >= size.x || y >= size.y) continue;
          const double w = std::min(hi.x, x + 1.0) - std::max(lo.x, double(x));
          const double h = std::min(hi.y, y + 1.0) - std::max(lo.y, double(y));
          if (w > 0 && h > 0) sum[size_t(y) * size.x + x] += w * h;
        }
    }
  for (size_t i = 0; i < sum.size(); ++i) expected.rgba[i * 4] = float(sum[i] / count);
  return expected;
}

TEST(AccumulationPass, APointIsTheApertureConvolvedWithThePixelBox) {
  // 50 mm f/0.25 focused at 2 m, 32 px: a point at 1 m has a CoC of
  // A·f/Zf·W/S·|z − Zf|/z = 0.2·0.05/2 · 32/0.036 · 1 = 4.44 px. A square 1 px wide there
  // (z·S/(f·W) = 0.0225 m) sits on the axis, its centre on the image centre (16, 16).
  const Camera camera = originCamera(50, 0.25, 2);
  const double coc = Lens::of(camera, 32).cocPixels(1.0);
  ASSERT_NEAR(coc, 4.4444, 1e-3);
  const Scene square =
      quadScene({{{-0.01125f, -0.01125f}, {0.01125f, 0.01125f}, -1.0f, {1, 1, 1}}});
  for (int blades : {0, 6}) {
    Camera c = camera;
    c.apertureBlades = blades;
    PassHarness acc("accumulation", {{"samples", 4096}, {"progress", false}}, {32, 32}, square);
    acc.camera() = c;
    acc.run();
    const ImageF got = acc.texture("color");
    const ImageF expected = apertureConvolvedWithPixel({32, 32}, {16.0, 16.0}, coc, blades);
    double worst = 0, total = 0, energy = 0;
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x) {
        const double e = std::abs(got.at(x, y)[0] - expected.at(x, y)[0]);
        worst = std::max(worst, e);
        total += e;
        energy += got.at(x, y)[0];
      }
    // The peak is about 1/(π·2.22²) = 0.065 a pixel; a sample design whose jitter follows its
    // lens position misses it by several times these bounds.
    EXPECT_LT(worst, 0.004) << "blades " << blades;
    EXPECT_LT(total, 0.04) << "blades " << blades;
    EXPECT_NEAR(energy, 1.0, 0.01) << "blades " << blades;
  }
}

TEST(AccumulationPass, ATextureIsBoxFilteredOverThePixelNotOverItsMipLevelToo) {
  // A quad filling the 32 px view 2 m away (50 mm: ±0.72 m), its texture 64 texels across in
  // stripes of 2 white, 2 black: 2 texels a pixel, stripes aligned with pixels. The pixel box
  // over the bilinear texture gives (0.375 + 1 + 0.375) / 2 = 0.875 on a white column (and
  // 0.125 on a black one); looking each jittered sample up at the whole pixel's mip level (1)
  // would blur that once more, to 0.75; filtering the sRGB-encoded texels and decoding after
  // (not light, but its encoding, averaged) gives 0.78 and 0.03.
  Scene scene = quadScene({{{-0.72f, -0.72f}, {0.72f, 0.72f}, -2.0f, {1, 1, 1}}});
  ImageRGBA8 stripes{64, 64, std::vector<uint8_t>(64 * 64 * 4, 255)};
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      if (x % 4 >= 2)
        for (int c = 0; c < 3; ++c) stripes.pixels[(size_t(y) * 64 + x) * 4 + c] = 0;
  scene.images.push_back(stripes);
  scene.materials[0].baseColorTexture.image = 0;
  const float uv[4][2] = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};  // rows top-down in the image
  for (int i = 0; i < 4; ++i) scene.vertices[i].uv = {uv[i][0], uv[i][1]};
  PassHarness acc("accumulation", {{"samples", 256}, {"progress", false}}, {32, 32}, scene);
  acc.camera() = originCamera(50, 1e6, 2);
  acc.run();
  const ImageF got = acc.texture("color");
  for (int x = 2; x < 30; ++x)
    EXPECT_NEAR(got.at(x, 16)[0], x % 2 == 0 ? 0.875f : 0.125f, 0.02f) << "x " << x;
}

TEST(ApertureSamples, LensAndJitterAreUncorrelatedAndEachCentred) {
  for (int blades : {0, 6}) {
    const auto s = apertureSamples(1024, blades, 0.0);
    glm::dvec2 lens(0.0), jitter(0.0);
    double cross = 0;
    for (const auto& p : s) {
      lens += p.lens / double(s.size());
      jitter += p.jitter / double(s.size());
      cross += (p.lens.x * p.jitter.x + p.lens.y * p.jitter.y) / double(s.size());
    }
    EXPECT_LT(glm::length(lens), 2e-3) << blades;
    EXPECT_LT(glm::length(jitter), 2e-3) << blades;
    EXPECT_LT(std::abs(cross), 2e-3) << blades;
  }
  // Another seed, another set of the same spread.
  const auto a = apertureSamples(64, 0, 0.0, 0), b = apertureSamples(64, 0, 0.0, 1);
  EXPECT_NE(a[0].lens, b[0].lens);
}

TEST(ApertureSamples, StayInsideTheApertureAndCentred) {
  for (int blades : {0, 6}) {
    const auto s = apertureSamples(512, blades, 0.0);
    glm::dvec2 mean(0.0);
    for (const auto& p : s) {
      EXPECT_LE(glm::length(p.lens), 1.0 + 1e-12);
      if (blades == 6) {
        EXPECT_LE(std::abs(p.lens.x), std::cos(M_PI / 6) + 1e-12);  // flat sides
      }
      EXPECT_LT(std::abs(p.jitter.x), 0.5 + 1e-12);
      mean += p.lens / double(s.size());
    }
    EXPECT_LT(glm::length(mean), 0.02) << blades;
  }
}

}  // namespace
}  // namespace dof::test
