#pragma once
// A pass declares its parameters (on its PassType) and its resource slots (slots()) apart from
// executing; the graph allocates what the slots declare and hands them over by slot name.
#include <functional>
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "gl/gl.h"
#include "graph/params.h"
#include "graph/resources.h"
#include "lens/lens.h"

namespace dof {

class GpuScene;

// How one run of a graph relates to the run before it. The viewer runs a graph again while
// nothing changed, so a progressive pass (accumulation) adds a few steps a run to what it has.
enum class RunKind {
  Complete,             // the whole result in one run (render, bench, tests)
  ProgressiveStart,     // the first steps of a progressive result: camera or graph changed
  ProgressiveContinue,  // a few more steps onto the previous run's result
};

// How far a progressive pass has got: `done` of `total` steps (lens samples...).
struct Refinement {
  int done = 0;
  int total = 0;
  bool unfinished() const { return done < total; }
};

// What a pass sees while it executes. Abstract, so plugins reach it through the vtable alone.
class PassContext {
 public:
  virtual ~PassContext() = default;
  virtual const std::string& passName() const = 0;
  virtual glm::ivec2 outputSize() const = 0;
  virtual const Camera& camera() const = 0;
  virtual Lens lens() const = 0;  // of camera() on an image outputSize().x wide
  virtual GpuScene& scene() = 0;
  // The resource bound to a declared slot, input or output.
  virtual Resource& resource(const std::string& slot) = 0;
  // Gives a Dynamic buffer its storage (contents undefined) and records the bytes; 0 releases
  // it (a frame that needs none of it holds none).
  virtual void resizeBuffer(const std::string& slot, size_t bytes) = 0;
  // Gives a formatChosenAtRun texture output this format (contents undefined if it changes).
  virtual void setTextureFormat(const std::string& slot, Format format) = 0;
  // Gives a texture of TextureSize::atRun() its size (contents undefined if it changes); 0×0
  // releases it.
  virtual void resizeTexture(const std::string& slot, glm::ivec2 size) = 0;
  // A linked program of files on the shader search path (the host's shaders/, then each
  // plugin's folder); InputError naming file and line if it fails.
  virtual GLuint program(const std::vector<std::string>& files,
                         const std::string& defines = "") = 0;
  // A statistic the pass wants shown (nodes stored, overflow, sprites drawn...). What it holds
  // is its slots': scratch is declared as internal slots, which the graph's memory counts.
  virtual void report(const std::string& key, double value) = 0;
  // Ends the stage before (if any) and starts one named `name`: a timed run times each stage
  // on its own, shown as PASS/NAME under the pass (`--timings`, the bench).
  virtual void beginStage(const std::string& name) = 0;
  virtual RunKind runKind() const = 0;
};

class Pass {
 public:
  virtual ~Pass() = default;
  // The resource slots of this instance (formats may follow from its parameters): inputs,
  // outputs, and the internal scratch the graph allocates for it.
  virtual std::vector<SlotDecl> slots() const = 0;
  virtual void execute(PassContext& context) = 0;
  // Progressive passes say how far they are after a run; the rest are done in one.
  virtual Refinement refinement() const { return {}; }
};

// Registered by name: {.name = "splat", .doc = "...", .params = {...}, .create = ...}.
struct PassType {
  std::string name{};
  std::string doc{};
  std::vector<ParamDecl> params{};
  std::function<std::unique_ptr<Pass>(const ParamValues&)> create{};
};

}  // namespace dof
