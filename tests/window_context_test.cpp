// The GLFW window context (run under Xvfb by ctest): a graph renders in it exactly as in the
// headless EGL context.
#include <gtest/gtest.h>

#include "renderer.h"
#include "test_paths.h"

namespace dof::test {
namespace {

ImageF renderIn(const GlContext& context, const std::string& graph) {
  RenderRequest r;
  r.graphPath = sourceDir() + "/graphs/" + graph;
  r.scene = "builtin:cubes";
  r.size = {64, 64};
  r.overrides = {"accumulation.progress=false"};
  if (graph != "accumulation.json") r.overrides.clear();
  Renderer renderer(r, context);
  renderer.render();
  return renderer.output();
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
    double worst = 0;
    for (size_t k = 0; k < w.rgba.size(); ++k)
      worst = std::max<double>(worst, std::abs(w.rgba[k] - headless[i].rgba[k]));
    EXPECT_LT(worst, 1e-6) << graphs[i];
  }
}

}  // namespace
}  // namespace dof::test
