// The GLFW window context (run under Xvfb by ctest): a graph renders in it exactly as in the
// headless EGL context.
#include <gtest/gtest.h>

#include "graph/renderer.h"
#include "render_helpers.h"
#include "viewer/window_context.h"

namespace dof::test {
namespace {

ImageF renderIn(const GlContext& context, const std::string& graph) {
  return renderOnce(graphRequest(graph, "builtin:cubes", {64, 64}), context);
}

TEST(WindowContext, RendersLikeTheHeadlessContext) {
  std::vector<ImageF> headless;
  const std::vector<std::string> graphs = {"pinhole.json", "ppll_dof.json"};
  {
    auto egl = createHeadlessContext(false);
    for (const auto& g : graphs) headless.push_back(renderIn(*egl, g));
  }
  auto window = createWindowContext(64, 64, "dofgraph test", false, false);
  ASSERT_NE(window->window(), nullptr);
  EXPECT_FALSE(window->info().renderer.empty());
  for (size_t i = 0; i < graphs.size(); ++i) {
    const ImageF w = renderIn(*window, graphs[i]);
    EXPECT_LT(maxAbsDifference(w, headless[i]), 1e-6) << graphs[i];
  }
}

}  // namespace
}  // namespace dof::test
