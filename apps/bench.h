#pragma once
// dofgraph bench: every configuration of a bench file on every scene, timed and measured
// against an accumulation-buffer reference.
#include <optional>
#include <string>

namespace dof {

struct BenchOptions {
  std::string benchFile;
  std::string outDir;         // default out/bench/<name>
  std::string cacheDir;       // default out/bench-cache
  std::optional<int> device;  // EGL device (createHeadlessContext's)
};

int runBench(const BenchOptions& options);

}  // namespace dof
