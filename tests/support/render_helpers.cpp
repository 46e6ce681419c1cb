#include "render_helpers.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gl_environment.h"
#include "test_paths.h"

namespace dof::test {

RenderRequest graphRequest(const std::string& graph, const std::string& scene, glm::ivec2 size,
                           std::vector<std::string> overrides) {
  RenderRequest r;
  r.graphPath = graphFile(graph);
  r.scene = scene;
  r.size = size;
  r.overrides = std::move(overrides);
  return r;
}

RenderRequest inspectableRequest(const std::string& graph, const std::string& scene,
                                 glm::ivec2 size, std::vector<std::string> overrides) {
  RenderRequest r = graphRequest(graph, scene, size, std::move(overrides));
  r.keepIntermediates = true;
  return r;
}

ImageF renderOnce(const RenderRequest& request, const GlContext& context) {
  Renderer renderer(request, context);
  renderer.render();
  return renderer.output();
}

ImageF renderOnce(const RenderRequest& request) {
  return renderOnce(request, gl());
}

double maxAbsDifference(const ImageF& a, const ImageF& b, int channels) {
  if (a.width != b.width || a.height != b.height) return std::numeric_limits<double>::infinity();
  double worst = 0.0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int c = 0; c < channels; ++c)
        worst = std::max<double>(worst, std::abs(a.at(x, y)[c] - b.at(x, y)[c]));
  return worst;
}

}  // namespace dof::test
