#pragma once
// Runs a compiled graph: plans its resources (aliased as planned) and creates each on first use,
// executes the live passes in order, times them and their stages, and reads outputs back.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gl/context.h"
#include "gl/shader.h"
#include "graph/frame_timer.h"
#include "graph/graph.h"
#include "image/image_io.h"
#include "scene/gpu_scene.h"

namespace dof {

struct PassReport {
  std::string pass;
  std::string key;
  double value = 0.0;
};

// What a frame will take before anything is made: the planned objects' bytes (as reused; an
// upper bound, as scratch a frame never touches is never made) and, for those a pass sizes as
// it runs, the estimate its declaration gives a pixel of its output.
struct MemoryEstimate {
  size_t plannedBytes = 0;
  size_t runSizedBytes = 0;
  size_t total() const { return plannedBytes + runSizedBytes; }
};

struct MemoryReport {
  size_t allocatedBytes = 0;     // GL objects created so far, internal slots included
  size_t internalBytes = 0;      // of those, the objects behind internal slots alone
  size_t withoutReuseBytes = 0;  // had every resource created its own object
  int objects = 0;               // created
  int resources = 0;
};

// What one live pass' slots hold: the objects behind its outputs and internal slots that
// were created (an object shared with another pass counts for each).
struct PassMemory {
  std::string pass;
  size_t outputBytes = 0;
  size_t internalBytes = 0;
};

// The PassContext of one pass: its slots bound to resources.
class ExecutionContext : public PassContext {
 public:
  ExecutionContext(std::string passName, glm::ivec2 size, const Camera& camera, GpuScene& scene,
                   ShaderLibrary& shaders, std::vector<PassReport>& reports,
                   RunKind runKind = RunKind::Complete, FrameTimer* timer = nullptr);
  void bind(const std::string& slot, Resource* resource) { slots_[slot] = resource; }

  const std::string& passName() const override { return passName_; }
  glm::ivec2 outputSize() const override { return size_; }
  const Camera& camera() const override { return camera_; }
  Lens lens() const override { return Lens::of(camera_, size_.x); }
  GpuScene& scene() override { return scene_; }
  Resource& resource(const std::string& slot) override;
  void resizeBuffer(const std::string& slot, size_t bytes) override;
  void setTextureFormat(const std::string& slot, Format format) override;
  void resizeTexture(const std::string& slot, glm::ivec2 size) override;
  GLuint program(const std::vector<std::string>& files, const std::string& defines) override;
  void report(const std::string& key, double value) override;
  void beginStage(const std::string& name) override;
  RunKind runKind() const override { return runKind_; }
  // Ends the stage still open (the executor, once the pass returns).
  void endStage();

 private:
  std::string passName_;
  glm::ivec2 size_;
  const Camera& camera_;
  GpuScene& scene_;
  ShaderLibrary& shaders_;
  std::vector<PassReport>& reports_;
  RunKind runKind_;
  FrameTimer* timer_;
  int openStage_ = -1;
  std::map<std::string, Resource*> slots_;

  Resource& bound(const std::string& slot) const;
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

  // Each pass, then its stages (PassTiming::stage), in execution order.
  const std::vector<PassTiming>& timings() const { return timings_; }
  const std::vector<PassReport>& reports() const { return reports_; }
  MemoryReport memory() const;
  MemoryEstimate estimate();
  std::vector<PassMemory> passMemory() const;
  // Created where it was not yet (a texture sized while running must have been sized).
  Resource& resource(int virtualIndex);
  // Whether a resource's object exists: scratch a frame did not need may never be created.
  bool created(int virtualIndex) const;
  ImageF readOutput(size_t outputIndex = 0);

 private:
  void plan();
  std::vector<int> passesToRun(RunKind kind) const;
  // What a resource's slots bind: its object, or a view of it where the object was made in
  // another format.
  Resource& boundObject(int virtualIndex);

  CompiledGraph& graph_;
  GpuScene& scene_;
  ShaderLibrary& shaders_;
  const GlInfo& gl_;
  std::vector<std::unique_ptr<Resource>> physical_;
  // By virtual resource: a view of its object in its own format, where that differs; else null.
  std::vector<std::unique_ptr<Resource>> views_;
  std::vector<PassTiming> timings_;
  std::vector<PassReport> reports_;
};

// Reads any 2D texture to linear RGBA float, rows top-down; single-channel formats fill rgb.
ImageF readTexture(const Resource& texture);
// Fills a texture from host data (rows top-down, as readTexture gives them).
void uploadTexture(Resource& texture, const ImageF& image);

}  // namespace dof
