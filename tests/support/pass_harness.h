#pragma once
// The one-pass harness: create one pass by type and params, fill its input slots from host
// data, run it alone, and read its outputs back.
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "gl/shader.h"
#include "graph/executor.h"
#include "graph/registry.h"
#include "scene/gpu_scene.h"

namespace dof::test {

class PassHarness {
 public:
  // `scene` may be empty: passes that do not draw the scene never look at it. `plugins` are
  // loaded first, so `type` may be a plugin's (their shader folders join the search path).
  PassHarness(const std::string& type, const nlohmann::json& params, glm::ivec2 size,
              Scene scene = {}, Background background = {},
              const std::vector<std::string>& plugins = {});

  // Input textures: sized like the image. Input buffers: bytes as given.
  void setTexture(const std::string& slot, const ImageF& image);
  void setTexture(const std::string& slot, Format format, const ImageF& image);
  void setBuffer(const std::string& slot, const void* data, size_t bytes);
  // Binds another harness' resource as-is (no copy): chains passes, r32ui heads intact.
  void share(const std::string& slot, Resource& resource);
  Camera& camera() { return camera_; }

  // Every buffer the pass sizes itself gets `bytes` more, filled with a pattern that
  // guardIntact checks: nothing may be written past what the pass asked for.
  void guardBuffers(size_t bytes) { guardBytes_ = bytes; }
  bool guardIntact(const std::string& slot);

  void run();
  ImageF texture(const std::string& slot);
  std::vector<uint8_t> buffer(const std::string& slot);
  Resource& resource(const std::string& slot);
  double report(const std::string& key) const;  // NaN where the pass reported nothing

 private:
  const SlotDecl& decl(const std::string& slot) const;

  PassRegistry registry_;
  std::unique_ptr<Pass> pass_;
  std::vector<SlotDecl> slots_;
  glm::ivec2 size_;
  Scene scene_;
  std::unique_ptr<GpuScene> gpuScene_;
  ShaderLibrary shaders_;
  Camera camera_;
  std::map<std::string, Resource> resources_;
  std::map<std::string, Resource*> shared_;
  std::vector<PassReport> reports_;
  size_t guardBytes_ = 0;
};

}  // namespace dof::test
