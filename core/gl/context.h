#pragma once
// The OpenGL 4.5 core context everything renders in: headless through EGL (Mesa's surfaceless
// platform, else the EGL device platform of a GPU driver), or the viewer's GLFW window
// (apps/viewer/window_context.h), which derives from GlContext.
#include <memory>
#include <string>

namespace dof {

struct GlInfo {
  std::string renderer;
  std::string version;
  std::string vendor;
  bool software = false;  // llvmpipe/softpipe: GL_TIME_ELAPSED under-reports, time on the CPU
  int maxTextureSize = 0;
};

class GlContext {
 public:
  virtual ~GlContext() = default;
  const GlInfo& info() const { return info_; }

 protected:
  // Loads and records what the context is, and routes KHR_debug messages to stderr.
  void onCurrent(bool verbose);

 private:
  GlInfo info_;
};

// Throws std::runtime_error when neither EGL platform gives a 4.5 core context.
std::unique_ptr<GlContext> createHeadlessContext(bool verbose);

}  // namespace dof
