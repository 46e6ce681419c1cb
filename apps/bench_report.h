#pragma once
// What dofgraph bench writes: results.csv, results.md with a table and a plot of time against
// PSNR a scene, and for each sweep a plot of frame time against the largest CoC.
#include <map>
#include <string>
#include <vector>

#include "bench_file.h"
#include "gl/context.h"
#include "image/metrics.h"

namespace dof {

struct BenchResult {
  std::string scene, method, label;
  double medianMs = 0, minMs = 0, maxMs = 0;
  std::map<std::string, double> passMs;  // median per pass
  size_t memoryBytes = 0;
  ImageMetrics metrics;
  // The largest CoC a pass reported (max_coc_px: of the pixels it splatted), −1 if none did.
  double largestCoc = -1;
};

// Writes the results, a scene at a time as the bench file lists them, into `dir`; `command` is
// the one that reproduces them (quoted on the page).
void writeBenchOutputs(const BenchFile& b, const std::vector<BenchResult>& results,
                       const std::map<std::string, ImageMetrics>& referenceNoise,
                       const std::string& dir, const GlInfo& gl, const std::string& command);

}  // namespace dof
