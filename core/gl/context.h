#pragma once
// The OpenGL 4.5 core context everything renders in: headless through EGL (an EGL device, a
// GPU's before a software one: gl/egl_devices.h; else Mesa's surfaceless platform), or the
// viewer's GLFW window (apps/viewer/window_context.h), which derives from GlContext.
#include <memory>
#include <optional>
#include <string>

namespace dof {

struct GlInfo {
  std::string renderer;
  std::string version;
  std::string vendor;
  bool software = false;  // llvmpipe/softpipe: GL_TIME_ELAPSED under-reports, time on the CPU
  int maxTextureSize = 0;
  int eglDevice = -1;  // the EGL device it runs on; -1: none named (surfaceless, or a window)
  // Video memory free when the context was made, where the implementation says
  // (GL_NVX_gpu_memory_info, GL_ATI_meminfo); 0 where it does not (llvmpipe, a window).
  size_t freeMemoryBytes = 0;
};

class GlContext {
 public:
  virtual ~GlContext() = default;
  const GlInfo& info() const { return info_; }
  // A context is current on one thread at a time: a caller on another thread (the Python
  // module's, with the GIL released) makes it current there first and lets it go after.
  virtual void makeCurrent() const {}
  virtual void release() const {}

 protected:
  // Loads and records what the context is, and routes KHR_debug messages to stderr.
  void onCurrent(bool verbose, int eglDevice = -1);

 private:
  GlInfo info_;
};

// On EGL device `device` (else DOFGRAPH_EGL_DEVICE's, else the preferred one: hardware first).
// Throws InputError for a device this machine does not list, std::runtime_error when no EGL
// platform gives a 4.5 core context.
std::unique_ptr<GlContext> createHeadlessContext(bool verbose,
                                                 std::optional<int> device = std::nullopt);

}  // namespace dof
