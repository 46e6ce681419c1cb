// Plugins: the sample one through a graph file, and each way a plugin can be wrong.
#include <gtest/gtest.h>

#include <fstream>

#include "error.h"
#include "gl_environment.h"
#include "plugin_loader.h"
#include "renderer.h"
#include "test_paths.h"

namespace dof::test {
namespace {

std::string loadError(const std::string& path) {
  PassRegistry registry;
  try {
    loadPlugins({path}, registry, {"g.json", "", ""});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Plugin, SamplePluginPassRunsThroughAGraph) {
  // The graph names the plugin relative to itself: a copy beside the built plugin.
  const std::string graph = binaryDir() + "/plugins/exposure_plugin.json";
  std::ifstream in(sourceDir() + "/tests/graphs/exposure_plugin.json");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  text.replace(text.find("../../build/plugins/exposure_plugin.so"), 38, "exposure_plugin.so");
  std::ofstream(graph) << text;

  RenderRequest withPlugin{graph, "builtin:cubes", {64, 64}, {}, 0};
  Renderer plugin(withPlugin, gl());
  plugin.render();
  Renderer plain({sourceDir() + "/graphs/pinhole.json", "builtin:cubes", {64, 64}, {}, 0}, gl());
  plain.render();
  const ImageF a = plugin.output(), b = plain.output();
  double brightest = 0.0;
  for (size_t i = 0; i < a.rgba.size(); i += 4)
    for (int c = 0; c < 3; ++c) {
      ASSERT_NEAR(a.rgba[i + c], 2.0f * b.rgba[i + c], 1e-5f);
      brightest = std::max<double>(brightest, b.rgba[i + c]);
    }
  EXPECT_GT(brightest, 0.2);  // the comparison saw real pixels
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
  EXPECT_NE(loadError(future).find("plugin API version 3, this dofgraph needs 2"),
            std::string::npos)
      << loadError(future);
}

}  // namespace
}  // namespace dof::test
