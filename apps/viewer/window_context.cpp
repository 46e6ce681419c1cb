// The GLFW window context: the viewer's, the same GL 4.5 core code path as the headless one.
#include <GLFW/glfw3.h>

#include <stdexcept>
#include <string>

#include "window_context.h"

namespace dof {
namespace {

// GLFW's own words for its last error ("X11: The DISPLAY environment variable is missing").
std::string glfwReason() {
  const char* description = nullptr;
  glfwGetError(&description);
  return description ? std::string(": ") + description : "";
}

class GlfwContext : public WindowContext {
 public:
  GlfwContext(int width, int height, const std::string& title, bool visible, bool verbose) {
    if (!glfwInit())
      throw std::runtime_error("GLFW could not start" + glfwReason() +
                               " (no display? xvfb-run -a gives a virtual one)");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, GLFW_TRUE);
    glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!window_) {
      const std::string reason = glfwReason();
      glfwTerminate();
      throw std::runtime_error("GLFW could not open an OpenGL 4.5 core window" + reason);
    }
    glfwMakeContextCurrent(window_);
    onCurrent(verbose);
  }
  ~GlfwContext() override {
    glfwDestroyWindow(window_);
    glfwTerminate();
  }
  GLFWwindow* window() const override { return window_; }

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace

std::unique_ptr<WindowContext> createWindowContext(int width, int height, const std::string& title,
                                                   bool visible, bool verbose) {
  return std::make_unique<GlfwContext>(width, height, title, visible, verbose);
}

}  // namespace dof
