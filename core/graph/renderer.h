#pragma once
// One graph file on one scene, ready to execute: what `dofgraph render`, the tests and the
// viewer share. Every input is checked in the constructor, before anything is written.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gl/context.h"
#include "gl/shader.h"
#include "graph/executor.h"
#include "graph/graph.h"
#include "graph/registry.h"
#include "scene/scene.h"
#include "scene/shot.h"
#include "scene/view_settings.h"

namespace dof {

// Every field has a default, so a designated initializer names only what it sets.
struct RenderRequest {
  std::string graphPath{};
  std::optional<std::string> scene{};  // overrides the graph's; builtin:cubes where neither says
  glm::ivec2 size{512, 512};
  std::vector<std::string> overrides{};  // --set assignments, in order
  int cameraIndex = 0;
  bool keepIntermediates = false;  // no memory reuse: every resource readable after a run
  // Where set, this graph instead of graphPath's file (overrides applied to it all the same).
  std::optional<GraphFile> graphFile{};
  SceneCache* sceneCache = nullptr;  // where set, scenes come through it
};

class Renderer {
 public:
  Renderer(const RenderRequest& request, const GlContext& context);

  Renderer(const Renderer&) = delete;  // the GPU scene refers to *scene_
  Renderer& operator=(const Renderer&) = delete;

  void render(bool timed = false, RunKind kind = RunKind::Complete);
  // The output as asked for: the image, its overscan cropped.
  ImageF output(size_t index = 0);
  // Any of the graph's images (read from its resources) with the overscan cropped.
  ImageF cropped(ImageF rendered) const;
  // The overscan of a resource `width` texels wide: a pass at a scale has it at that scale.
  int overscanAt(int width) const;
  // The frame's size in a resource of `size` texels.
  glm::ivec2 frameAt(glm::ivec2 size) const;

  const CompiledGraph& graph() const { return graph_; }
  GraphExecutor& executor() { return *executor_; }
  const Camera& camera() const { return camera_; }
  // The overscan stays the graph's: the resources were sized for it.
  void setCamera(const Camera& camera) {
    const int overscan = camera_.overscanPx;
    camera_ = camera;
    camera_.overscanPx = overscan;
  }
  // The camera of the graph's camera block with `overrides` (camera.FIELD=VALUE each) applied
  // on top: the same graph, scene and resources, nothing compiled or loaded again. InputError
  // naming the field where one is wrong, the camera unchanged.
  void setCameraOverrides(const std::vector<std::string>& overrides);
  // The cameras of `shot`'s frames up to `last`: the graph's camera block with the shot's fields
  // on top, resolved against this scene at this image size (scene/shot.h's shotCameras).
  std::vector<Camera> shotCameras(const Shot& shot, int last) const {
    return dof::shotCameras(shot, graph_.file.camera, *scene_, image_, last);
  }
  const Scene& scene() const { return *scene_; }
  // The scene as named: --scene, else the graph's, else builtin:cubes.
  const std::string& sceneSpec() const { return sceneSpec_; }
  ShaderLibrary& shaders() { return shaders_; }
  const ShaderLibrary& shaders() const { return shaders_; }

 private:
  PassRegistry registry_;
  CompiledGraph graph_;
  std::string sceneSpec_;
  std::shared_ptr<const Scene> scene_;
  Camera camera_;
  glm::ivec2 image_{0};
  ShaderLibrary shaders_;
  std::unique_ptr<GpuScene> gpuScene_;
  std::unique_ptr<GraphExecutor> executor_;
};

// Reads the graph file, applies --set, and loads its plugins into `registry`.
GraphFile loadGraphFile(const std::string& path, const std::vector<std::string>& overrides,
                        PassRegistry& registry);

}  // namespace dof
