// The DOF graphs end to end: PPLL against single-layer scatter on the partial-occlusion scene,
// PPLL and gather against the accumulation reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>

#include "gl_environment.h"
#include "graph/renderer.h"
#include "image/metrics.h"
#include "render_helpers.h"

namespace dof::test {
namespace {

RenderRequest plant(const std::string& graph, std::vector<std::string> overrides = {}) {
  return inspectableRequest(graph, "builtin:plant", {256, 256}, std::move(overrides));
}

TEST(DofGraphs, PpllDiffersFromSingleLayerWhereForegroundTurnsSeeThrough) {
  // The PPLL graph's in-focus pixels single-sampled, as the single-layer graph's are: the two
  // differ only where partial occlusion does.
  Renderer ppll(plant("ppll_dof.json", {"pinhole.samples=1", "pinhole.supersample=1"}), gl());
  Renderer single(plant("scatter_single_layer.json"), gl());
  ppll.render();
  single.render();
  const ImageF a = ppll.output(), b = single.output();
  const ImageF phi =
      readTexture(ppll.executor().resource(ppll.graph().resourceOf({"occlusion", "occlusion"})));

  // Where partial occlusion matters: within the foreground's CoC (10 px) of a pixel whose
  // Phi < 1, i.e. behind and around the blurred stems' edges.
  const int w = a.width, h = a.height, reach = 6;
  std::vector<bool> near(size_t(w) * h, false);
  int seeThrough = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (phi.at(x, y)[0] < 1.0f) {
        ++seeThrough;
        for (int dy = -reach; dy <= reach; ++dy)
          for (int dx = -reach; dx <= reach; ++dx) {
            const int u = x + dx, v = y + dy;
            if (u >= 0 && v >= 0 && u < w && v < h) near[size_t(v) * w + u] = true;
          }
      }
  ASSERT_GT(seeThrough, 500) << "the stems should be blurred enough to turn see-through";
  double inside = 0, outside = 0;
  int nInside = 0, nOutside = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double d = 0;
      for (int c = 0; c < 3; ++c) {
        ASSERT_TRUE(std::isfinite(a.at(x, y)[c]));
        d += std::abs(a.at(x, y)[c] - b.at(x, y)[c]) / 3.0;
      }
      (near[size_t(y) * w + x] ? inside : outside) += d;
      ++(near[size_t(y) * w + x] ? nInside : nOutside);
    }
  inside /= nInside;
  outside /= nOutside;
  std::cout << "mean |PPLL - single layer|: " << inside << " near see-through edges (" << nInside
            << " px), " << outside << " elsewhere (" << nOutside << " px)\n";
  EXPECT_GT(inside, 0.01) << "PPLL reveals the hidden wall; single-layer cannot";
  EXPECT_LT(outside, 0.001) << "elsewhere the two methods agree";
  EXPECT_GT(inside, 50.0 * outside);
}

TEST(DofGraphs, PpllNodePoolIsSizedFromTheScene) {
  Renderer ppll(plant("ppll_dof.json"), gl());
  ppll.render();
  double needed = -1, pool = -1, listed = -1, inPlace = -1;
  for (const auto& r : ppll.executor().reports()) {
    if (r.key == "nodes_needed") needed = r.value;
    if (r.key == "pool_bytes") pool = r.value;
    if (r.key == "pixels_listed") listed = r.value;
    if (r.key == "pixels_resolved_in_place") inPlace = r.value;
  }
  // In-focus pixels take no node; the others one at least, and a few more where the stems are
  // see-through: far under a worst-case pool of 16 a pixel.
  EXPECT_GT(inPlace, 0.0);
  // Every pixel rendered, the overscan's too.
  EXPECT_EQ(listed + inPlace, double(ppll.graph().size.x) * ppll.graph().size.y);
  EXPECT_GT(ppll.graph().size.x, 256);
  EXPECT_GT(needed, listed);
  EXPECT_LT(needed, listed * 4.0);
  EXPECT_EQ(pool, needed * 16.0);
}

TEST(DofGraphs, TheMemoryEstimateHoldsWhatTheFrameMakes) {
  // Before the frame: what is planned, and the declared estimate a pixel of what passes size as
  // they run (the node pool, the splat list, the pyramid's cells). The plant's lists are deeper
  // than the cubes', its CoC wider (the pyramid at work): neither passes the estimate, nor is
  // it more than a quarter over.
  for (const char* f_number : {"1", "0.25"}) {
    Renderer ppll(graphRequest("ppll_dof.json", "builtin:plant", {256, 256},
                               {std::string("camera.f_number=") + f_number}),
                  gl());
    const MemoryEstimate estimate = ppll.executor().estimate();
    EXPECT_GT(estimate.runSizedBytes, 0u);
    ppll.render();
    const size_t made = ppll.executor().memory().allocatedBytes;
    EXPECT_GE(estimate.total(), made) << "f/" << f_number;
    EXPECT_LE(double(estimate.total()), 1.25 * double(made)) << "f/" << f_number;
  }
}

TEST(DofGraphs, TheDefaultGraphAtFullHdHoldsTheBudget) {
  // Memory is deterministic: builtin:cubes at f/1, 1920x1080, made 247.36 MiB on the first frame
  // on 2026-12-22 (243.04 before the pixels' CoC in half floats, read by the in-focus spread and
  // the sky's fill; 517.05 the day before's morning, 1030 before the pinhole's tiles) and 256.45
  // on the next, whose node pool has a quarter's headroom over the first's need. Issue 33's
  // budget is 300; both frames are held at today's figures so that they cannot grow unseen.
  Renderer ppll(graphRequest("ppll_dof.json", "builtin:cubes", {1920, 1080}, {"camera.f_number=1"}),
                gl());
  ppll.render();
  const double first = double(ppll.executor().memory().allocatedBytes) / 1048576.0;
  ppll.render();
  const double next = double(ppll.executor().memory().allocatedBytes) / 1048576.0;
  EXPECT_LE(first, 248.0);
  EXPECT_LE(next, 257.0);
  EXPECT_GT(next, first) << "the node pool's headroom";
  EXPECT_GT(first, 100.0) << "a frame of 2 million pixels holds more than that";
}

TEST(DofGraphs, ATextureSeenThroughAViewOfAnotherFormatsObjectKeepsItsValues) {
  // The default graph's part index (r32ui) takes the occlusion map's memory (r32f, dead once the
  // lists are built) through a texture view. builtin:rows at f/1.4 parts edge pixels, so the
  // index is written and read; the frame is the one every resource's own memory gives.
  const auto request =
      graphRequest("ppll_dof.json", "builtin:rows", {128, 128}, {"camera.f_number=1.4"});
  Renderer shared(request, gl());
  const CompiledGraph& g = shared.graph();
  EXPECT_EQ(g.resources[g.resourceOf({"pinhole", "part_index"})].physical,
            g.resources[g.resourceOf({"occlusion", "occlusion"})].physical);
  shared.render();
  RenderRequest apart = request;
  apart.keepIntermediates = true;
  Renderer own(apart, gl());
  own.render();
  const ImageF a = shared.output(), b = own.output();
  // Half-float sums under another order of addition (docs/splat_precision.md).
  EXPECT_LT(maxAbsDifference(a, b, 3), 2e-3);
  double parted = 0;
  for (const auto& r : shared.executor().reports())
    if (r.pass == "sort" && r.key == "pixels_parted") parted = r.value;
  EXPECT_GT(parted, 100.0) << "the index in use";
}

TEST(DofGraphs, TheDefaultGraphsHalfFloatsLoseNothingAReferenceSees) {
  // The default graph keeps the far and in-focus sums, the pyramid's far sums, the in-focus
  // image and the output in rgba16f, the near field's sums in rgba32f. Against every one of them
  // in rgba32f, at 128² on frames that sum the most, every pyramid atlas drawn (CoC to 37 px,
  // 4 levels): cubes at f/0.1 71.95 dB, the foreground (a near field over a far one) at f/0.25
  // 80.84, glass (translucent layers) at f/0.5 65.84 (llvmpipe, 2026-12-22). A colour that
  // leaves half floats' range, or an image bound in a format other than its own, falls far under.
  const std::vector<std::string> allFull = {"sort.sharp_format=rgba32f", "splat.format=rgba32f",
                                            "splat.focus_format=rgba32f",
                                            "normalize.format=rgba32f"};
  for (const auto& [scene, f_number] : std::vector<std::pair<std::string, std::string>>{
           {"builtin:cubes", "0.1"}, {"builtin:foreground", "0.25"}, {"builtin:glass", "0.5"}}) {
    std::vector<std::string> set = {"camera.f_number=" + f_number};
    const ImageF half = renderOnce(graphRequest("ppll_dof.json", scene, {128, 128}, set), gl());
    set.insert(set.end(), allFull.begin(), allFull.end());
    const ImageF full = renderOnce(graphRequest("ppll_dof.json", scene, {128, 128}, set), gl());
    const ImageMetrics m = compareImages(full, half);
    EXPECT_GT(m.psnr, 60.0) << scene;
    EXPECT_LT(m.psnr, 150.0) << scene << ": the formats did not change the frame";
  }
}

TEST(DofGraphs, AStatisticIsTheRunsThatReportedIt) {
  // ppll_sort counts the pixels the pinhole parted where it walks lists; on a frame with
  // nothing blurred it walks none and reports no count. The count must not outlive its frame.
  Renderer ppll(graphRequest("ppll_dof.json", "builtin:rows", {128, 128}, {"camera.f_number=1.4"}),
                gl());
  auto parted = [&]() -> std::optional<double> {
    for (const auto& r : ppll.executor().reports())
      if (r.pass == "sort" && r.key == "pixels_parted") return r.value;
    return std::nullopt;
  };
  ppll.render();
  ASSERT_TRUE(parted().has_value());
  EXPECT_GT(*parted(), 100.0);
  Camera sharp = ppll.camera();
  sharp.fNumber = 1e6;
  ppll.setCamera(sharp);
  ppll.render();
  EXPECT_FALSE(parted().has_value());
}

TEST(DofGraphs, WhatAPassSaysOfItsOutputsAlphaIsItsRunsOnly) {
  // Nothing blurred (f/16): forward drew every pixel opaque, ppll_sort took that render whole,
  // and splat, with nothing to draw, started the in-focus layer from it and cleared the rest;
  // each says so, and normalize copies the in-focus layer unread. A frame that blurs says none
  // of it, and renders as a renderer that never ran at f/16 does (at one overscan: the
  // automatic one is the first frame's lens').
  const auto request = [](const char* fNumber) {
    return inspectableRequest("ppll_dof.json", "builtin:cubes", {128, 128},
                              {std::string("camera.f_number=") + fNumber, "camera.overscan_px=6"});
  };
  Renderer ppll(request("16"), gl());
  auto said = [&](const char* pass, const char* slot) {
    return ppll.executor().resource(ppll.graph().resourceOf({pass, slot})).uniformAlpha;
  };
  ppll.render();
  EXPECT_EQ(said("pinhole", "color"), 1.0f);
  EXPECT_EQ(said("sort", "sharp"), 1.0f);
  EXPECT_EQ(said("splat", "focus_accum"), 1.0f);
  EXPECT_EQ(said("splat", "accum"), 0.0f);
  EXPECT_EQ(said("splat", "near_accum"), 0.0f);
  Camera blurred = ppll.camera();
  blurred.fNumber = 1.4;
  ppll.setCamera(blurred);
  ppll.render();
  for (const auto& [pass, slot] : {std::pair{"sort", "sharp"}, std::pair{"splat", "focus_accum"},
                                   std::pair{"splat", "accum"}, std::pair{"splat", "near_accum"}})
    EXPECT_FALSE(said(pass, slot).has_value()) << pass << "." << slot;
  EXPECT_GT(compareImages(ppll.output(), renderOnce(request("1.4"), gl())).psnr, 60.0);
}

TEST(DofGraphs, TheBackgroundsAmbientLightsEveryGraphAlike) {
  // background.ambient is the scene's light: the pinhole render, the lists (their colours alone
  // with nearest_color node, at f/1 where most pixels are blurred) and the reference all take
  // it. Each frame's mean rises by the same amount from ambient 0 to 0.5, within 5 %.
  auto meanOf = [](const std::string& graph, double ambient, std::vector<std::string> set) {
    set.push_back("background.ambient=" + std::to_string(ambient));
    set.push_back("camera.f_number=1");
    const ImageF image = renderOnce(graphRequest(graph, "builtin:cubes", {64, 64}, set));
    double sum = 0;
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x)
        for (int c = 0; c < 3; ++c) sum += image.at(x, y)[c];
    return sum / (3.0 * image.width * image.height);
  };
  auto rise = [&](const std::string& graph, std::vector<std::string> set = {}) {
    return meanOf(graph, 0.5, set) - meanOf(graph, 0.0, set);
  };
  const double pinhole = rise("pinhole.json");
  EXPECT_GT(pinhole, 0.05);
  EXPECT_NEAR(rise("ppll_dof.json", {"sort.nearest_color=node"}), pinhole, 0.05 * pinhole);
  EXPECT_NEAR(rise("accumulation.json", {"accumulation.samples=16", "accumulation.progress=false"}),
              pinhole, 0.05 * pinhole);
}

