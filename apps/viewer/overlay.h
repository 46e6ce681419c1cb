#pragma once
// Text over the picture (help, a broken edit's message), in stb_easy_font's vector font on a
// dark box, drawn straight into the window's framebuffer.
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "gl/gl.h"
#include "gl/shader.h"

namespace dof::viewer {

class Overlay {
 public:
  enum class Corner { TopLeft, BottomLeft };

  explicit Overlay(ShaderLibrary& shaders) : shaders_(shaders) {}

  // Lines wrap at the framebuffer's width; `scale` 2 doubles the font's 7-pixel letters. A
  // tab splits a line in two columns, the second aligned over all lines.
  void draw(const std::vector<std::string>& lines, glm::u8vec4 colour, Corner corner,
            glm::ivec2 framebuffer, float scale);

 private:
  ShaderLibrary& shaders_;
  GlBuffer vertices_;
  size_t capacity_ = 0;
};

}  // namespace dof::viewer
