#include "bench.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "base/error.h"
#include "base/text.h"
#include "gl/shader.h"
#include "graph/renderer.h"
#include "image/metrics.h"
#include "plot.h"

namespace dof {
namespace {
namespace fs = std::filesystem;

struct BenchScene {
  std::string name;
  std::string scene;
  std::vector<std::string> overrides;
  std::string sweep;  // scenes of one sweep share a plot of frame time against largest CoC
};

struct BenchConfig {
  std::string method;
  std::string label;
  std::string graph;
  std::vector<std::string> overrides;
  int repeats = 0;  // frames timed; 0: the file's
};

struct BenchFile {
  std::string path;
  std::string name;
  std::string description;
  glm::ivec2 size{512, 512};
  int repeats = 3;
  BenchConfig reference;
  std::vector<BenchScene> scenes;
  std::vector<BenchConfig> configs;
};

struct Result {
  std::string scene, method, label;
  double medianMs = 0, minMs = 0, maxMs = 0;
  std::map<std::string, double> passMs;  // median per pass
  size_t memoryBytes = 0;
  ImageMetrics metrics;
  // The largest CoC a pass reported (max_coc_px: of the pixels it splatted), −1 if none did.
  double largestCoc = -1;
};

std::vector<std::string> stringList(const nlohmann::json& j, const Where& at) {
  std::vector<std::string> out;
  if (j.is_null()) return out;
  if (!j.is_array()) fail(at, "expected an array of strings");
  for (const auto& s : j) {
    if (!s.is_string()) fail(at, "expected a string, got " + s.dump());
    out.push_back(s.get<std::string>());
  }
  return out;
}

std::string resolve(const std::string& file, const std::string& relative) {
  if (isBuiltinSceneSpec(relative) || fs::path(relative).is_absolute()) return relative;
  return (fs::path(file).parent_path() / relative).lexically_normal().string();
}

BenchConfig parseConfig(const nlohmann::json& j, const std::string& path, const Where& at) {
  if (!j.is_object()) fail(at, "expected an object with graph, method, label and set");
  for (const char* key : {"graph", "method", "label"})
    if (!j.contains(key) || !j[key].is_string()) fail(at.withField(key), "missing or not a string");
  BenchConfig c{j["method"], j["label"], resolve(path, j["graph"]),
                stringList(j.value("set", nlohmann::json()), at.withField("set"))};
  if (j.contains("repeats")) {
    if (!j["repeats"].is_number_integer() || j["repeats"].get<int>() < 1)
      fail(at.withField("repeats"), "expected a whole number of at least 1");
    c.repeats = j["repeats"].get<int>();
    c.label += " (" + std::to_string(c.repeats) + (c.repeats == 1 ? " frame)" : " frames)");
  }
  return c;
}

BenchFile parseBenchFile(const std::string& path) {
  const std::string text = readTextFile(path);
  const Where where{path, "", ""};
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) fail(where, "malformed JSON (a bench file is an object)");
  BenchFile b;
  b.path = path;
  b.name = j.value("name", fs::path(path).stem().string());
  b.description = j.value("description", "");
  if (j.contains("size")) {
    const auto& s = j["size"];
    if (!s.is_array() || s.size() != 2 || !s[0].is_number_integer() || !s[1].is_number_integer() ||
        s[0].get<int>() < 1 || s[1].get<int>() < 1)
      fail(where.withField("size"), "expected [width, height]");
    b.size = {s[0].get<int>(), s[1].get<int>()};
  }
  b.repeats = j.value("repeats", 3);
  if (b.repeats < 1) fail(where.withField("repeats"), "must be at least 1");
  if (!j.contains("reference")) fail(where.withField("reference"), "missing");
  b.reference = parseConfig(j["reference"], path, where.withField("reference"));
  if (!j.contains("scenes") || !j["scenes"].is_array() || j["scenes"].empty())
    fail(where.withField("scenes"), "missing or empty");
  for (size_t i = 0; i < j["scenes"].size(); ++i) {
    const auto& s = j["scenes"][i];
    const Where at = where.withField("scenes[" + std::to_string(i) + "]");
    if (!s.is_object() || !s.contains("scene") || !s["scene"].is_string())
      fail(at, "expected {\"scene\": …}");
    if (s.contains("sweep") && !s["sweep"].is_string())
      fail(at.withField("sweep"), "expected the sweep's name");
    b.scenes.push_back({s.value("name", s["scene"].get<std::string>()), resolve(path, s["scene"]),
                        stringList(s.value("set", nlohmann::json()), at.withField("set")),
                        s.value("sweep", "")});
  }
  if (!j.contains("configs") || !j["configs"].is_array() || j["configs"].empty())
    fail(where.withField("configs"), "missing or empty");
  for (size_t i = 0; i < j["configs"].size(); ++i)
    b.configs.push_back(
        parseConfig(j["configs"][i], path, where.withField("configs[" + std::to_string(i) + "]")));
  return b;
}

RenderRequest requestFor(const BenchFile& b, const BenchScene& s, const BenchConfig& c) {
  RenderRequest r;
  r.graphPath = c.graph;
  r.scene = s.scene;
  r.size = b.size;
  r.overrides = s.overrides;
  r.overrides.insert(r.overrides.end(), c.overrides.begin(), c.overrides.end());
  return r;
}

// Raised when the C++ renders a reference differently (2: textures looked up at each jittered
// sample's own footprint; 3: glTF PBR lights and translucent surfaces sorted object by object),
// so cached references from before are not used.
constexpr int kReferenceRevision = 3;

// The reference is keyed by everything that makes it: graph text, scene, size, overrides, the
// host's shaders and the reference revision.
std::string referenceKey(const RenderRequest& r) {
  std::string key = readTextFile(r.graphPath) + "\n" + r.scene.value_or("") + "\n" +
                    std::to_string(r.size.x) + "x" + std::to_string(r.size.y) + "\n" +
                    std::to_string(kReferenceRevision);
  std::vector<fs::path> shaders;
  for (const auto& f : fs::recursive_directory_iterator(ShaderLibrary::defaultDirectory()))
    if (f.is_regular_file()) shaders.push_back(f.path());
  std::sort(shaders.begin(), shaders.end());
  for (const auto& f : shaders) key += "\n" + readTextFile(f.string());
  for (const auto& o : r.overrides) key += "\n" + o;
  if (r.scene && fs::is_regular_file(*r.scene))
    key += "\n" + std::to_string(fs::last_write_time(*r.scene).time_since_epoch().count());
  uint64_t h = 1469598103934665603ull;  // FNV-1a
  for (unsigned char c : key) h = (h ^ c) * 1099511628211ull;
  std::ostringstream s;
  s << std::hex << std::setw(16) << std::setfill('0') << h;
  return s.str();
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

Result measure(const BenchFile& b, const BenchScene& s, const BenchConfig& c,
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
    for (const auto& t : renderer.executor().timings()) passes[t.pass].push_back(t.milliseconds);
  }
  Result r;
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

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown CPU";
}

std::string passList(const Result& r) {
  std::vector<std::string> parts;
  for (const auto& [pass, ms] : r.passMs) {
    std::ostringstream s;
    s << pass << " " << std::fixed << std::setprecision(1) << ms;
    parts.push_back(s.str());
  }
  return join(parts, ", ");
}

// A render through the cache, keyed by everything that makes it.
ImageF cachedRender(const RenderRequest& request, const std::string& cacheDir,
                    const GlContext& gl) {
  const std::string cached = cacheDir + "/" + referenceKey(request) + ".exr";
  if (fs::is_regular_file(cached)) return readImage(cached);
  Renderer renderer(request, gl);
  renderer.render(false);
  ImageF image = renderer.output();
  writeImage(cached, image);
  return image;
}

// A name as a file name: what is not a letter, digit, '.', '-' or '_' becomes '_' ("cubes f/2").
std::string fileSafe(std::string name) {
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '_') c = '_';
  return name;
}

