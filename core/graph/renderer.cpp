#include "graph/renderer.h"

#include <algorithm>
#include <cmath>

#include "base/error.h"
#include "graph/plugin_loader.h"

namespace dof {

GraphFile loadGraphFile(const std::string& path, const std::vector<std::string>& overrides,
                        PassRegistry& registry) {
  GraphFile file = parseGraphFile(path);
  for (const auto& o : overrides) applyOverride(file, o);
  loadPlugins(file.plugins, registry, file.where());
  return file;
}

Renderer::Renderer(const RenderRequest& request, const GlContext& context)
    : registry_(PassRegistry::withBuiltins()), shaders_(ShaderLibrary::defaultDirectory()) {
  GraphFile file =
      request.graphFile ? *request.graphFile : loadGraphFile(request.graphPath, {}, registry_);
  if (request.graphFile) loadPlugins(file.plugins, registry_, file.where());
  for (const auto& o : request.overrides) applyOverride(file, o);
  for (const auto& directory : registry_.shaderDirectories()) shaders_.addDirectory(directory);
  sceneSpec_ = request.scene.value_or(file.scene.value_or("builtin:cubes"));
  scene_ = request.sceneCache
               ? request.sceneCache->load(sceneSpec_, {request.cameraIndex})
               : std::make_shared<const Scene>(loadScene(sceneSpec_, {request.cameraIndex}));
  // The camera frames the image asked for; the graph runs on it with its overscan.
  camera_ = resolveCamera(file.camera, *scene_, request.size, file.where());
  image_ = request.size;
  graph_ = compileGraph(std::move(file), registry_,
                        {overscannedSize(camera_, image_), context.info().maxTextureSize,
                         !request.keepIntermediates});
  const Background background = resolveBackground(graph_.file.background, graph_.file.where());
  gpuScene_ = std::make_unique<GpuScene>(*scene_, background, shaders_);
  executor_ = std::make_unique<GraphExecutor>(graph_, *gpuScene_, shaders_, context.info());
}

void Renderer::setCameraOverrides(const std::vector<std::string>& overrides) {
  GraphFile file = graph_.file;
  for (const auto& o : overrides) {
    if (o.rfind("camera.", 0) != 0)
      throw InputError("--set " + o + ": only camera.FIELD=VALUE changes without a new graph");
    applyOverride(file, o);
  }
  setCamera(resolveCamera(file.camera, *scene_, image_, file.where()));
}

void Renderer::render(bool timed, RunKind kind) {
  executor_->execute(overscanned(camera_, image_), timed, kind);
}

ImageF Renderer::output(size_t index) {
  return cropped(executor_->readOutput(index));
}

glm::ivec2 Renderer::frameAt(glm::ivec2 size) const {
  return {int(std::lround(image_.x * double(size.x) / graph_.size.x)),
          int(std::lround(image_.y * double(size.y) / graph_.size.y))};
}

int Renderer::overscanAt(int width) const {
  // The frame centred: an odd overscan at half resolution falls half a texel off, which the
  // automatic overscan avoids by being even.
  return (width - frameAt({width, width}).x) / 2;
}

ImageF Renderer::cropped(ImageF rendered) const {
  if (camera_.overscanPx == 0) return rendered;
  const int margin = overscanAt(rendered.width);
  const glm::ivec2 frame = frameAt({rendered.width, rendered.height});
  const int w = frame.x, h = frame.y;
  ImageF image{w, h, std::vector<float>(size_t(w) * h * 4)};
  for (int y = 0; y < h; ++y)
    std::copy_n(rendered.at(margin, y + margin), size_t(w) * 4, image.at(0, y));
  return image;
}

}  // namespace dof
