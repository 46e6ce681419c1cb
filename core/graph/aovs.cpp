#include "graph/aovs.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "base/error.h"
#include "base/text.h"
#include "lens/lens_uniforms.h"

namespace dof {
namespace {

// The all-in-focus image anti-aliased as the default graph's pinhole stage (16 samples a
// pixel), the planar depth, the signed CoC; camera and background are the render's.
constexpr const char* kAovGraph = R"({
  "name": "aovs",
  "passes": [
    {"name": "allfocus", "type": "forward", "params": {"samples": 4, "supersample": 2}},
    {"name": "depth", "type": "depth"},
    {"name": "coc", "type": "coc"}
  ],
  "connections": [{"from": "depth.linear_depth", "to": "coc.linear_depth"}],
  "outputs": ["allfocus.color", "depth.linear_depth", "coc.coc"]
})";

}  // namespace

std::vector<std::string> parseAovList(const std::string& list, const std::string& where) {
  std::vector<std::string> names;
  size_t start = 0;
  while (start <= list.size()) {
    const size_t comma = std::min(list.find(',', start), list.size());
    const std::string name = list.substr(start, comma - start);
    if (std::find(aovNames().begin(), aovNames().end(), name) == aovNames().end())
      throw InputError(where + ": unknown AOV '" + name + "'" + suggestion(name, aovNames()) +
                       "; known: " + join(aovNames(), ", "));
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    start = comma + 1;
  }
  return names;
}

AovRenderer::AovRenderer(const Renderer& main, const RenderRequest& request,
                         const GlContext& context) {
  GraphFile aovs = parseGraphText(kAovGraph, "the AOV graph");
  aovs.camera = main.graph().file.camera;
  aovs.background = main.graph().file.background;
  RenderRequest own = request;
  own.graphFile = std::move(aovs);
  own.scene = main.sceneSpec();
  own.keepIntermediates = false;
  // Only the camera's and the background's: the render's pass parameters are not this graph's.
  own.overrides.clear();
  renderer_ = std::make_unique<Renderer>(own, context);
}

std::map<std::string, ImageF> AovRenderer::render(const std::vector<std::string>& names,
                                                  const std::vector<std::string>& cameraOverrides) {
  renderer_->setCameraOverrides(cameraOverrides);
  renderer_->render(false);
  std::map<std::string, ImageF> out;
  auto wanted = [&](const char* name) {
    return std::find(names.begin(), names.end(), name) != names.end();
  };
  if (wanted("allfocus")) out["allfocus"] = renderer_->output(0);
  ImageF depth = renderer_->output(1);
  for (size_t i = 0; i < depth.rgba.size(); i += 4) {
    const float z =
        depth.rgba[i] >= kSkyDepth ? std::numeric_limits<float>::infinity() : depth.rgba[i];
    depth.rgba[i] = depth.rgba[i + 1] = depth.rgba[i + 2] = z;
  }
  if (wanted("disparity")) {
    ImageF disparity = depth;
    for (size_t i = 0; i < disparity.rgba.size(); i += 4)
      disparity.rgba[i] = disparity.rgba[i + 1] = disparity.rgba[i + 2] =
          std::isinf(depth.rgba[i]) ? 0.0f : 1.0f / depth.rgba[i];
    out["disparity"] = std::move(disparity);
  }
  if (wanted("depth")) out["depth"] = std::move(depth);
  if (wanted("coc")) out["coc"] = renderer_->output(2);
  return out;
}

}  // namespace dof