// A scene's largest CoC, the same for every configuration that reports one; −1 if none does.
double sceneLargestCoc(const std::vector<Result>& results, const std::string& scene) {
  double largest = -1;
  for (const auto& r : results)
    if (r.scene == scene) largest = std::max(largest, r.largestCoc);
  return largest;
}

// Empty where no configuration reports one.
std::string csvLargestCoc(const std::vector<Result>& results, const std::string& scene) {
  const double largest = sceneLargestCoc(results, scene);
  if (largest < 0) return "";
  std::ostringstream s;
  s << largest;
  return s.str();
}

// The passes report the CoC of what they splat: none where every pixel resolved in place.
std::string largestCocSentence(double largest) {
  if (largest < 0) return "";
  if (largest == 0) return " Largest CoC: nothing splatted (every pixel resolved in place).";
  std::ostringstream s;
  s << " Largest CoC: " << std::fixed << std::setprecision(1) << largest << " px.";
  return s.str();
}

// For each sweep, frame time against the scene's largest CoC (log-log), a curve a configuration.
void writeSweepPlots(const BenchFile& b, const std::vector<Result>& results, const std::string& dir,
                     const GlInfo& gl, std::ostream& md) {
  std::map<std::string, std::vector<PlotCurve>> sweeps;
  for (const auto& scene : b.scenes) {
    const double coc = sceneLargestCoc(results, scene.name);
    if (scene.sweep.empty() || !(coc > 0)) continue;
    auto& curves = sweeps[scene.sweep];
    for (const auto& r : results) {
      if (r.scene != scene.name) continue;
      const std::string name = r.method + " " + r.label;
      auto it = std::find_if(curves.begin(), curves.end(),
                             [&](const PlotCurve& c) { return c.name == name; });
      if (it == curves.end()) it = curves.insert(curves.end(), {name, {}});
      it->points.push_back({coc, r.medianMs, ""});
    }
  }
  for (const auto& [sweep, curves] : sweeps) {
    const std::string plot = "sweep_" + fileSafe(sweep) + ".png";
    writeImage(dir + "/" + plot, plotCurves(b.name + " / " + sweep + " (" + gl.renderer + ")",
                                            "largest CoC, px (log)", "median frame ms (log)",
                                            curves, 900, 600, true));
    md << "## Sweep: " << sweep << "\n\n![frame time against largest CoC](" << plot << ")\n\n";
  }
}

