#include "bench_report.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "base/text.h"
#include "image/image_io.h"
#include "plot.h"

namespace dof {
namespace {
namespace fs = std::filesystem;

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown CPU";
}

std::string passList(const BenchResult& r) {
  std::vector<std::string> parts;
  for (const auto& [pass, ms] : r.passMs) {
    std::ostringstream s;
    s << pass << " " << std::fixed << std::setprecision(1) << ms;
    parts.push_back(s.str());
  }
  return join(parts, ", ");
}

// A name as a file name: what is not a letter, digit, '.', '-' or '_' becomes '_' ("cubes f/2").
std::string fileSafe(std::string name) {
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '_') c = '_';
  return name;
}

// A point on the curve named `name`, which is made where there is none yet.
void addPoint(std::vector<PlotCurve>& curves, const std::string& name, const PlotPoint& p) {
  auto it = std::find_if(curves.begin(), curves.end(),
                         [&](const PlotCurve& c) { return c.name == name; });
  if (it == curves.end()) it = curves.insert(curves.end(), {name, {}});
  it->points.push_back(p);
}

// Each scene's largest CoC, the same for every configuration that reports one; −1 where none
// does.
using LargestCocs = std::map<std::string, double>;
LargestCocs largestCocsOf(const std::vector<BenchResult>& results) {
  LargestCocs largest;
  for (const auto& r : results) {
    const auto [it, added] = largest.emplace(r.scene, r.largestCoc);
    if (!added) it->second = std::max(it->second, r.largestCoc);
  }
  return largest;
}

