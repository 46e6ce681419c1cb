#pragma once
// A GLFW window with its OpenGL 4.5 core context current: graphs render in it exactly as in the
// headless context. Only the viewer links GLFW.
#include <memory>
#include <string>

#include "gl/context.h"

struct GLFWwindow;  // GLFW's, at global scope as glfw3.h declares it

namespace dof {

class WindowContext : public GlContext {
 public:
  virtual GLFWwindow* window() const = 0;
};

// Throws std::runtime_error where there is no display or no 4.5 core context.
std::unique_ptr<WindowContext> createWindowContext(int width, int height, const std::string& title,
                                                   bool visible, bool verbose);

}  // namespace dof
