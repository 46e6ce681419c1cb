#include "bench.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>

#include "bench_file.h"
#include "bench_report.h"
#include "graph/renderer.h"
#include "image/metrics.h"
#include "reference_cache.h"

namespace dof {
namespace {

RenderRequest requestFor(const BenchFile& b, const BenchScene& s, const BenchConfig& c) {
  RenderRequest r;
  r.graphPath = c.graph;
  r.scene = s.scene;
  r.size = b.size;
  r.overrides = s.overrides;
  r.overrides.insert(r.overrides.end(), c.overrides.begin(), c.overrides.end());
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

BenchResult measure(const BenchFile& b, const BenchScene& s, const BenchConfig& c,
                    const ImageF& reference, const GlContext& gl) {
  RenderRequest request = requestFor(b, s, c);
  Renderer renderer(request, gl);
  renderer.render(false);  // warm-up: shaders compile, resources allocate
  std::vector<double> frames;
  std::map<std::string, std::vector<double>> passes;
  for (int i = 0; i < (c.repeats > 0 ? c.repeats : b.repeats); ++i) {
    glFinish();
    const auto start = std::chrono::steady_clock::now();
    renderer.render(true);
    glFinish();
    frames.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count());
    for (const auto& t : renderer.executor().timings()) passes[t.name()].push_back(t.milliseconds);
  }
  BenchResult r;
  r.scene = s.name;
  r.method = c.method;
  r.label = c.label;
  r.medianMs = median(frames);
  r.minMs = *std::min_element(frames.begin(), frames.end());
  r.maxMs = *std::max_element(frames.begin(), frames.end());
  for (auto& [pass, ms] : passes) r.passMs[pass] = median(ms);
  r.memoryBytes = renderer.executor().memory().allocatedBytes;
  r.metrics = compareImages(renderer.output(), reference);
  // In output pixels: a pass at scale 2 reports its CoC in supersampled ones.
  const CompiledGraph& graph = renderer.graph();
  for (const auto& report : renderer.executor().reports()) {
    const int pass = graph.findPass(report.pass);
    if (report.key != "max_coc_px" || pass < 0) continue;
    const double scale = double(graph.passes[pass].size.x) / graph.size.x;
    r.largestCoc = std::max(r.largestCoc, report.value / scale);
  }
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
  for (const auto& scene : b.scenes) {
    RenderRequest refRequest = requestFor(b, scene, b.reference);
    refRequest.overrides.push_back("accumulation.progress=false");
    const ImageF reference = cachedRender(refRequest, cacheDir, *gl);
    refRequest.overrides.push_back("accumulation.seed=1");
    referenceNoise[scene.name] = compareImages(reference, cachedRender(refRequest, cacheDir, *gl));
    std::cout << scene.name << ": reference noise (seed 0 against seed 1): "
              << formatMetrics(referenceNoise[scene.name]) << "\n";
    progress.step(scene.name + ": reference");
    for (const auto& config : b.configs) {
      results.push_back(measure(b, scene, config, reference, *gl));
      progress.step(scene.name + ": " + config.method + " " + config.label);
    }
  }
  writeBenchOutputs(b, results, referenceNoise, outDir, gl->info(),
                    "dofgraph bench " + options.benchFile);
  std::cout << "wrote " << outDir << "/results.md, results.csv, plot_*.png and sweep_*.png\n";
  return 0;
}

}  // namespace dof
