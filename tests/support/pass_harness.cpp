#include "pass_harness.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "gl_environment.h"
#include "graph/plugin_loader.h"

namespace dof::test {

PassHarness::PassHarness(const std::string& type, const nlohmann::json& params, glm::ivec2 size,
                         Scene scene, Background background,
                         const std::vector<std::string>& plugins)
    : registry_(PassRegistry::withBuiltins()),
      size_(size),
      scene_(std::move(scene)),
      shaders_(ShaderLibrary::defaultDirectory()) {
  gl();
  loadPlugins(plugins, registry_, {"test", type, ""});
  for (const auto& directory : registry_.shaderDirectories()) shaders_.addDirectory(directory);
  const PassType* t = registry_.find(type);
  if (!t) throw std::runtime_error("no pass type " + type);
  pass_ = t->create(checkParams(t->params, params, {"test", type, ""}));
  slots_ = pass_->slots();
  gpuScene_ = std::make_unique<GpuScene>(scene_, background, shaders_);
  // Outputs and internal slots planned as the graph plans them, created on first use.
  for (const auto& s : slots_) {
    if (s.dir == SlotDir::Input) continue;
    if (s.kind == ResourceKind::Texture2D) {
      const glm::ivec2 extent = s.textureSize.extent(size);
      resources_.emplace(s.name, planTextureResource(s.allocationFormat(), extent.x, extent.y,
                                                     s.mipLevels, s.samples));
    } else {
      resources_.emplace(s.name, planBufferResource(s.kind, s.bufferSize.bytesFor(size)));
    }
  }
}

const SlotDecl& PassHarness::decl(const std::string& slot) const {
  for (const auto& s : slots_)
    if (s.name == slot) return s;
  throw std::runtime_error("no slot " + slot);
}

void PassHarness::setTexture(const std::string& slot, const ImageF& image) {
  const Format f = decl(slot).format == Format::Any ? Format::RGBA32F : decl(slot).format;
  setTexture(slot, f, image);
}

void PassHarness::setTexture(const std::string& slot, Format format, const ImageF& image) {
  decl(slot);
  Resource r = createTextureResource(format, image.width, image.height);
  uploadTexture(r, image);
  resources_.insert_or_assign(slot, std::move(r));
}

void PassHarness::setBuffer(const std::string& slot, const void* data, size_t bytes) {
  Resource r = createBufferResource(decl(slot).kind, bytes);
  glNamedBufferSubData(r.buffer.id(), 0, static_cast<GLsizeiptr>(bytes), data);
  resources_.insert_or_assign(slot, std::move(r));
}

void PassHarness::share(const std::string& slot, Resource& resource) {
  decl(slot);
  shared_[slot] = &resource;
}

namespace {
constexpr uint8_t kGuardByte = 0xA5;

// The executor's context, but a buffer the pass sizes gets a guard region after it.
class GuardedContext : public ExecutionContext {
 public:
  GuardedContext(size_t guard, glm::ivec2 size, const Camera& camera, GpuScene& scene,
                 ShaderLibrary& shaders, std::vector<PassReport>& reports)
      : ExecutionContext("harness", size, camera, scene, shaders, reports), guard_(guard) {}

  void resizeBuffer(const std::string& slot, size_t bytes) override {
    ExecutionContext::resizeBuffer(slot, bytes + guard_);
    Resource& r = resource(slot);
    if (guard_) {
      const std::vector<uint8_t> pattern(guard_, kGuardByte);
      glNamedBufferSubData(r.buffer.id(), GLintptr(bytes), GLsizeiptr(guard_), pattern.data());
    }
    r.bytes = bytes;  // the pass sees what it asked for
  }

 private:
  size_t guard_;
};
}  // namespace

bool PassHarness::guardIntact(const std::string& slot) {
  const Resource& r = resource(slot);
  std::vector<uint8_t> guard(guardBytes_);
  glGetNamedBufferSubData(r.buffer.id(), GLintptr(r.bytes), GLsizeiptr(guardBytes_), guard.data());
  return std::all_of(guard.begin(), guard.end(), [](uint8_t b) { return b == kGuardByte; });
}

void PassHarness::run() {
  GuardedContext context(guardBytes_, size_, camera_, *gpuScene_, shaders_, reports_);
  for (const auto& s : slots_) {
    if (auto sh = shared_.find(s.name); sh != shared_.end()) {
      context.bind(s.name, sh->second);
      continue;
    }
    auto it = resources_.find(s.name);
    if (it == resources_.end()) throw std::runtime_error("input slot " + s.name + " was not set");
    if (s.dir != SlotDir::Input) it->second.uniformAlpha.reset();  // as the executor does
    context.bind(s.name, &it->second);
  }
  pass_->execute(context);
  glFinish();
}

Resource& PassHarness::resource(const std::string& slot) {
  Resource& r = resources_.at(slot);
  createPlanned(r);
  return r;
}

ImageF PassHarness::texture(const std::string& slot) {
  return readTexture(resource(slot));
}

std::vector<uint8_t> PassHarness::buffer(const std::string& slot) {
  const Resource& r = resource(slot);
  std::vector<uint8_t> bytes(r.bytes);
  if (!bytes.empty())
    glGetNamedBufferSubData(r.buffer.id(), 0, static_cast<GLsizeiptr>(bytes.size()), bytes.data());
  return bytes;
}

double PassHarness::report(const std::string& key) const {
  for (const auto& r : reports_)
    if (r.key == key) return r.value;
  return std::nan("");
}

}  // namespace dof::test
