#include "bench.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>

#include "bench_file.h"
#include "bench_report.h"
#include "graph/renderer.h"
#include "image/metrics.h"
#include "reference_cache.h"
#include "scene/shot.h"

namespace dof {
namespace {

RenderRequest requestFor(const BenchFile& b, const BenchScene& s, const BenchConfig& c) {
  RenderRequest r;
  r.graphPath = c.graph;
  r.scene = s.scene;
  r.size = s.size.x > 0 ? s.size : b.size;
  r.overrides = s.overrides;
  r.overrides.insert(r.overrides.end(), c.overrides.begin(), c.overrides.end());
  return r;
}

// A configuration measured against the reference. An accumulation buffer of the reference's
// own sample set would share its first samples with it (the sets are nested: 256 of seed 0 are
// a quarter of its 1024) and score as if it were the reference in part (builtin:rows f/1.4: 52.9
// dB, 51.0 on its own samples): it takes a set of its own, seed 2 (the reference's noise is
// measured against seed 1), where it names none.
RenderRequest configRequest(const BenchFile& b, const BenchScene& s, const BenchConfig& c) {
  RenderRequest r = requestFor(b, s, c);
  const bool seeded = std::any_of(r.overrides.begin(), r.overrides.end(), [](const auto& o) {
    return o.rfind("accumulation.seed=", 0) == 0;
  });
  if (c.method == "accumulation" && !seeded) r.overrides.push_back("accumulation.seed=2");
  return r;
}

class Progress {
 public:
  explicit Progress(int total) : total_(total), tty_(isatty(2)) {}
  void step(const std::string& what) {
    ++done_;
    if (tty_) {
      const int width = 30, filled = done_ * width / total_;
      std::fprintf(stderr, "\rbench [%.*s%*s] %d/%d %-50.50s", filled,
                   "##############################", width - filled, "", done_, total_,
                   what.c_str());
      if (done_ == total_) std::fputs("\n", stderr);
    } else {
      std::fprintf(stderr, "bench %d/%d %s\n", done_, total_, what.c_str());
    }
  }

 private:
  int total_, done_ = 0;
  bool tty_;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty()      ? 0.0
         : v.size() % 2 ? v[v.size() / 2]
                        : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// Frame times, per-pass times and the largest CoC reported, over every frame timed.
struct Timings {
  std::vector<double> frames;
  std::map<std::string, std::vector<double>> passes;
  double largestCoc = -1;

  void timeFrame(Renderer& renderer) {
    glFinish();
    const auto start = std::chrono::steady_clock::now();
    renderer.render(true);
    glFinish();
    frames.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count());
    for (const auto& t : renderer.executor().timings()) passes[t.name()].push_back(t.milliseconds);
    // In output pixels: a pass at scale 2 reports its CoC in supersampled ones.
    const CompiledGraph& graph = renderer.graph();
    for (const auto& report : renderer.executor().reports()) {
      const int pass = graph.findPass(report.pass);
      if (report.key != "max_coc_px" || pass < 0) continue;
      const double scale = double(graph.passes[pass].size.x) / graph.size.x;
      largestCoc = std::max(largestCoc, report.value / scale);
    }
  }
};

BenchResult resultOf(const BenchScene& s, const BenchConfig& c, const Timings& t,
                     Renderer& renderer, glm::ivec2 size) {
  BenchResult r;
  r.size = size;
  r.scene = s.name;
  r.method = c.method;
  r.label = c.label;
  r.medianMs = median(t.frames);
  r.minMs = *std::min_element(t.frames.begin(), t.frames.end());
  r.maxMs = *std::max_element(t.frames.begin(), t.frames.end());
  for (auto& [pass, ms] : t.passes) r.passMs[pass] = median(ms);
  r.memoryBytes = renderer.executor().memory().allocatedBytes;
  r.largestCoc = t.largestCoc;
  return r;
}

// The still scene `s`'s configurations against the reference, in b.rounds rounds: in each,
// every configuration times its share of its frames in turn (each renderer made and warmed up
// first, all held while the rounds last); in one round, one renderer at a time.
std::vector<BenchResult> measureStill(const BenchFile& b, const BenchScene& s,
                                      const ImageF& reference, const GlContext& gl,
                                      const std::function<void(const BenchConfig&)>& done) {
  struct Timed {
    RenderRequest request;
    std::unique_ptr<Renderer> renderer;
    Timings timings;
  };
  auto repeatsOf = [&](const BenchConfig& c) { return c.repeats > 0 ? c.repeats : b.repeats; };
  auto result = [&](const BenchConfig& c, Timed& t) {
    BenchResult r = resultOf(s, c, t.timings, *t.renderer, t.request.size);
    r.metrics = compareImages(t.renderer->output(), reference);
    done(c);
    return r;
  };
  auto start = [&](const BenchConfig& c) {
    Timed t{configRequest(b, s, c), nullptr, {}};
    t.renderer = std::make_unique<Renderer>(t.request, gl);
    t.renderer->render(false);  // warm-up: shaders compile, resources allocate
    return t;
  };
  std::vector<BenchResult> results;
  if (b.rounds == 1) {
    for (const BenchConfig& c : b.configs) {
      Timed t = start(c);
      for (int i = 0; i < repeatsOf(c); ++i) t.timings.timeFrame(*t.renderer);
      results.push_back(result(c, t));
    }
    return results;
  }
  std::vector<Timed> timed;
  for (const BenchConfig& c : b.configs) timed.push_back(start(c));
  for (int round = 0; round < b.rounds; ++round)
    for (size_t k = 0; k < timed.size(); ++k) {
      const int n = repeatsOf(b.configs[k]);
      for (int i = n * round / b.rounds; i < n * (round + 1) / b.rounds; ++i)
        timed[k].timings.timeFrame(*timed[k].renderer);
    }
  for (size_t k = 0; k < timed.size(); ++k) results.push_back(result(b.configs[k], timed[k]));
  return results;
}

// Over a shot's frames: the PSNR of the mean squared error, SSIM and mean error averaged, the
// largest error; and the worst frame's PSNR.
ImageMetrics sequenceMetrics(const std::vector<ImageF>& frames,
                             const std::vector<ImageF>& reference, double& worstPsnr) {
  ImageMetrics sum;
  double mse = 0;
  worstPsnr = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < frames.size(); ++k) {
    const ImageMetrics m = compareImages(frames[k], reference[k]);
    mse += std::pow(10.0, -m.psnr / 10.0) / double(frames.size());
    sum.ssim += m.ssim / double(frames.size());
    sum.mae += m.mae / double(frames.size());
    sum.maxError = std::max(sum.maxError, m.maxError);
    worstPsnr = std::min(worstPsnr, m.psnr);
  }
  sum.psnr = mse > 0 ? 10.0 * std::log10(1.0 / mse) : std::numeric_limits<double>::infinity();
  return sum;
}

// Each frame once, timed, after a warm-up on the first: as a shot renders, the pool sized from
// the frame before.
BenchResult measureShot(const BenchFile& b, const BenchScene& s, const BenchConfig& c,
                        const Shot& shot, const std::vector<ImageF>& reference,
                        const GlContext& gl) {
  const RenderRequest request = configRequest(b, s, c);
  Renderer renderer(request, gl);
  const std::vector<Camera> cameras = renderer.shotCameras(shot, shot.frames - 1);
  renderer.setCamera(cameras[0]);
  renderer.render(false);
  Timings timings;
  std::vector<ImageF> frames;
  for (const Camera& camera : cameras) {
    renderer.setCamera(camera);
    timings.timeFrame(renderer);
    frames.push_back(renderer.output());
  }
  BenchResult r = resultOf(s, c, timings, renderer, request.size);
  r.frames = shot.frames;
  r.metrics = sequenceMetrics(frames, reference, r.worstPsnr);
  r.temporalPsnr = temporalPsnr(frames, reference);
  return r;
}

}  // namespace

