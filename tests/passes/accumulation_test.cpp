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