// Empty where no configuration reports one.
std::string csvLargestCoc(double largest) {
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
void writeSweepPlots(const BenchFile& b, const std::vector<BenchResult>& results,
                     const LargestCocs& largestCocs, const std::string& dir, const GlInfo& gl,
                     std::ostream& md) {
  std::map<std::string, std::vector<PlotCurve>> sweeps;
  for (const auto& scene : b.scenes) {
    const double coc = largestCocs.at(scene.name);
    if (scene.sweep.empty() || !(coc > 0)) continue;
    auto& curves = sweeps[scene.sweep];
    for (const auto& r : results) {
      if (r.scene != scene.name) continue;
      addPoint(curves, r.method + " " + r.label, {coc, r.medianMs, ""});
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

// The shot's columns of results.csv: empty for a still.
std::string shotColumns(const BenchResult& r, const ReferenceFloors& floors) {
  if (r.frames == 0) return ",,,";
  std::ostringstream s;
  s << r.frames << "," << r.worstPsnr << "," << r.temporalPsnr << ","
    << floors.temporal.at(r.scene);
  return s.str();
}

std::string shotSentence(const BenchScene& scene, const std::vector<BenchResult>& results,
                         const ReferenceFloors& floors) {
  const auto r = std::find_if(results.begin(), results.end(),
                              [&](const BenchResult& x) { return x.scene == scene.name; });
  std::ostringstream s;
  s << "\n\nA shot, `" << fs::path(scene.shot).filename().string()
    << "`: " << (r == results.end() ? 0 : r->frames)
    << " frames, each against its own reference. PSNR is over every frame (of the mean squared "
       "error), \"worst frame\" the lowest frame's; \"temporal\" is the PSNR of the frames' "
       "changes (each frame less the one before) against the reference's changes: what "
       "shimmers, crawls or jumps where the reference moves smoothly. The reference's own "
       "temporal figure (seed 1's changes against seed 0's), the floor of what it can tell: "
    << std::fixed << std::setprecision(2) << floors.temporal.at(scene.name) << " dB.";
  return s.str();
}

// For each resolution sweep, frame time and memory against the pixels (log-log), a curve a
// configuration, and a table of how each grows from the smallest size to the largest: time and
// memory a pixel at the largest over the smallest (1: linear in the pixels).
void writeResolutionPlots(const BenchFile& b, const std::vector<BenchResult>& results,
                          const std::string& dir, const GlInfo& gl, std::ostream& md) {
  std::map<std::string, std::vector<const BenchResult*>> sweeps;
  for (const auto& scene : b.scenes)
    if (!scene.resolutionSweep.empty())
      for (const auto& r : results)
        if (r.scene == scene.name) sweeps[scene.resolutionSweep].push_back(&r);
  for (const auto& [sweep, runs] : sweeps) {
    std::vector<PlotCurve> time, memory;
    std::map<std::string, std::pair<const BenchResult*, const BenchResult*>> ends;
    auto pixelsOf = [](const BenchResult* x) { return double(x->size.x) * x->size.y; };
    for (const BenchResult* r : runs) {
      const std::string name = r->method + " " + r->label;
      addPoint(time, name, {pixelsOf(r), r->medianMs, ""});
      addPoint(memory, name, {pixelsOf(r), r->memoryBytes / 1048576.0, ""});
      auto [it, added] = ends.emplace(name, std::pair{r, r});
      if (pixelsOf(r) < pixelsOf(it->second.first)) it->second.first = r;
      if (pixelsOf(r) > pixelsOf(it->second.second)) it->second.second = r;
    }
    const std::string stem = "resolution_" + fileSafe(sweep);
    writeImage(dir + "/" + stem + "_time.png",
               plotCurves(b.name + " / " + sweep + " (" + gl.renderer + ")", "pixels (log)",
                          "median frame ms (log)", time, 900, 600, true));
    writeImage(dir + "/" + stem + "_memory.png",
               plotCurves(b.name + " / " + sweep + " (" + gl.renderer + ")", "pixels (log)",
                          "memory MiB (log)", memory, 900, 600, true));
    md << "## Resolution: " << sweep
       << "\n\nFrom the smallest size to the largest, time and memory a pixel at the largest over "
          "the smallest (1: linear in the pixels).\n\n| configuration | sizes | time a pixel | "
          "memory a pixel | memory at the largest, MiB |\n|---|---|---:|---:|---:|\n";
    for (const auto& [name, e] : ends) {
      const auto [small, large] = e;
      const double pixels = pixelsOf(large) / pixelsOf(small);
      md << "| " << name << " | " << small->size.x << "x" << small->size.y << " to "
         << large->size.x << "x" << large->size.y << " | " << std::fixed << std::setprecision(2)
         << large->medianMs / small->medianMs / pixels << " | "
         << double(large->memoryBytes) / double(small->memoryBytes) / pixels << " | "
         << std::setprecision(1) << large->memoryBytes / 1048576.0 << " |\n";
    }
    md << "\n![frame time against pixels](" << stem << "_time.png)\n\n![memory against pixels]("
       << stem << "_memory.png)\n\n";
  }
}

}  // namespace

void writeBenchOutputs(const BenchFile& b, const std::vector<BenchResult>& results,
                       const ReferenceFloors& floors, const std::string& dir, const GlInfo& gl,
                       const std::string& command) {
  fs::create_directories(dir);
  const LargestCocs largestCocs = largestCocsOf(results);
  std::ofstream csv(dir + "/results.csv");
  csv << "scene,method,label,median_ms,min_ms,max_ms,memory_bytes,psnr_db,ssim,mae,max_error,pass_"
         "ms,reference_seed_psnr_db,largest_coc_px,frames,worst_frame_psnr_db,temporal_psnr_db,"
         "reference_temporal_psnr_db,width,height\n";
  for (const auto& r : results)
    csv << r.scene << "," << r.method << ",\"" << r.label << "\"," << r.medianMs << "," << r.minMs
        << "," << r.maxMs << "," << r.memoryBytes << "," << r.metrics.psnr << "," << r.metrics.ssim
        << "," << r.metrics.mae << "," << r.metrics.maxError << ",\"" << passList(r) << "\","
        << floors.noise.at(r.scene).psnr << "," << csvLargestCoc(largestCocs.at(r.scene)) << ","
        << shotColumns(r, floors) << "," << r.size.x << "," << r.size.y << "\n";

  std::ofstream md(dir + "/results.md");
  md << "# Benchmark: " << b.name << "\n\n"
     << b.description << (b.description.empty() ? "" : "\n\n") << "Measured on `" << gl.renderer
     << "` (" << gl.version << "), " << cpuModel() << ", " << b.size.x << "x" << b.size.y
     << ", median of " << b.repeats << " frames after a warm-up"
     << (b.rounds > 1 ? ", timed in " + std::to_string(b.rounds) +
                            " rounds of every configuration of a scene in turn"
                      : std::string())
     << " (of a shot's frames, each timed once). PSNR and SSIM are on "
        "sRGB-encoded values against the accumulation-buffer reference (`"
     << fs::path(b.reference.graph).filename().string() << "` with "
     << join(b.reference.overrides, " ")
     << "). The reference's own noise is that reference against the same one with another seed "
        "of its sample set (`accumulation.seed=1`): a method scoring near it is as close as the "
        "reference can tell. An accumulation configuration that names no seed takes a set of its "
        "own (`accumulation.seed=2`), not the first samples of the reference's.\n\nReproduce: `"
     << command << "`\n\n";
  for (const auto& scene : b.scenes) {
    const bool shot = !scene.shot.empty();
    md << "## " << scene.name << "\n\n`" << scene.scene << "` "
       << (scene.size.x > 0
               ? std::to_string(scene.size.x) + "x" + std::to_string(scene.size.y) + " "
               : "")
       << join(scene.overrides, " ") << (shot ? shotSentence(scene, results, floors) : "")
       << "\n\nReference noise (seed 0 against seed 1): "
       << formatMetrics(floors.noise.at(scene.name)) << "."
       << largestCocSentence(largestCocs.at(scene.name))
       << "\n\n| method | configuration | median ms | min–max ms | memory MiB | PSNR dB | SSIM "
          "| "
       << (shot ? "worst frame dB | temporal dB | " : "") << "per pass (median ms) |\n"
       << "|---|---|---:|---:|---:|---:|---:|" << (shot ? "---:|---:|" : "") << "---|\n";
    std::vector<PlotCurve> curves, temporal;
    for (const auto& r : results) {
      if (r.scene != scene.name) continue;
      md << "| " << r.method << " | " << r.label << " | " << std::fixed << std::setprecision(1)
         << r.medianMs << " | " << r.minMs << "–" << r.maxMs << " | " << std::setprecision(2)
         << r.memoryBytes / 1048576.0 << " | " << r.metrics.psnr << " | " << std::setprecision(4)
         << r.metrics.ssim << " | ";
      if (shot) md << std::setprecision(2) << r.worstPsnr << " | " << r.temporalPsnr << " | ";
      md << passList(r) << " |\n";
      addPoint(curves, r.method, {r.medianMs, r.metrics.psnr, r.label});
      if (shot && std::isfinite(r.temporalPsnr))
        addPoint(temporal, r.method, {r.medianMs, r.temporalPsnr, r.label});
    }
    const std::string title = b.name + " / " + scene.name + " (" + gl.renderer + ")";
    const std::string plot = "plot_" + fileSafe(scene.name) + ".png";
    writeImage(dir + "/" + plot, plotCurves(title, "median frame time, ms (log)",
                                            shot ? "PSNR dB (all frames)" : "PSNR dB", curves));
    md << "\n![time against PSNR](" << plot << ")\n\n";
    if (!shot) continue;
    const std::string temporalPlot = "temporal_" + fileSafe(scene.name) + ".png";
    writeImage(dir + "/" + temporalPlot,
               plotCurves(title + ", temporal", "median frame time, ms (log)",
                          "PSNR of the frames' changes, dB", temporal));
    md << "![time against the temporal figure](" << temporalPlot << ")\n\n";
  }
  writeSweepPlots(b, results, largestCocs, dir, gl, md);
  writeResolutionPlots(b, results, dir, gl, md);
}

}  // namespace dof