int runBench(const BenchOptions& options) {
  const BenchFile b = parseBenchFile(options.benchFile);
  const std::string outDir = options.outDir.empty() ? "out/bench/" + b.name : options.outDir;
  const std::string cacheDir = options.cacheDir.empty() ? "out/bench-cache" : options.cacheDir;
  auto gl = createHeadlessContext(false, options.device);
  Progress progress(int(b.scenes.size() * (b.configs.size() + 1)));
  std::vector<BenchResult> results;
  std::map<std::string, ImageMetrics> referenceNoise;
  std::map<std::string, double> referenceTemporal;
  for (const auto& scene : b.scenes) {
    RenderRequest refRequest = requestFor(b, scene, b.reference);
    refRequest.overrides.push_back("accumulation.progress=false");
    RenderRequest otherSeed = refRequest;
    otherSeed.overrides.push_back("accumulation.seed=1");
    // A still is a shot of one frame without a temporal figure.
    const std::optional<Shot> shot =
        scene.shot.empty() ? std::nullopt : std::optional(parseShotFile(scene.shot));
    const std::vector<ImageF> reference =
        shot ? cachedShotRender(refRequest, *shot, cacheDir, *gl)
             : std::vector<ImageF>{cachedRender(refRequest, cacheDir, *gl)};
    const std::vector<ImageF> seed1 =
        shot ? cachedShotRender(otherSeed, *shot, cacheDir, *gl)
             : std::vector<ImageF>{cachedRender(otherSeed, cacheDir, *gl)};
    double worst = 0;
    referenceNoise[scene.name] = sequenceMetrics(reference, seed1, worst);
    std::cout << scene.name << ": reference noise (seed 0 against seed 1"
              << (shot ? ", " + std::to_string(shot->frames) + " frames" : "")
              << "): " << formatMetrics(referenceNoise[scene.name]);
    if (shot) {
      referenceTemporal[scene.name] = temporalPsnr(seed1, reference);
      std::cout << " temporal=" << referenceTemporal[scene.name];
    }
    std::cout << "\n";
    progress.step(scene.name + ": reference");
    auto done = [&](const BenchConfig& config) {
      progress.step(scene.name + ": " + config.method + " " + config.label);
    };
    if (shot) {
      for (const auto& config : b.configs) {
        results.push_back(measureShot(b, scene, config, *shot, reference, *gl));
        done(config);
      }
    } else {
      for (BenchResult& r : measureStill(b, scene, reference[0], *gl, done))
        results.push_back(std::move(r));
    }
  }
  writeBenchOutputs(b, results, {referenceNoise, referenceTemporal}, outDir, gl->info(),
                    "dofgraph bench " + options.benchFile);
  std::cout << "wrote " << outDir << "/results.md, results.csv, plot_*.png and sweep_*.png\n";
  return 0;
}

}  // namespace dof