// ppll_dof against the anti-aliased accumulation reference (N = 256, sub-pixel jitter) at
// 192², each graph with its margin past the frame; the floors sit about 1 dB under what it
// measures (cubes 35.57, plant 36.16, glass 39.21 dB, its panes through tint nodes; 34.37, 36.14
// and 38.76 before the in-focus parts' spread, the sky's fill and the parts as receivers).
struct Floor {
  const char* scene;
  double floorDb;
};

class PpllAgainstReference : public ::testing::TestWithParam<Floor> {};

ImageF renderAt(const std::string& graph, const std::string& scene,
                std::vector<std::string> overrides = {}) {
  return renderOnce(graphRequest(graph, scene, {192, 192}, std::move(overrides)));
}

TEST_P(PpllAgainstReference, StaysAboveItsPsnrFloor) {
  const std::string scene = std::string("builtin:") + GetParam().scene;
  const ImageF reference = renderAt("accumulation.json", scene,
                                    {"accumulation.samples=256", "accumulation.progress=false"});
  const double ppll = compareImages(renderAt("ppll_dof.json", scene), reference).psnr;
  const double pinhole = compareImages(renderAt("pinhole.json", scene), reference).psnr;
  const double single = compareImages(renderAt("scatter_single_layer.json", scene), reference).psnr;
  std::cout << scene << ": ppll " << ppll << " dB, single layer " << single << " dB, pinhole "
            << pinhole << " dB\n";
  EXPECT_GT(ppll, GetParam().floorDb);
  EXPECT_GT(ppll, pinhole + 3.0);
  EXPECT_GE(ppll, single - 0.01);
}

