// The viewer's picture: the texture shown, the overlay, the title and the screenshots.
#include "viewer_app.h"

#include <iostream>

#include "base/text.h"
#include "image/image_io.h"
#include "title.h"

namespace dof::viewer {
namespace {

// 8-bit RGBA rows in the other order: top-down to GL's bottom-up, and back.
std::vector<uint8_t> flippedRows(const std::vector<uint8_t>& rgba, int width, int height) {
  std::vector<uint8_t> flipped(rgba.size());
  const size_t row = static_cast<size_t>(width) * 4;
  for (int y = 0; y < height; ++y)
    std::copy_n(&rgba[static_cast<size_t>(height - 1 - y) * row], row, &flipped[y * row]);
  return flipped;
}

}  // namespace

void Viewer::showResource(size_t index) {
  shown_ = index;
  refreshDisplay();
  std::cout << "showing " << views_[shown_].name << ": " << display_.legend << std::endl;
}

void Viewer::refreshDisplay() {
  const ViewableTexture& view = views_[shown_];
  if (!renderer_->executor().created(view.resource)) {
    // Scratch this frame did not need (no sharp pixel to multisample, no pyramid level).
    const ImageF grey{1, 1, {0.2f, 0.2f, 0.2f, 1.0f}};
    show({grey, "not created: nothing this frame needed it", 0.0, 0.0});
    return;
  }
  const Resource& texture = renderer_->executor().resource(view.resource);
  const ImageF values = readTexture(texture);
  show(displayTexture(view.image ? renderer_->cropped(values) : values, texture.format,
                      view.output));
}

void Viewer::show(TextureDisplay display) {
  display_ = std::move(display);
  const int w = display_.image.width, h = display_.image.height;
  if (displaySize_ != glm::ivec2(w, h)) {
    displayTexture_ = createTexture2D(GL_RGBA8, w, h);
    displaySize_ = {w, h};
  }
  const std::vector<uint8_t> flipped = flippedRows(encodeSrgb8(display_.image), w, h);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTextureSubImage2D(displayTexture_.id(), 0, 0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE,
                      flipped.data());
  updateTitle();
}

glm::ivec2 Viewer::framebufferSize() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_->window(), &w, &h);
  return {w, h};
}

glm::dvec2 Viewer::toImage(glm::dvec2 window, glm::ivec2 size) const {
  int ww = 0, wh = 0;
  glfwGetWindowSize(window_->window(), &ww, &wh);
  return window * glm::dvec2(size) / glm::dvec2(std::max(ww, 1), std::max(wh, 1));
}

glm::ivec2 Viewer::pixelUnder(glm::dvec2 cursor, glm::ivec2 size) const {
  return glm::clamp(glm::ivec2(glm::floor(toImage(cursor, size))), glm::ivec2(0), size - 1);
}

void Viewer::drawFrame() {
  const glm::ivec2 fb = framebufferSize();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, fb.x, fb.y);
  const GLuint program = viewerShaders_.program({"include/fullscreen.vert", "viewer/image.frag"});
  glProgramUniform2f(program, glGetUniformLocation(program, "u_framebuffer"), float(fb.x),
                     float(fb.y));
  glUseProgram(program);
  glBindTextureUnit(0, displayTexture_.id());
  drawFullscreenTriangle();
  const float scale = std::max(1.0f, std::floor(float(fb.x) / 400.0f));
  if (help_) {
    std::vector<std::string> lines;
    // The keys, then what the scene holds (meshes, materials, lights...).
    std::istringstream help(controlsHelp("\t") +
                            (renderer_ ? describeScene(renderer_->scene()) : std::string()));
    for (std::string line; std::getline(help, line);) lines.push_back(line);
    overlay_.draw(lines, {255, 255, 255, 255}, Overlay::Corner::TopLeft, fb, scale);
  }
  if (!error_.empty())
    overlay_.draw({error_, "(showing the last good result)"}, {255, 120, 90, 255},
                  Overlay::Corner::BottomLeft, fb, scale);
}

void Viewer::saveWindow(const std::string& path) {
  const glm::ivec2 fb = framebufferSize();
  std::vector<uint8_t> pixels(static_cast<size_t>(fb.x) * fb.y * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, fb.x, fb.y, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  std::vector<uint8_t> topDown = flippedRows(pixels, fb.x, fb.y);
  for (size_t i = 3; i < topDown.size(); i += 4) topDown[i] = 255;  // a window is opaque
  writePng8(path, fb.x, fb.y, topDown);
  std::cout << "saved " << path << std::endl;
}

void Viewer::saveShown() {
  std::string base = renderer_->graph().file.name + "-" + views_[shown_].name;
  std::replace(base.begin(), base.end(), '.', '_');
  std::string path;
  for (int i = 1; path.empty() || std::filesystem::exists(path); ++i)
    path = base + "-" + std::to_string(i) + ".png";
  writeImage(path, display_.image);
  std::cout << "saved " << path << " (" << views_[shown_].name << ")" << std::endl;
}

void Viewer::setError(const std::string& message) {
  error_ = message;
  std::cerr << "dofgraph: " << message << std::endl;
  updateTitle();
}

void Viewer::updateTitle() {
  if (!renderer_) return;
  TitleParts parts;
  parts.graph = renderer_->graph().file.name;
  parts.camera = camera_;
  parts.shown = views_[shown_].name;
  parts.legend = display_.legend;
  parts.timings = renderer_->executor().timings();
  parts.allocatedBytes = renderer_->executor().memory().allocatedBytes;
  parts.refinement = renderer_->executor().refinement();
  parts.shot = shotTitle();
  parts.error = error_;
  glfwSetWindowTitle(window_->window(), viewerTitle(parts).c_str());
}

}  // namespace dof::viewer