void writeOutputs(const BenchFile& b, const std::vector<Result>& results,
                  const std::map<std::string, ImageMetrics>& referenceNoise, const std::string& dir,
                  const GlInfo& gl, const std::string& command) {
  fs::create_directories(dir);
  std::ofstream csv(dir + "/results.csv");
  csv << "scene,method,label,median_ms,min_ms,max_ms,memory_bytes,psnr_db,ssim,mae,max_error,pass_"
         "ms,reference_seed_psnr_db,largest_coc_px\n";
  for (const auto& r : results)
    csv << r.scene << "," << r.method << ",\"" << r.label << "\"," << r.medianMs << "," << r.minMs
        << "," << r.maxMs << "," << r.memoryBytes << "," << r.metrics.psnr << "," << r.metrics.ssim
        << "," << r.metrics.mae << "," << r.metrics.maxError << ",\"" << passList(r) << "\","
        << referenceNoise.at(r.scene).psnr << "," << csvLargestCoc(results, r.scene) << "\n";

  std::ofstream md(dir + "/results.md");
  md << "# Benchmark: " << b.name << "\n\n"
     << b.description << (b.description.empty() ? "" : "\n\n") << "Measured on `" << gl.renderer
     << "` (" << gl.version << "), " << cpuModel() << ", " << b.size.x << "x" << b.size.y
     << ", median of " << b.repeats
     << " frames after a warm-up. PSNR and SSIM are on sRGB-encoded values against the "
        "accumulation-buffer reference (`"
     << fs::path(b.reference.graph).filename().string() << "` with "
     << join(b.reference.overrides, " ")
     << "). The reference's own noise is that reference against the same one with another seed "
        "of its sample set (`accumulation.seed=1`): a method scoring near it is as close as the "
        "reference can tell.\n\nReproduce: `"
     << command << "`\n\n";
  std::map<std::string, std::vector<PlotCurve>> plots;
  for (const auto& scene : b.scenes) {
    md << "## " << scene.name << "\n\n`" << scene.scene << "` " << join(scene.overrides, " ")
       << "\n\nReference noise (seed 0 against seed 1): "
       << formatMetrics(referenceNoise.at(scene.name)) << "."
       << largestCocSentence(sceneLargestCoc(results, scene.name))
       << "\n\n| method | configuration | median ms | min–max ms | memory MiB | PSNR dB | SSIM "
          "| "
          "per pass (median ms) |\n"
       << "|---|---|---:|---:|---:|---:|---:|---|\n";
    std::vector<PlotCurve> curves;
    for (const auto& r : results) {
      if (r.scene != scene.name) continue;
      md << "| " << r.method << " | " << r.label << " | " << std::fixed << std::setprecision(1)
         << r.medianMs << " | " << r.minMs << "–" << r.maxMs << " | " << std::setprecision(2)
         << r.memoryBytes / 1048576.0 << " | " << r.metrics.psnr << " | " << std::setprecision(4)
         << r.metrics.ssim << " | " << passList(r) << " |\n";
      auto it = std::find_if(curves.begin(), curves.end(),
                             [&](const PlotCurve& c) { return c.name == r.method; });
      if (it == curves.end()) {
        curves.push_back({r.method, {}});
        it = curves.end() - 1;
      }
      it->points.push_back({r.medianMs, r.metrics.psnr, r.label});
    }
    const std::string plot = "plot_" + fileSafe(scene.name) + ".png";
    writeImage(dir + "/" + plot, plotCurves(b.name + " / " + scene.name + " (" + gl.renderer + ")",
                                            "median frame time, ms (log)", "PSNR dB", curves));
    md << "\n![time against PSNR](" << plot << ")\n\n";
  }
  writeSweepPlots(b, results, dir, gl, md);
}

}  // namespace

int runBench(const BenchOptions& options) {
  const BenchFile b = parseBenchFile(options.benchFile);
  const std::string outDir = options.outDir.empty() ? "out/bench/" + b.name : options.outDir;
  const std::string cacheDir = options.cacheDir.empty() ? "out/bench-cache" : options.cacheDir;
  auto gl = createHeadlessContext(false);
  Progress progress(int(b.scenes.size() * (b.configs.size() + 1)));
  std::vector<Result> results;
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
  writeOutputs(b, results, referenceNoise, outDir, gl->info(),
               "dofgraph bench " + options.benchFile);
  std::cout << "wrote " << outDir << "/results.md, results.csv, plot_*.png and sweep_*.png\n";
  return 0;
}

}  // namespace dof