INSTANTIATE_TEST_SUITE_P(BuiltinScenes, PpllAgainstReference,
                         ::testing::Values(Floor{"cubes", 34.6}, Floor{"plant", 35.2},
                                           Floor{"glass", 38.2}),
                         [](const auto& test) { return std::string(test.param.scene); });

TEST(DofGraphs, PpllBeatsSingleLayerWherePartialOcclusionMatters) {
  const ImageF reference = renderAt("accumulation.json", "builtin:plant",
                                    {"accumulation.samples=256", "accumulation.progress=false"});
  const double ppll = compareImages(renderAt("ppll_dof.json", "builtin:plant"), reference).psnr;
  const double single =
      compareImages(renderAt("scatter_single_layer.json", "builtin:plant"), reference).psnr;
  EXPECT_GT(ppll, single + 5.0);  // measured 36.16 against 28.90 dB (anti-aliased reference)
}

// gather_dof, sayg_dof and layered_dof against the same reference; floors about 1 dB under
// what each measures at 192² with its margin past the frame (gather: cubes 30.3, plant 33.5,
// fence 29.6, foreground 31.7 dB; sayg: 26.5, 32.3, 29.3, 31.7; layered: 30.2, 32.8, 28.9, 32.0;
// glass 35.4, 35.5, 35.1: the panes' light over the opaque depth behind them). Everything in front
// of the focus (foreground) is where the near field's own coverage matters most, the fence where
// what the bars hide has to be guessed.
struct GatherFloors {
  const char* scene;
  double gatherDb;
  double saygDb;
  double layeredDb;
};

