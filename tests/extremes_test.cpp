// Numerical stability at the extremes, for every DOF graph: no blur, focus at the lens, huge
// blur, a sky at infinity, more layers than memory, odd sizes, degenerate scenes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "gl_environment.h"
#include "graph/renderer.h"
#include "image/image_io.h"
#include "image/metrics.h"
#include "input_error.h"
#include "lens/lens_uniforms.h"
#include "pass_harness.h"
#include "render_helpers.h"
#include "test_paths.h"
#include "test_scenes.h"

namespace dof::test {
namespace {

// Every DOF graph in graphs/ (all but the pinhole), found by listing the folder so that a new
// one is covered without editing this file, each with what it needs to be quick here: an
// accumulation pass' 8 samples without jitter, a forward pass' one sample a pixel (the
// accumulation buffer's jitter and the pinhole's multisamples are anti-aliasing, not depth of
// field: off where pixels are compared).
struct DofGraph {
  std::string file;
  std::vector<std::string> overrides;
  int supersample = 1;  // its passes' largest scale: the pinhole it converges to is as fine
};
const std::vector<DofGraph>& dofGraphs() {
  static const std::vector<DofGraph> graphs = [] {
    std::vector<DofGraph> found;
    for (const auto& entry : std::filesystem::directory_iterator(sourceDir() + "/graphs")) {
      const std::string name = entry.path().filename().string();
      // The schemas beside the graphs (graph.schema.json, shot.schema.json) are no graphs.
      if (entry.path().extension() != ".json" || name.ends_with(".schema.json") ||
          name == "pinhole.json")
        continue;
      std::ifstream in(entry.path());
      const nlohmann::json graph = nlohmann::json::parse(in);
      DofGraph g{name, {}};
      for (const auto& pass : graph["passes"]) {
        const std::string pass_name = pass["name"], type = pass["type"];
        g.supersample = std::max(g.supersample, int(pass.value("scale", 1.0)));
        if (type == "accumulation")
          g.overrides.insert(g.overrides.end(),
                             {pass_name + ".samples=8", pass_name + ".jitter=false",
                              pass_name + ".progress=false"});
        if (type == "forward")
          g.overrides.insert(g.overrides.end(),
                             {pass_name + ".samples=1", pass_name + ".supersample=1"});
      }
      found.push_back(std::move(g));
    }
    std::sort(found.begin(), found.end(),
              [](const DofGraph& a, const DofGraph& b) { return a.file < b.file; });
    return found;
  }();
  return graphs;
}

TEST(Extremes, EveryGraphInTheFolderIsADofGraphHere) {
  // The list above is the folder's: the seven DOF graphs shipped today, the pinhole aside.
  std::vector<std::string> names;
  for (const auto& g : dofGraphs()) names.push_back(g.file);
  EXPECT_EQ(names, (std::vector<std::string>{
                       "accumulation.json", "gather_dof.json", "layered_dof.json", "ppll_dof.json",
                       "ppll_dof_ss2.json", "sayg_dof.json", "scatter_single_layer.json"}));
}

std::vector<std::string> with(const DofGraph& g, std::vector<std::string> more) {
  std::vector<std::string> all = g.overrides;
  all.insert(all.end(), more.begin(), more.end());
  return all;
}

bool isFloatFormat(Format f) {
  return f != Format::R32UI && f != Format::Any;
}

// Every pixel of every float texture the graph made is finite, passes' internal ones included
// (those a frame did not need were never made).
void expectAllFinite(Renderer& renderer, const std::string& what) {
  const CompiledGraph& g = renderer.graph();
  for (size_t i = 0; i < g.resources.size(); ++i) {
    if (!renderer.executor().created(int(i))) continue;
    Resource& r = renderer.executor().resource(int(i));
    if (r.kind != ResourceKind::Texture2D || !isFloatFormat(r.format)) continue;
    const ImageF image = readTexture(r);
    size_t bad = 0;
    for (float v : image.rgba) bad += !std::isfinite(v);
    EXPECT_EQ(bad, 0u) << what << ": " << g.resources[i].name(g.passes);
  }
}

TEST(Extremes, PinholeLimitReproducesThePinholeRender) {
  // f/1e6: the aperture closes to 0.05 µm. 67×33 is no multiple of the 8×8 work groups: the
  // last row and column must come out as exactly as the rest.
  const glm::ivec2 size(67, 33);
  for (const auto& g : dofGraphs()) {
    // The pinhole at one sample a (supersampled) pixel, as the overrides make the graph's.
    Renderer pinhole(inspectableRequest("pinhole.json", "builtin:cubes", size,
                                        {"forward.samples=1",
                                         "forward.supersample=" + std::to_string(g.supersample)}),
                     gl());
    pinhole.render();
    const ImageF expected = pinhole.output();
    Renderer dof(
        inspectableRequest(g.file, "builtin:cubes", size, with(g, {"camera.f_number=1e6"})), gl());
    dof.render();
    const ImageF got = dof.output();
    EXPECT_LE(compareImages(expected, got).maxError, 1.0 / 255.0) << g.file;
  }
}

TEST(Extremes, TheDefaultGraphConvergesToThePinholeGraphBitForBit) {
  // graphs/pinhole.json is the picture the DOF graphs converge to: anti-aliased as the default
  // graph's pinhole stage is (16 samples a pixel), so at f/1e6 the two are the same, bit for bit.
  const glm::ivec2 size(67, 33);
  const ImageF pinhole = renderOnce(graphRequest("pinhole.json", "builtin:cubes", size, {}));
  const ImageF dof = renderOnce(graphRequest("ppll_dof.json", "builtin:cubes", size,
                                             {"camera.f_number=1e6", "camera.overscan_px=0"}));
  EXPECT_EQ(compareImages(pinhole, dof).maxError, 0.0);
  // And not so at one sample a pixel: its edges differ from the 16 samples' by far more.
  const ImageF oneSample = renderOnce(graphRequest("pinhole.json", "builtin:cubes", size,
                                                   {"forward.samples=1", "forward.supersample=1"}));
  EXPECT_GT(compareImages(oneSample, dof).maxError, 0.2);
}

TEST(Extremes, FocusAtTheLensNearPlaneAndFarAwayStaysFinite) {
  // 50 mm: f = 0.05 m, also the near plane. Just under f no real image forms; the lens math
  // still gives a finite CoC (the thesis' Zf − f is held above f/1000), clamped to max_coc_px.
  for (const char* focus : {"0.05", "0.05005", "0.04995", "1e5"})
    for (const char* model : {"physical", "thesis"})
      for (const auto& g : dofGraphs()) {
        Renderer r(inspectableRequest(
                       g.file, "builtin:cubes", {40, 40},
                       with(g, {std::string("camera.focus_distance_m=") + focus, "camera.near=0.05",
                                std::string("camera.coc_model=") + model})),
                   gl());
        r.render();
        expectAllFinite(r, g.file + " focus " + focus + " " + model);
      }
  Camera c;
  c.focalLengthMm = 50;
  c.focusDistanceM = 0.05;
  c.cocModel = CocModel::Thesis;
  const Lens lens = Lens::of(c, 100);
  EXPECT_DOUBLE_EQ(lens.cocDenominator(), 0.05e-3);  // f/1000, not zero
  EXPECT_TRUE(std::isfinite(lens.cocPixels(1.0)));
  EXPECT_TRUE(std::isfinite(lens.nearLimit()));
}

TEST(Extremes, AJitteredReferenceShadesEveryPixelFinite) {
  // The Fresnel term's cos(v, h) rounds past one now and then, seen from jittered lens
  // positions: pow of the negative 1 − cos was NaN in 3 pixels of this render before it was
  // clamped (at 192², 64 samples; 16 at 512²), and every PSNR against the reference was off.
  Renderer reference(inspectableRequest("accumulation.json", "builtin:fence", {192, 192},
                                        {"accumulation.samples=64", "accumulation.progress=false",
                                         "camera.f_number=1.4"}),
                     gl());
  reference.render();
  expectAllFinite(reference, "accumulation.json on builtin:fence");
}

TEST(Extremes, HugeBlurKeepsTheMeanBrightness) {
  // The plant's checker wall fills the frame 4 m away; focused at 1 m with f/N the wall's CoC
  // is 3.33/N px at 64 px wide (0.0025/N · 0.75 · 64/0.036): 128, 255 and 600 px.
  const std::vector<std::string> camera = {"camera.position=[0,1.5,-2]", "camera.target=[0,1.5,-6]",
                                           "camera.focus_distance_m=1"};
  Renderer pinhole(inspectableRequest("pinhole.json", "builtin:plant", {64, 64}, camera), gl());
  pinhole.render();
  auto mean = [](const ImageF& image) {
    double sum = 0;
    for (size_t i = 0; i < image.rgba.size(); i += 4)
      sum += image.rgba[i] + image.rgba[i + 1] + image.rgba[i + 2];
    return sum / (image.rgba.size() / 4 * 3);
  };
  const double expected = mean(pinhole.output());
  for (const char* n : {"0.026", "0.0131", "0.00556"})
    for (const char* format : {"rgba32f", "auto"})
      for (const char* graph : {"ppll_dof.json", "scatter_single_layer.json"}) {
        std::vector<std::string> o = camera;
        o.push_back(std::string("camera.f_number=") + n);
        o.push_back(std::string("splat.format=") + format);
        Renderer r(inspectableRequest(graph, "builtin:plant", {64, 64}, o), gl());
        r.render();
        expectAllFinite(r, std::string(graph) + " f/" + n);
        EXPECT_NEAR(mean(r.output()) / expected, 1.0, 0.01) << graph << " f/" << n << " " << format;
      }
}

TEST(Extremes, SplatFormatAutoFollowsTheLargestCoc) {
  auto bits = [](const char* fnumber) {
    Renderer r(inspectableRequest("ppll_dof.json", "builtin:cubes", {64, 64},
                                  {"splat.format=auto", std::string("camera.f_number=") + fnumber}),
               gl());
    r.render();
    for (const auto& rep : r.executor().reports())
      if (rep.key == "format_bits") return rep.value;
    return 0.0;
  };
  EXPECT_EQ(bits("8"), 16.0);     // a few pixels of blur: half floats do
  EXPECT_EQ(bits("0.05"), 32.0);  // hundreds of pixels: 32 bits
}

TEST(Extremes, SkyAtInfinityKeepsDepthPrecisionAndItsLimitCoc) {
  // near 1e-3, far 1e5: two walls 1000 and 1001 m away, the nearer (red) over half the
  // frame, the farther (green) behind all of it; an environment at infinity around them.
  const std::string dir = scratchDir("infinity");
  ImageF sky{8, 4, std::vector<float>(8 * 4 * 4, 0.25f)};
  writeImage(dir + "/sky.exr", sky);
  Scene walls = quadScene({{{-1000.0f, -300.0f}, {0.0f, 300.0f}, -1000.0f, {1, 0, 0}},
                           {{-1000.0f, -300.0f}, {1000.0f, 100.0f}, -1001.0f, {0, 1, 0}}});
  Background background{{0, 0, 0}, dir + "/sky.exr"};
  PassHarness depth("depth", nlohmann::json::object(), {64, 64}, walls, background);
  Camera c = originCamera(50, 1, 5);
  c.nearM = 1e-3;
  c.farM = 1e5;
  depth.camera() = c;
  depth.run();
  const ImageF z = depth.texture("linear_depth");
  // Left half: the red wall at 1000 m wins everywhere it covers; right, lower: the green one.
  EXPECT_NEAR(z.at(10, 32)[0], 1000.0f, 0.01f);
  EXPECT_NEAR(z.at(50, 40)[0], 1001.0f, 0.01f);
  EXPECT_FLOAT_EQ(z.at(50, 2)[0], kSkyDepth);  // above the green wall: the sky

  // Through the whole PPLL pipeline the sky splats at the lens' limit for Z → ∞.
  PassHarness build("ppll_build", nlohmann::json::object(), {64, 64}, walls, background);
  build.camera() = c;
  build.share("linear_depth", depth.resource("linear_depth"));
  build.share("depth", depth.resource("depth"));
  build.setTexture("occlusion", ImageF{64, 64, std::vector<float>(64 * 64 * 4, 1.0f)});
  build.run();
  PassHarness pinhole("forward", nlohmann::json::object(), {64, 64}, walls, background);
  pinhole.camera() = c;
  pinhole.run();
  PassHarness sort("ppll_sort", nlohmann::json::object(), {64, 64});
  sort.camera() = c;
  for (const char* slot : {"heads", "nodes", "counter"}) sort.share(slot, build.resource(slot));
  sort.share("pinhole", pinhole.resource("color"));
  sort.run();
  const double limit = Lens::of(c, 64).cocPixelsAtInfinity();  // 0.05·0.05/5·64/0.036 = 0.89 px
  EXPECT_NEAR(limit, 0.888889, 1e-5);
  const ImageF sharp = sort.texture("sharp");  // 0.89 < 1 px: the sky is the pinhole's
  EXPECT_NEAR(sharp.at(50, 2)[0], 0.25f, 1e-3f);
  EXPECT_NEAR(sharp.at(50, 2)[3], 1.0f, 1e-6f);
  EXPECT_EQ(sort.report("pixels_resolved_in_place"), 64.0 * 64.0);  // no list at all
  // Wider open, the sky blurs: its splats carry exactly the limit.
  c.fNumber = 0.25;
  build.camera() = c;
  build.run();
  sort.camera() = c;
  sort.run();
  EXPECT_NEAR(sort.report("max_coc_px"), Lens::of(c, 64).cocPixelsAtInfinity(), 1e-3);
}

TEST(Extremes, PpllOverflowIsCountedAndNeverWrittenPastThePool) {
  // 64 full-frame layers, all see-through (Phi 0): 65 nodes a pixel wanted, 2 allowed.
  std::vector<TestQuad> layers;
  for (int i = 0; i < 64; ++i)
    layers.push_back({{-100.0f, -100.0f},
                      {100.0f, 100.0f},
                      -1.0f - 0.5f * i,
                      {i / 64.0f, 0.5f, 1.0f - i / 64.0f}});
  const Scene scene = quadScene(layers);
  PassHarness depth("depth", nlohmann::json::object(), {32, 32}, scene);
  const Camera camera = originCamera(50, 1, 5);
  depth.camera() = camera;
  depth.run();
  PassHarness build("ppll_build", {{"max_nodes_per_pixel", 2}}, {32, 32}, scene);
  build.camera() = camera;
  build.guardBuffers(4096);
  build.share("linear_depth", depth.resource("linear_depth"));
  build.share("depth", depth.resource("depth"));
  build.setTexture("occlusion", ImageF{32, 32, std::vector<float>(32 * 32 * 4, 0.0f)});
  build.run();
  EXPECT_EQ(build.report("nodes_needed"), 32.0 * 32.0 * 65.0);
  EXPECT_EQ(build.report("nodes_stored"), 32.0 * 32.0 * 2.0);
  EXPECT_EQ(build.report("overflow"), 32.0 * 32.0 * 63.0);
  EXPECT_TRUE(build.guardIntact("nodes"));

  PassHarness sort("ppll_sort", nlohmann::json::object(), {32, 32});
  sort.camera() = camera;
  sort.guardBuffers(4096);
  for (const char* slot : {"heads", "nodes", "counter"}) sort.share(slot, build.resource(slot));
  sort.setTexture("pinhole", ImageF{32, 32, std::vector<float>(32 * 32 * 4, 0.5f)});
  sort.run();
  EXPECT_TRUE(sort.guardIntact("splats"));
  for (float v : sort.texture("sharp").rgba) ASSERT_TRUE(std::isfinite(v));
  // The whole graph on the same kind of scene stays finite too.
  Renderer whole(inspectableRequest("ppll_dof.json", "builtin:cubes", {32, 32},
                                    {"build.max_nodes_per_pixel=0.1"}),
                 gl());
  whole.render();
  expectAllFinite(whole, "ppll_dof with a tiny pool");
}

TEST(Extremes, TinyOddAndHugeSizes) {
  for (glm::ivec2 size : {glm::ivec2(1, 1), glm::ivec2(3, 2)})
    for (const auto& g : dofGraphs()) {
      Renderer r(inspectableRequest(g.file, "builtin:cubes", size, g.overrides), gl());
      r.render();
      expectAllFinite(r, g.file + " " + std::to_string(size.x) + "x" + std::to_string(size.y));
      EXPECT_EQ(r.output().width, size.x);
    }
  RenderRequest big =
      inspectableRequest("ppll_dof.json", "builtin:cubes", {4096, 4096}, {"camera.f_number=1e6"});
  big.keepIntermediates = false;
  Renderer r(big, gl());
  r.render();
  const ImageF image = r.output();
  ASSERT_EQ(image.width, 4096);
  EXPECT_TRUE(std::isfinite(image.at(4095, 4095)[0]));
  EXPECT_EQ(image.at(2048, 10)[0], 0.0f);  // black sky at the top
}

TEST(Extremes, DegenerateScenesGiveAnEmptyPictureOrAClearError) {
  const std::string dir = scratchDir("degenerate");
  // Empty, and everything behind the camera: the background, everywhere.
  for (const auto& g : dofGraphs())
    for (const std::vector<std::string>& view :
         {std::vector<std::string>{},
          std::vector<std::string>{"camera.position=[0,0,-20]", "camera.target=[0,0,-40]"}}) {
      const bool empty = view.empty();
      std::vector<std::string> o = with(g, view);
      o.push_back("background.color=[0.1,0.2,0.3]");
      Renderer r(inspectableRequest(g.file, empty ? "builtin:empty" : "builtin:cubes", {24, 24}, o),
                 gl());
      r.render();
      const ImageF image = r.output();
      for (int y = 0; y < 24; ++y)
        for (int x = 0; x < 24; ++x) {
          // The single-layer graph reads the forward pass' rgba16f: half-float precision.
          ASSERT_NEAR(image.at(x, y)[0], 0.1f, 5e-4f) << g.file;
          ASSERT_NEAR(image.at(x, y)[2], 0.3f, 5e-4f) << g.file;
        }
    }
  // A zero-area triangle is harmless: the good one still draws. A NaN or infinite position is
  // the file's error, named by accessor and vertex (a NaN corner would poison the bounds).
  auto writeTriangles = [&](const std::string& name, const std::vector<float>& positions) {
    std::ofstream(dir + "/" + name + ".bin", std::ios::binary)
        .write(reinterpret_cast<const char*>(positions.data()),
               std::streamsize(positions.size() * 4));
    const std::string bytes = std::to_string(positions.size() * 4);
    std::ofstream(dir + "/" + name + ".gltf")
        << R"({"asset": {"version": "2.0"}, "buffers": [{"uri": ")" << name
        << R"(.bin", "byteLength": )" << bytes
        << R"(}], "bufferViews": [{"buffer": 0, "byteLength": )" << bytes
        << R"(}], "accessors": [{"bufferView": 0, "componentType": 5126, "count": )"
        << positions.size() / 3 << R"(, "type": "VEC3"}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
    "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0})";
    return dir + "/" + name + ".gltf";
  };
  writeTriangles("tri", {-1, -1, -3, 1, -1, -3, 0, 1, -3,  // good
                         0, 0, -2, 0, 0, -2, 0, 0, -2});   // zero area
  const std::string nanFile =
      writeTriangles("nan", {-1, -1, -3, 1, -1, -3, 0, 1, -3, NAN, 0, -2, 1, 0, -2, 0, 1, -2});
  const std::string error = inputErrorOf([&] { loadScene(nanFile); });
  EXPECT_NE(error.find("nan.gltf: accessor 0 (POSITION of mesh 0 primitive 0): vertex 3 is not "
                       "finite"),
            std::string::npos)
      << error;
  const Scene s = loadScene(dir + "/tri.gltf");
  EXPECT_EQ(s.triangleCount(), 2u);  // the good one and the zero-area one
  for (const auto& g : dofGraphs()) {
    Renderer r(inspectableRequest(g.file, dir + "/tri.gltf", {32, 32},
                                  with(g, {"camera.position=[0,0,0]", "camera.target=[0,0,-1]",
                                           "camera.f_number=1e6"})),
               gl());
    r.render();
    expectAllFinite(r, g.file + " with degenerate triangles");
    EXPECT_GT(r.output().at(16, 16)[0], 0.05f) << g.file;  // the good triangle, lit
  }
}

}  // namespace
}  // namespace dof::test
