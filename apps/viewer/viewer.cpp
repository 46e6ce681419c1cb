// `dofgraph view`: the window, its callbacks and the frame loop.
#include "viewer_app.h"

#include <iostream>

#include "base/error.h"
#include "image/image_io.h"

namespace dof::viewer {

Viewer::Viewer(ViewOptions options)
    : options_(std::move(options)),
      viewerShaders_(ShaderLibrary::defaultDirectory()),
      overlay_(viewerShaders_) {
  if (!options_.screenshot.empty() && !isPngPath(options_.screenshot))
    throw InputError("--screenshot " + options_.screenshot + ": the screenshot is a .png");
  if (!options_.eventsPath.empty()) script_ = readEventScript(options_.eventsPath);
  options_.request.keepIntermediates = true;  // every texture stays readable for Tab
  options_.request.sceneCache = &sceneCache_;
  const glm::ivec2 size = options_.request.size;
  try {
    window_ = createWindowContext(size.x, size.y, "dofgraph view", true, options_.verbose);
  } catch (const std::runtime_error& e) {
    throw NoDisplayError(std::string("view needs a display: ") + e.what());
  }
  GLFWwindow* w = window_->window();
  glfwSetWindowUserPointer(w, this);
  glfwSetCharCallback(w, [](GLFWwindow* win, unsigned c) { of(win).onCharacter(c); });
  glfwSetKeyCallback(w, [](GLFWwindow* win, int key, int, int action, int mods) {
    of(win).onKey(key, action, mods);
  });
  glfwSetMouseButtonCallback(w, [](GLFWwindow* win, int button, int action, int mods) {
    of(win).onMouseButton(button, action, mods);
  });
  glfwSetCursorPosCallback(w, [](GLFWwindow* win, double x, double y) {
    of(win).onCursor({x, y});
  });
  glfwSetScrollCallback(w, [](GLFWwindow* win, double, double dy) { of(win).onScroll(dy); });
  glDisable(GL_DITHER);  // the window shows the 8-bit picture exactly
  loadShot();
  reload(true);
}

int Viewer::run() {
  GLFWwindow* w = window_->window();
  int frame = 0;
  while (!quit_ && !glfwWindowShouldClose(w)) {
    if (dirty_ || refining() || scripted() || shotPlaying())
      glfwPollEvents();
    else
      glfwWaitEventsTimeout(kFilePollSeconds);
    if (scripted()) playScript();
    checkFiles();
    advanceShot();
    renderIfDue();
    drawFrame();
    for (const auto& path : screenshots_) saveWindow(path);
    screenshots_.clear();
    glfwSwapBuffers(w);
    if (++frame == options_.frames) break;
  }
  if (!options_.screenshot.empty()) {
    drawFrame();
    saveWindow(options_.screenshot);
  }
  std::cout << frame << " frames, " << runs_ << " graph runs";
  if (previewRuns_) std::cout << " (" << previewRuns_ << " at preview size)";
  std::cout << std::endl;
  return 0;
}

int runViewer(ViewOptions options) {
  Viewer viewer(std::move(options));
  return viewer.run();
}

}  // namespace dof::viewer