class GatherMethodsAgainstReference : public ::testing::TestWithParam<GatherFloors> {};

TEST_P(GatherMethodsAgainstReference, StaysAboveItsPsnrFloor) {
  const std::string scene = std::string("builtin:") + GetParam().scene;
  const ImageF reference = renderAt("accumulation.json", scene,
                                    {"accumulation.samples=256", "accumulation.progress=false"});
  const double gather = compareImages(renderAt("gather_dof.json", scene), reference).psnr;
  const double sayg = compareImages(renderAt("sayg_dof.json", scene), reference).psnr;
  const double layered = compareImages(renderAt("layered_dof.json", scene), reference).psnr;
  // Against the pinhole at one sample a pixel, as this floor has always been read. At the
  // graphs' own 16 samples the pinhole scores 27.5 dB on cubes, over sayg's 26.5: there sayg
  // is behind no blur at all (docs/gather_methods.md).
  const double pinhole =
      compareImages(renderAt("pinhole.json", scene, {"forward.samples=1", "forward.supersample=1"}),
                    reference)
          .psnr;
  std::cout << scene << ": gather " << gather << " dB, sayg " << sayg << " dB, layered " << layered
            << " dB, pinhole " << pinhole << " dB\n";
  EXPECT_GT(gather, GetParam().gatherDb);
  EXPECT_GT(sayg, GetParam().saygDb);
  EXPECT_GT(layered, GetParam().layeredDb);
  EXPECT_GT(std::min({gather, sayg, layered}), pinhole + 5.0);
}

INSTANTIATE_TEST_SUITE_P(BuiltinScenes, GatherMethodsAgainstReference,
                         ::testing::Values(GatherFloors{"cubes", 29.3, 25.5, 29.2},
                                           GatherFloors{"plant", 32.5, 31.3, 31.8},
                                           GatherFloors{"fence", 28.6, 28.3, 27.9},
                                           GatherFloors{"foreground", 30.7, 30.7, 31.0},
                                           GatherFloors{"glass", 34.4, 34.5, 34.1}),
                         [](const auto& test) { return std::string(test.param.scene); });

}  // namespace
}  // namespace dof::test
