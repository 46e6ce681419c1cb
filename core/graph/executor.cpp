#include "graph/executor.h"

#include "base/error.h"

namespace dof {

ExecutionContext::ExecutionContext(std::string passName, glm::ivec2 size, const Camera& camera,
                                   GpuScene& scene, ShaderLibrary& shaders,
                                   std::vector<PassReport>& reports, RunKind runKind,
                                   FrameTimer* timer)
    : passName_(std::move(passName)),
      size_(size),
      camera_(camera),
      scene_(scene),
      shaders_(shaders),
      reports_(reports),
      runKind_(runKind),
      timer_(timer) {}

Resource& ExecutionContext::bound(const std::string& slot) const {
  auto it = slots_.find(slot);
  if (it == slots_.end() || !it->second)
    throw std::logic_error("pass '" + passName_ + "' asked for undeclared slot '" + slot + "'");
  return *it->second;
}

Resource& ExecutionContext::resource(const std::string& slot) {
  Resource& r = bound(slot);
  createPlanned(r);
  return r;
}

void ExecutionContext::resizeBuffer(const std::string& slot, size_t bytes) {
  resizeBufferResource(bound(slot), bytes);
}

void ExecutionContext::setTextureFormat(const std::string& slot, Format format) {
  Resource& r = bound(slot);
  if (r.format == format) return;
  const bool wasCreated = r.created();
  r = planTextureResource(format, r.width, r.height);
  if (wasCreated) createPlanned(r);
}

void ExecutionContext::resizeTexture(const std::string& slot, glm::ivec2 size) {
  if (size.x < 0 || size.y < 0 || (size.x == 0) != (size.y == 0))
    throw std::logic_error("pass '" + passName_ + "' sized '" + slot + "' " +
                           std::to_string(size.x) + "x" + std::to_string(size.y));
  resizeTextureResource(bound(slot), size);
}

GLuint ExecutionContext::program(const std::vector<std::string>& files,
                                 const std::string& defines) {
  return shaders_.program(files, defines);
}

void ExecutionContext::report(const std::string& key, double value) {
  for (auto& r : reports_)
    if (r.pass == passName_ && r.key == key) {
      r.value = value;
      return;
    }
  reports_.push_back({passName_, key, value});
}

void ExecutionContext::beginStage(const std::string& name) {
  endStage();
  if (timer_) openStage_ = timer_->begin(passName_, name);
}

void ExecutionContext::endStage() {
  if (timer_ && openStage_ >= 0) timer_->end(openStage_);
  openStage_ = -1;
}

GraphExecutor::GraphExecutor(CompiledGraph& graph, GpuScene& scene, ShaderLibrary& shaders,
                             const GlInfo& gl)
    : graph_(graph), scene_(scene), shaders_(shaders), gl_(gl) {}

void GraphExecutor::plan() {
  physical_.resize(graph_.physicalCount);
  views_.resize(graph_.resources.size());
  for (size_t v = 0; v < graph_.resources.size(); ++v) {
    const VirtualResource& r = graph_.resources[v];
    if (Resource* object = physical_[r.physical].get()) {
      // A second buffer sized as it runs: the object keeps the larger of their storages.
      object->keepsLarger = r.decl.sharesAtRun();
      // A texture of another format of the same texel size sees the storage through a view.
      if (r.decl.kind == ResourceKind::Texture2D && object->format != r.decl.allocationFormat()) {
        views_[v] = std::make_unique<Resource>(
            planTextureResource(r.decl.allocationFormat(), object->width, object->height,
                                object->levels, object->samples));
        views_[v]->viewOf = object;
      }
      continue;
    }
    physical_[r.physical] = std::make_unique<Resource>(
        r.decl.kind == ResourceKind::Texture2D
            ? planTextureResource(r.decl.allocationFormat(), r.width, r.height, r.decl.mipLevels,
                                  r.decl.samples)
            : planBufferResource(r.decl.kind, r.bytes));
  }
}

Resource& GraphExecutor::boundObject(int virtualIndex) {
  if (physical_.empty()) plan();
  if (Resource* view = views_.at(size_t(virtualIndex)).get()) return *view;
  return *physical_[graph_.resources.at(virtualIndex).physical];
}

Resource& GraphExecutor::resource(int virtualIndex) {
  Resource& r = boundObject(virtualIndex);
  createPlanned(r);
  return r;
}

bool GraphExecutor::created(int virtualIndex) const {
  if (physical_.empty()) return false;
  return physical_[graph_.resources.at(virtualIndex).physical]->created();
}

std::vector<int> GraphExecutor::passesToRun(RunKind kind) const {
  if (kind != RunKind::ProgressiveContinue) return graph_.order;
  // Continuing needs every earlier result intact: no resource may have been reused since.
  if (graph_.physicalCount != static_cast<int>(graph_.resources.size()))
    throw std::logic_error("a progressive run needs a graph compiled without memory reuse");
  // A pass reruns when it is unfinished or reads what a rerun pass writes.
  std::vector<bool> rerun(graph_.passes.size(), false);
  std::vector<int> run;
  for (int p : graph_.order) {
    const PassNode& node = graph_.passes[p];
    bool again = node.pass->refinement().unfinished();
    for (size_t s = 0; s < node.slots.size() && !again; ++s) {
      const int r = graph_.slotResource[p][s];
      again = node.slots[s].dir == SlotDir::Input && r >= 0 && rerun[graph_.resources[r].producer];
    }
    rerun[p] = again;
    if (again) run.push_back(p);
  }
  return run;
}

Refinement GraphExecutor::refinement() const {
  Refinement all;
  for (int p : graph_.order) {
    const Refinement r = graph_.passes[p].pass->refinement();
    all.done += r.done;
    all.total += r.total;
  }
  return all;
}

void GraphExecutor::execute(const Camera& camera, bool timed, RunKind kind) {
  if (physical_.empty()) plan();
  timings_.clear();
  FrameTimer timer(!gl_.software);
  for (int p : passesToRun(kind)) {
    PassNode& node = graph_.passes[p];
    // A pass' statistics are this run's: what it does not report now is not shown from the last.
    std::erase_if(reports_, [&](const PassReport& r) { return r.pass == node.name; });
    ExecutionContext context(node.name, node.size, camera, scene_, shaders_, reports_, kind,
                             timed ? &timer : nullptr);
    for (size_t s = 0; s < node.slots.size(); ++s) {
      Resource& object = boundObject(graph_.slotResource[p][s]);
      if (node.slots[s].dir != SlotDir::Input) object.uniformAlpha.reset();
      context.bind(node.slots[s].name, &object);
    }
    const int whole = timed ? timer.begin(node.name) : -1;
    try {
      node.pass->execute(context);
    } catch (const InputError& e) {
      throw InputError(graph_.file.path + ": pass '" + node.name + "': " + e.what());
    } catch (const std::exception& e) {
      throw std::runtime_error("pass '" + node.name + "' (" + node.type->name + "): " + e.what());
    }
    context.endStage();
    if (timed) timer.end(whole);
  }
  if (timed) timings_ = timer.finish();
}

MemoryEstimate GraphExecutor::estimate() {
  if (physical_.empty()) plan();
  MemoryEstimate e;
  // An object sized as its passes run is as large as the largest of them asks.
  std::vector<size_t> runSized(physical_.size(), 0);
  std::vector<bool> counted(physical_.size(), false);
  for (const auto& r : graph_.resources) {
    const glm::ivec2 size = graph_.passes[r.producer].size;
    if (r.decl.sizedAtRun()) {
      runSized[r.physical] = std::max(runSized[r.physical],
                                      r.decl.estimatePerPixel() * size_t(size.x) * size_t(size.y));
    } else if (!counted[r.physical]) {
      e.plannedBytes += physical_[r.physical]->bytes;
    }
    counted[r.physical] = true;
  }
  for (size_t bytes : runSized) e.runSizedBytes += bytes;
  return e;
}

MemoryReport GraphExecutor::memory() const {
  MemoryReport m;
  m.resources = static_cast<int>(graph_.resources.size());
  std::vector<bool> internal(physical_.size(), false);
  for (const auto& r : graph_.resources) {
    if (r.physical >= static_cast<int>(physical_.size()) || !physical_[r.physical]->created())
      continue;
    m.withoutReuseBytes += physical_[r.physical]->allocated;
    if (r.decl.dir == SlotDir::Internal) internal[r.physical] = true;
  }
  for (size_t i = 0; i < physical_.size(); ++i) {
    if (!physical_[i]->created()) continue;
    ++m.objects;
    m.allocatedBytes += physical_[i]->allocated;
    if (internal[i]) m.internalBytes += physical_[i]->allocated;
  }
  return m;
}

std::vector<PassMemory> GraphExecutor::passMemory() const {
  std::vector<PassMemory> passes;
  for (int p : graph_.order) {
    PassMemory m{graph_.passes[p].name};
    for (const auto& r : graph_.resources) {
      if (r.producer != p || r.physical >= static_cast<int>(physical_.size())) continue;
      const Resource& object = *physical_[r.physical];
      if (!object.created()) continue;
      (r.decl.dir == SlotDir::Internal ? m.internalBytes : m.outputBytes) += object.allocated;
    }
    passes.push_back(m);
  }
  return passes;
}

ImageF GraphExecutor::readOutput(size_t outputIndex) {
  return readTexture(resource(graph_.outputResource(outputIndex)));
}

namespace {

// A multisampled texture's samples resolved to one a texel (their mean; depth: one of them).
Resource resolved(const Resource& texture) {
  Resource one = createTextureResource(texture.format, texture.width, texture.height);
  const bool depth = texture.format == Format::Depth32F;
  const GlFramebuffer from = createFramebuffer(), to = createFramebuffer();
  const GLenum attachment = depth ? GL_DEPTH_ATTACHMENT : GL_COLOR_ATTACHMENT0;
  glNamedFramebufferTexture(from.id(), attachment, texture.texture.id(), 0);
  glNamedFramebufferTexture(to.id(), attachment, one.texture.id(), 0);
  glBlitNamedFramebuffer(from.id(), to.id(), 0, 0, texture.width, texture.height, 0, 0,
                         texture.width, texture.height,
                         depth ? GL_DEPTH_BUFFER_BIT : GL_COLOR_BUFFER_BIT, GL_NEAREST);
  return one;
}

}  // namespace

ImageF readTexture(const Resource& texture) {
  if (texture.kind != ResourceKind::Texture2D)
    throw std::logic_error("only textures can be read back as images");
  if (texture.samples > 1) return readTexture(resolved(texture));
  const int w = texture.width, h = texture.height;
  const size_t n = static_cast<size_t>(w) * h;
  std::vector<float> raw;
  int channels = 4;
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  switch (texture.format) {
    case Format::R32UI: {
      std::vector<uint32_t> u(n);
      glGetTextureImage(texture.texture.id(), 0, GL_RED_INTEGER, GL_UNSIGNED_INT,
                        static_cast<GLsizei>(n * 4), u.data());
      raw.assign(u.begin(), u.end());
      channels = 1;
      break;
    }
    case Format::Depth32F:
    case Format::R16F:
    case Format::R32F:
    case Format::RG16F:
    case Format::RG32F: {
      channels = texture.format == Format::RG32F || texture.format == Format::RG16F ? 2 : 1;
      raw.resize(n * channels);
      const GLenum format = texture.format == Format::Depth32F ? GL_DEPTH_COMPONENT
                            : channels == 2                    ? GL_RG
                                                               : GL_RED;
      glGetTextureImage(texture.texture.id(), 0, format, GL_FLOAT,
                        static_cast<GLsizei>(raw.size() * 4), raw.data());
      break;
    }
    default:
      raw.resize(n * 4);
      glGetTextureImage(texture.texture.id(), 0, GL_RGBA, GL_FLOAT,
                        static_cast<GLsizei>(raw.size() * 4), raw.data());
  }
  ImageF image{w, h, std::vector<float>(n * 4, 0.0f)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float* src = &raw[(static_cast<size_t>(h - 1 - y) * w + x) * channels];
      float* dst = image.at(x, y);
      if (channels == 4) {
        std::copy_n(src, 4, dst);
      } else if (channels == 2) {
        dst[0] = src[0];
        dst[1] = src[1];
        dst[3] = 1.0f;
      } else {
        dst[0] = dst[1] = dst[2] = src[0];
        dst[3] = 1.0f;
      }
    }
  return image;
}

void uploadTexture(Resource& texture, const ImageF& image) {
  if (image.width != texture.width || image.height != texture.height)
    throw std::logic_error("uploadTexture: image size differs from the texture's");
  const int w = image.width, h = image.height;
  const size_t n = static_cast<size_t>(w) * h;
  std::vector<float> rgba(n * 4);
  for (int y = 0; y < h; ++y)
    std::copy_n(image.at(0, h - 1 - y), static_cast<size_t>(w) * 4,
                &rgba[static_cast<size_t>(y) * w * 4]);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  switch (texture.format) {
    case Format::R32UI: {
      std::vector<uint32_t> u(n);
      for (size_t i = 0; i < n; ++i) u[i] = static_cast<uint32_t>(rgba[i * 4]);
      glTextureSubImage2D(texture.texture.id(), 0, 0, 0, w, h, GL_RED_INTEGER, GL_UNSIGNED_INT,
                          u.data());
      break;
    }
    case Format::Depth32F:
    case Format::R16F:
    case Format::R32F: {
      std::vector<float> r(n);
      for (size_t i = 0; i < n; ++i) r[i] = rgba[i * 4];
      glTextureSubImage2D(texture.texture.id(), 0, 0, 0, w, h,
                          texture.format == Format::Depth32F ? GL_DEPTH_COMPONENT : GL_RED,
                          GL_FLOAT, r.data());
      break;
    }
    case Format::RG16F:
    case Format::RG32F: {
      std::vector<float> rg(n * 2);
      for (size_t i = 0; i < n; ++i) {
        rg[i * 2] = rgba[i * 4];
        rg[i * 2 + 1] = rgba[i * 4 + 1];
      }
      glTextureSubImage2D(texture.texture.id(), 0, 0, 0, w, h, GL_RG, GL_FLOAT, rg.data());
      break;
    }
    default:
      glTextureSubImage2D(texture.texture.id(), 0, 0, 0, w, h, GL_RGBA, GL_FLOAT, rgba.data());
  }
}

}  // namespace dof
