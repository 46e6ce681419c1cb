#pragma once
// Paths the tests need, fixed at configure time.
#include <filesystem>
#include <string>

namespace dof::test {

inline std::string sourceDir() {
  return DOFGRAPH_SOURCE_DIR;
}
inline std::string binaryDir() {
  return DOFGRAPH_BINARY_DIR;
}
inline std::string dofgraphExe() {
  return DOFGRAPH_BINARY_DIR "/dofgraph";
}
// A graph file of the source tree's graphs/.
inline std::string graphFile(const std::string& name) {
  return DOFGRAPH_SOURCE_DIR "/graphs/" + name;
}
inline std::string assetDir() {
  return DOFGRAPH_SOURCE_DIR "/../shared/assets";
}
inline bool haveAssets() {
  return std::filesystem::is_directory(assetDir());
}

// A fresh empty directory under the build tree for one test's files.
inline std::string scratchDir(const std::string& name) {
  const auto dir = std::filesystem::path(DOFGRAPH_BINARY_DIR) / "test-scratch" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace dof::test
