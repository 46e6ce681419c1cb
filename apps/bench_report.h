#pragma once
// What dofgraph bench writes: results.csv, results.md with a table and a plot of time against
// PSNR a scene, and for each sweep a plot of frame time against the largest CoC.
#include <glm/glm.hpp>
#include <limits>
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
  glm::ivec2 size{0};  // the image's
  // A shot's: its frames, the worst frame's PSNR and the temporal figure (temporalPsnr); 0 and
  // NaN for a still.
  int frames = 0;
  double worstPsnr = std::numeric_limits<double>::quiet_NaN();
  double temporalPsnr = std::numeric_limits<double>::quiet_NaN();
};

// Each scene's reference against the same with another seed: its noise, and for a shot the
// temporal figure of the one's changes against the other's, the floor a method's is read
// against.
struct ReferenceFloors {
  std::map<std::string, ImageMetrics> noise;
  std::map<std::string, double> temporal;  // shots only
};

// Writes the results, a scene at a time as the bench file lists them, into `dir`; `command` is
// the one that reproduces them (quoted on the page).
void writeBenchOutputs(const BenchFile& b, const std::vector<BenchResult>& results,
                       const ReferenceFloors& floors, const std::string& dir, const GlInfo& gl,
                       const std::string& command);

}  // namespace dof
