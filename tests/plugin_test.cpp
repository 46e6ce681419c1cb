// Plugins: each way a plugin can be wrong (the sample plugin: tests/passes/exposure_test.cpp).
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "base/error.h"
#include "graph/plugin_api.h"
#include "graph/plugin_loader.h"
#include "input_error.h"
#include "test_paths.h"

namespace dof::test {
namespace {

std::string loadError(const std::string& path) {
  PassRegistry registry;
  return inputErrorOf([&] { loadPlugins({path}, registry, {"g.json", "", ""}); });
}

TEST(Plugin, MissingNotALibraryNoEntryWrongVersion) {
  EXPECT_NE(loadError("/nonexistent/p.so")
                .find("g.json: field 'plugins: /nonexistent/p.so': plugin file not found"),
            std::string::npos);
  const std::string text = scratchDir("plugin-errors") + "/text.so";
  std::ofstream(text) << "not an ELF file";
  EXPECT_NE(loadError(text).find("not a loadable shared library"), std::string::npos)
      << loadError(text);
  const std::string noEntry = binaryDir() + "/plugins/no_entry_plugin.so";
  EXPECT_NE(loadError(noEntry).find("has no dofgraph_plugin_entry entry point"), std::string::npos)
      << loadError(noEntry);
  const std::string future = binaryDir() + "/plugins/wrong_version_plugin.so";
  const std::string version =
      "plugin API version " + std::to_string(DOFGRAPH_PLUGIN_API_VERSION + 1) +
      ", this dofgraph needs " + std::to_string(DOFGRAPH_PLUGIN_API_VERSION);
  EXPECT_NE(loadError(future).find(version), std::string::npos) << loadError(future);
  const std::string noShaders = binaryDir() + "/plugins/missing_shaders_plugin.so";
  EXPECT_NE(loadError(noShaders).find("its shader folder " + binaryDir() +
                                      "/plugins/no-such-folder does not exist"),
            std::string::npos)
      << loadError(noShaders);
}

}  // namespace
}  // namespace dof::test
