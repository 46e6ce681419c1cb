#include "graph/renderer.h"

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
  GraphFile file = loadGraphFile(request.graphPath, request.overrides, registry_);
  for (const auto& directory : registry_.shaderDirectories()) shaders_.addDirectory(directory);
  graph_ = compileGraph(std::move(file), registry_,
                        {request.size, context.info().maxTextureSize, !request.keepIntermediates});
  sceneSpec_ = request.scene.value_or(graph_.file.scene.value_or("builtin:cubes"));
  scene_ = request.sceneCache
               ? request.sceneCache->load(sceneSpec_, {request.cameraIndex})
               : std::make_shared<const Scene>(loadScene(sceneSpec_, {request.cameraIndex}));
  camera_ = resolveCamera(graph_.file.camera, *scene_, request.size, graph_.file.where());
  const Background background = resolveBackground(graph_.file.background, graph_.file.where());
  gpuScene_ = std::make_unique<GpuScene>(*scene_, background, shaders_);
  executor_ = std::make_unique<GraphExecutor>(graph_, *gpuScene_, shaders_, context.info());
}

void Renderer::render(bool timed, RunKind kind) {
  executor_->execute(camera_, timed, kind);
}

}  // namespace dof
