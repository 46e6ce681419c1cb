#pragma once
// One graph file of graphs/ rendered once on the tests' headless context.
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "gl/context.h"
#include "graph/renderer.h"
#include "image/image_io.h"

namespace dof::test {

// graphs/GRAPH on SCENE at SIZE with --set OVERRIDES.
RenderRequest graphRequest(const std::string& graph, const std::string& scene, glm::ivec2 size,
                           std::vector<std::string> overrides = {});
// The same, with every resource kept readable after the run (no memory reuse).
RenderRequest inspectableRequest(const std::string& graph, const std::string& scene,
                                 glm::ivec2 size, std::vector<std::string> overrides = {});
// Builds the graph, runs it once and reads its first output.
ImageF renderOnce(const RenderRequest& request);
ImageF renderOnce(const RenderRequest& request, const GlContext& context);

// The largest |a − b| over the first `channels` channels of every pixel; +inf where the sizes
// differ.
double maxAbsDifference(const ImageF& a, const ImageF& b, int channels = 4);

}  // namespace dof::test
