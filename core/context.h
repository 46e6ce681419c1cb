#pragma once
// The OpenGL 4.5 core context everything renders in: headless through EGL (Mesa's surfaceless
// platform, else the EGL device platform of a GPU driver), or a GLFW window for the viewer.
#include <memory>
#include <string>

struct GLFWwindow;  // GLFW's, at global scope as glfw3.h declares it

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

// A GLFW window with its 4.5 core context current: graphs render in it exactly as headless.
class WindowContext : public GlContext {
 public:
  virtual GLFWwindow* window() const = 0;
};

// Throws std::runtime_error where there is no display or no 4.5 core context.
std::unique_ptr<WindowContext> createWindowContext(int width, int height, const std::string& title,
                                                   bool visible, bool verbose);

}  // namespace dof
