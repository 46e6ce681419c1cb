#pragma once
// dofgraph dataset SPEC --out-dir D [--shard I/N]: renders a dataset spec's samples (those of
// shard I of N: index mod N = I), each into a folder of its own with the AOVs and the lens,
// skipping what is already written, with D/manifest.csv listing every sample of the spec.
#include <optional>
#include <string>

namespace dof {

struct DatasetOptions {
  std::string spec;
  std::string outDir;
  std::string shard;  // "I/N"; empty: the whole dataset
  std::optional<int> device;
};

int runDataset(const DatasetOptions& options);

}  // namespace dof
