#pragma once
// Runs a compiled graph: allocates its resources on first use (aliased as planned), executes
// the live passes in order, times them, and reads outputs back.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gl/context.h"
#include "gl/shader.h"
#include "graph/graph.h"
#include "image/image_io.h"
#include "scene/gpu_scene.h"

namespace dof {

struct PassTiming {
  std::string pass;
  double milliseconds = 0.0;
};

struct PassReport {
  std::string pass;
  std::string key;
  double value = 0.0;
};

struct MemoryReport {
  size_t allocatedBytes = 0;     // GL objects actually created, pass scratch included
  size_t scratchBytes = 0;       // what passes hold outside their slots ("scratch_bytes")
  size_t withoutReuseBytes = 0;  // had every resource its own object
  int objects = 0;
  int resources = 0;
};

// The PassContext of one pass: its slots bound to resources.
class ExecutionContext : public PassContext {
 public:
  ExecutionContext(std::string passName, glm::ivec2 size, const Camera& camera, GpuScene& scene,
                   ShaderLibrary& shaders, std::vector<PassReport>& reports,
                   RunKind runKind = RunKind::Complete);
  void bind(const std::string& slot, Resource* resource) { slots_[slot] = resource; }

  const std::string& passName() const override { return passName_; }
  glm::ivec2 outputSize() const override { return size_; }
  const Camera& camera() const override { return camera_; }
  Lens lens() const override { return Lens::of(camera_, size_.x); }
  GpuScene& scene() override { return scene_; }
  Resource& resource(const std::string& slot) override;
  void resizeBuffer(const std::string& slot, size_t bytes) override;
  void setTextureFormat(const std::string& slot, Format format) override;
  GLuint program(const std::vector<std::string>& files, const std::string& defines) override;
  void report(const std::string& key, double value) override;
  RunKind runKind() const override { return runKind_; }

 private:
  std::string passName_;
  glm::ivec2 size_;
  const Camera& camera_;
  GpuScene& scene_;
  ShaderLibrary& shaders_;
  std::vector<PassReport>& reports_;
  RunKind runKind_;
  std::map<std::string, Resource*> slots_;
};

class GraphExecutor {
 public:
  GraphExecutor(CompiledGraph& graph, GpuScene& scene, ShaderLibrary& shaders, const GlInfo& gl);

  // Errors from a pass carry its name; InputErrors (a shader that fails to compile) stay ones.
  // A ProgressiveContinue run executes only the progressive passes and those downstream of
  // them, where every resource has its own memory (the rest still hold their results).
  void execute(const Camera& camera, bool timed, RunKind kind = RunKind::Complete);
  // The progress of the graph's progressive passes together; total 0 where it has none.
  Refinement refinement() const;

  const std::vector<PassTiming>& timings() const { return timings_; }
  const std::vector<PassReport>& reports() const { return reports_; }
  MemoryReport memory() const;
  Resource& resource(int virtualIndex);
  ImageF readOutput(size_t outputIndex = 0);

 private:
  void allocate();
  std::vector<int> passesToRun(RunKind kind) const;

  CompiledGraph& graph_;
  GpuScene& scene_;
  ShaderLibrary& shaders_;
  const GlInfo& gl_;
  std::vector<std::unique_ptr<Resource>> physical_;
  std::vector<PassTiming> timings_;
  std::vector<PassReport> reports_;
};

// Reads any 2D texture to linear RGBA float, rows top-down; single-channel formats fill rgb.
ImageF readTexture(const Resource& texture);
// Fills a texture from host data (rows top-down, as readTexture gives them).
void uploadTexture(Resource& texture, const ImageF& image);

}  // namespace dof
