// The viewer's file watcher: a write, a save-by-rename and a removal each count as a change,
// once; files as they were do not.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "test_paths.h"
#include "viewer/file_watcher.h"

namespace dof::test {
namespace {
namespace fs = std::filesystem;

TEST(FileWatcher, SeesWritesRenamesAndRemovalsOnce) {
  const std::string dir = scratchDir("file-watcher");
  const std::string a = dir + "/a.json", b = dir + "/b.glsl";
  std::ofstream(a) << "{}";
  std::ofstream(b) << "void main() {}";
  viewer::FileWatcher watcher;
  watcher.watch({a, b, dir + "/missing"});
  using Paths = std::vector<std::string>;
  EXPECT_EQ(watcher.changed(), Paths{});

  std::ofstream(b, std::ios::app) << "\n";  // the size changes even where the clock is coarse
  EXPECT_EQ(watcher.changed(), Paths{b});
  EXPECT_EQ(watcher.changed(), Paths{});

  std::ofstream(dir + "/a.tmp") << "{\"name\": \"x\"}";
  fs::rename(dir + "/a.tmp", a);
  EXPECT_EQ(watcher.changed(), Paths{a});

  fs::remove(a);
  std::ofstream(dir + "/missing") << "now here";
  EXPECT_EQ(watcher.changed(), (Paths{a, dir + "/missing"}));
  EXPECT_EQ(watcher.changed(), Paths{});
}

}  // namespace
}  // namespace dof::test
