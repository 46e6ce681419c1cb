#include "viewer.h"

#include <GLFW/glfw3.h>

#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <thread>

#include "camera_controls.h"
#include "error.h"
#include "event_script.h"
#include "file_watcher.h"
#include "lens_uniforms.h"
#include "overlay.h"
#include "resource_view.h"
#include "text.h"
#include "title.h"

namespace dof::viewer {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kFilePollSeconds = 0.25;
constexpr double kWaitFileSeconds = 60.0;
constexpr double kOrbitRadPerPixel = 0.008;

// 8-bit RGBA rows in the other order: top-down to GL's bottom-up, and back.
std::vector<uint8_t> flippedRows(const std::vector<uint8_t>& rgba, int width, int height) {
  std::vector<uint8_t> flipped(rgba.size());
  const size_t row = static_cast<size_t>(width) * 4;
  for (int y = 0; y < height; ++y)
    std::copy_n(&rgba[static_cast<size_t>(height - 1 - y) * row], row, &flipped[y * row]);
  return flipped;
}

std::string fixed(double v, int decimals) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(decimals) << v;
  return s.str();
}

// Which camera fields the mouse and keys changed: those keep their value through a reload,
// the others follow the graph file.
struct CameraEdits {
  bool placement = false;
  bool fNumber = false;
  bool focalLength = false;
  bool focus = false;
  bool blades = false;

  Camera merge(Camera file, const Camera& edited) const {
    if (placement) {
      file.position = edited.position;
      file.target = edited.target;
      file.up = edited.up;
    }
    if (fNumber) file.fNumber = edited.fNumber;
    if (focalLength) file.focalLengthMm = edited.focalLengthMm;
    if (focus) file.focusDistanceM = edited.focusDistanceM;
    if (blades) file.apertureBlades = edited.apertureBlades;
    return file;
  }
};

class Viewer {
 public:
  explicit Viewer(ViewOptions options);
  int run();

 private:
  // Input, from GLFW's callbacks and from the script alike.
  void onCharacter(unsigned codepoint);
  void onKey(int key, int action, int mods);
  void onMouseButton(int button, int action, int mods);
  void onCursor(glm::dvec2 position);
  void onScroll(double steps);
  void perform(Action action);
  void focusAt(glm::dvec2 cursor);
  void cameraChanged(const Camera& camera, const std::string& what);
  void playScript();
  bool scripted() const { return next_ < script_.size() || waitFrames_ > 0; }
  static Viewer& of(GLFWwindow* window) {
    return *static_cast<Viewer*>(glfwGetWindowUserPointer(window));
  }

  // Graph and picture.
  void reload(bool firstTime);
  void watchFiles(const Renderer* failed);
  void checkFiles();
  void renderIfDue();
  // A progressive pass has more to add to what is shown (a preview shows nothing to add to).
  bool refining() const;
  bool previewDue() const;
  double runMilliseconds() const;
  // False where no preview can be built: the full size renders instead.
  bool renderPreview();
  void showResource(size_t index);
  void refreshDisplay();
  void show(TextureDisplay display);
  void drawFrame();
  void saveWindow(const std::string& path);
  void saveShown();
  void setError(const std::string& message);
  void updateTitle();
  glm::ivec2 framebufferSize() const;
  // A window position (or move) in the pixels of an image `size` big stretched over it.
  glm::dvec2 toImage(glm::dvec2 window, glm::ivec2 size) const;
  // The pixel under the cursor of such an image.
  glm::ivec2 pixelUnder(glm::dvec2 cursor, glm::ivec2 size) const;

  ViewOptions options_;
  std::vector<ScriptEvent> script_;
  size_t next_ = 0;
  int waitFrames_ = 0;
  Clock::time_point waitFileSince_{};

  std::unique_ptr<WindowContext> window_;
  ShaderLibrary viewerShaders_;
  Overlay overlay_;
  std::unique_ptr<Renderer> renderer_;
  Camera fileCamera_;
  Camera camera_;
  CameraEdits edits_;
  bool dirty_ = false;
  int runs_ = 0;  // graph runs, to show that an unchanged frame costs none
  int previewRuns_ = 0;
  double lastRunMs_ = 0.0;  // the last full-size run

  // While a drag is held and a full run is slow, the same graph at half the size follows the
  // mouse; the full size renders on release.
  std::unique_ptr<Renderer> preview_;
  bool previewFailed_ = false;
  bool previewShown_ = false;

  std::vector<ViewableTexture> views_;
  size_t shown_ = 0;
  TextureDisplay display_;
  GlTexture displayTexture_;
  glm::ivec2 displaySize_{0};

  FileWatcher watcher_;
  std::string scenePath_;  // the scene's file, where it is not a built-in one
  SceneCache sceneCache_;  // a graph or shader edit keeps the loaded scene
  Clock::time_point lastPoll_{};
  std::string error_;
  bool help_ = false;
  bool quit_ = false;
  std::vector<std::string> screenshots_;  // due once this frame is drawn

  glm::dvec2 cursor_{0.0};
  int dragButton_ = -1;
  bool dragPans_ = false;
};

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
  reload(true);
}

int Viewer::run() {
  GLFWwindow* w = window_->window();
  int frame = 0;
  while (!quit_ && !glfwWindowShouldClose(w)) {
    if (dirty_ || refining() || scripted())
      glfwPollEvents();
    else
      glfwWaitEventsTimeout(kFilePollSeconds);
    if (scripted()) playScript();
    checkFiles();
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

// ---- input ----

void Viewer::onCharacter(unsigned codepoint) {
  if (const auto action = actionForCharacter(codepoint)) perform(*action);
}

void Viewer::onKey(int key, int action, int mods) {
  if (action == GLFW_RELEASE) return;
  if (const auto a = actionForKey(key, mods)) perform(*a);
}

void Viewer::onMouseButton(int button, int action, int mods) {
  if (action == GLFW_RELEASE) {
    if (button != dragButton_) return;
    dragButton_ = -1;
    if (previewShown_) dirty_ = true;  // the full size, where the drag ended
    return;
  }
  if (button == GLFW_MOUSE_BUTTON_RIGHT) {
    focusAt(cursor_);
  } else if (button == GLFW_MOUSE_BUTTON_LEFT || button == GLFW_MOUSE_BUTTON_MIDDLE) {
    dragButton_ = button;
    dragPans_ = button == GLFW_MOUSE_BUTTON_MIDDLE || (mods & GLFW_MOD_SHIFT);
  }
}

void Viewer::onCursor(glm::dvec2 position) {
  const glm::dvec2 delta = position - cursor_;
  cursor_ = position;
  if (dragButton_ < 0 || delta == glm::dvec2(0.0)) return;
  edits_.placement = true;
  if (dragPans_) {
    const glm::ivec2 size = options_.request.size;
    cameraChanged(pan(camera_, toImage(delta, size), size), "");
  } else {
    cameraChanged(orbit(camera_, -delta.x * kOrbitRadPerPixel, delta.y * kOrbitRadPerPixel), "");
  }
}

void Viewer::onScroll(double steps) {
  edits_.placement = true;
  cameraChanged(dolly(camera_, steps), "");
}

void Viewer::perform(Action action) {
  Camera c = camera_;
  switch (action) {
    case Action::FocusAtCursor:
      return focusAt(cursor_);
    case Action::FNumberDown:
    case Action::FNumberUp:
      c.fNumber = stepFNumber(c.fNumber, action == Action::FNumberUp ? 1 : -1);
      edits_.fNumber = true;
      return cameraChanged(c, "f/" + formatNumber(c.fNumber));
    case Action::FocalLengthDown:
    case Action::FocalLengthUp:
      c.focalLengthMm = stepFocalLength(c.focalLengthMm, action == Action::FocalLengthUp ? 1 : -1);
      edits_.focalLength = true;
      return cameraChanged(c, "focal length " + formatNumber(c.focalLengthMm) + " mm");
    case Action::CycleBlades:
      c.apertureBlades = nextBlades(c.apertureBlades);
      edits_.blades = true;
      return cameraChanged(c, "aperture blades " + std::to_string(c.apertureBlades) +
                                  (c.apertureBlades == 0 ? " (a circle)" : ""));
    case Action::NextResource:
      return showResource((shown_ + 1) % views_.size());
    case Action::PreviousResource:
      return showResource((shown_ + views_.size() - 1) % views_.size());
    case Action::SavePng:
      return saveShown();
    case Action::ToggleHelp:
      help_ = !help_;
      if (help_) std::cout << controlsHelp() << std::flush;
      return;
    case Action::Reset:
      edits_ = {};
      return cameraChanged(fileCamera_, "camera reset to the graph file's");
    case Action::Quit:
      quit_ = true;
      return;
  }
}

void Viewer::cameraChanged(const Camera& camera, const std::string& what) {
  camera_ = camera;
  dirty_ = true;
  if (!what.empty()) std::cout << what << std::endl;
  updateTitle();
}

// The depth under the cursor, from the graph's planar depth (an r32f linear_depth) where it
// has one, else from a depth buffer.
void Viewer::focusAt(glm::dvec2 cursor) {
  const CompiledGraph& graph = renderer_->graph();
  const VirtualResource* linear = nullptr;
  const VirtualResource* buffer = nullptr;
  for (const auto& v : views_) {
    const VirtualResource& r = graph.resources[v.resource];
    if (!linear && r.decl.format == Format::R32F && r.decl.name == "linear_depth") linear = &r;
    if (!buffer && r.decl.format == Format::Depth32F) buffer = &r;
  }
  const VirtualResource* source = linear ? linear : buffer;
  if (!source) {
    std::cout << "focus: this graph has no depth to read (no linear_depth or depth texture)"
              << std::endl;
    return;
  }
  const int index = static_cast<int>(source - graph.resources.data());
  const Resource& texture = renderer_->executor().resource(index);
  const glm::ivec2 p = pixelUnder(cursor, {texture.width, texture.height});
  float value = 0.0f;
  glGetTextureSubImage(texture.texture.id(), 0, p.x, texture.height - 1 - p.y, 0, 1, 1, 1,
                       source == linear ? GL_RED : GL_DEPTH_COMPONENT, GL_FLOAT, sizeof(value),
                       &value);
  const Camera& rendered = renderer_->camera();
  const bool sky = source == linear ? !(value < kSkyDepth) : value <= 0.0f;
  const double depth =
      sky ? rendered.farM
          : (source == linear ? double(value) : linearDepthFromWindow(rendered, value));
  Camera c = camera_;
  c.focusDistanceM = depth;
  edits_.focus = true;
  cameraChanged(c, "focus " + formatNumber(depth) + " m (" +
                       (sky ? "nothing there: far plane, " : "") + source->name(graph.passes) +
                       " at " + std::to_string(p.x) + "," + std::to_string(p.y) + ")");
}

void Viewer::playScript() {
  if (waitFrames_ > 0) {
    --waitFrames_;
    return;
  }
  while (next_ < script_.size()) {
    const ScriptEvent& e = script_[next_];
    using T = ScriptEvent::Type;
    if (e.type == T::WaitFile && !std::filesystem::exists(e.path)) {
      if (waitFileSince_ == Clock::time_point{}) waitFileSince_ = Clock::now();
      if (std::chrono::duration<double>(Clock::now() - waitFileSince_).count() > kWaitFileSeconds)
        throw InputError(options_.eventsPath + ":" + std::to_string(e.line) + ": " + e.path +
                         " did not appear within " + formatNumber(kWaitFileSeconds) + " s");
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      return;
    }
    ++next_;
    switch (e.type) {
      case T::Wait:
        if (e.frames == 0) continue;
        waitFrames_ = e.frames - 1;
        return;
      case T::Move:
        onCursor(e.from);
        break;
      case T::Click:
      case T::Drag: {
        const int mods = e.shift ? GLFW_MOD_SHIFT : 0;
        onCursor(e.from);
        onMouseButton(e.button, GLFW_PRESS, mods);
        if (e.type == T::Drag) onCursor(e.to);
        onMouseButton(e.button, GLFW_RELEASE, mods);
        break;
      }
      case T::Press:
      case T::Release:
        onCursor(e.from);
        onMouseButton(e.button, e.type == T::Press ? GLFW_PRESS : GLFW_RELEASE,
                      e.shift ? GLFW_MOD_SHIFT : 0);
        break;
      case T::Scroll:
        onScroll(e.steps);
        break;
      case T::Key:
        perform(e.action);
        break;
      case T::Screenshot:
        screenshots_.push_back(e.path);
        break;
      case T::WaitFile:
        waitFileSince_ = {};
        break;
      case T::Quit:
        quit_ = true;
        break;
    }
    return;
  }
}

// ---- graph and picture ----

// Builds the graph afresh from its files, keeping the camera edits. Where that fails the
// current graph stays, and so does its picture.
void Viewer::reload(bool firstTime) {
  std::unique_ptr<Renderer> next;
  const auto start = Clock::now();
  try {
    next = std::make_unique<Renderer>(options_.request, *window_);
    const Camera file = next->camera();
    const Camera camera = edits_.merge(file, camera_);
    next->setCamera(camera);
    ++runs_;
    next->render(true, RunKind::ProgressiveStart);
    const std::string shownName = views_.empty() ? "" : views_[shown_].name;
    renderer_ = std::move(next);
    lastRunMs_ = runMilliseconds();
    preview_.reset();
    previewFailed_ = false;
    previewShown_ = false;
    fileCamera_ = file;
    camera_ = camera;
    dirty_ = false;
    views_ = viewableTextures(renderer_->graph());
    shown_ = 0;
    for (size_t i = 0; i < views_.size(); ++i)
      if (views_[i].name == shownName) shown_ = i;
    error_.clear();
    if (!firstTime)
      std::cout << "reloaded " << options_.request.graphPath << " in "
                << fixed(std::chrono::duration<double>(Clock::now() - start).count(), 2) << " s"
                << std::endl;
    refreshDisplay();
  } catch (const InputError& e) {
    if (firstTime) throw;
    setError(e.what());
  } catch (const std::exception& e) {
    if (firstTime) throw;
    setError(std::string("internal error: ") + e.what());
  }
  watchFiles(next.get());
}

// The graph file, its scene and plugins, and every shader the graph read (a failed build's
// too, so fixing the file that broke it is seen).
void Viewer::watchFiles(const Renderer* failed) {
  std::vector<std::string> paths = {options_.request.graphPath};
  auto addShaders = [&](const Renderer* r) {
    if (!r) return;
    for (const auto& f : r->shaders().filesRead()) paths.push_back(f);
  };
  if (renderer_) {
    const GraphFile& file = renderer_->graph().file;
    const std::string& scene = renderer_->sceneSpec();
    scenePath_ = isBuiltinSceneSpec(scene) ? "" : scene;
    if (!scenePath_.empty()) paths.push_back(scenePath_);
    paths.insert(paths.end(), file.plugins.begin(), file.plugins.end());
  }
  addShaders(renderer_.get());
  addShaders(failed);
  std::sort(paths.begin(), paths.end());
  paths.erase(std::unique(paths.begin(), paths.end()), paths.end());
  watcher_.watch(paths);
}

void Viewer::checkFiles() {
  const auto now = Clock::now();
  if (!scripted() && std::chrono::duration<double>(now - lastPoll_).count() < kFilePollSeconds)
    return;
  lastPoll_ = now;
  const std::vector<std::string> changed = watcher_.changed();
  if (changed.empty()) return;
  std::cout << "changed: " << join(changed, ", ") << std::endl;
  if (std::find(changed.begin(), changed.end(), scenePath_) != changed.end()) sceneCache_.forget();
  reload(false);
}

void Viewer::renderIfDue() {
  if (!dirty_ && !refining()) return;
  try {
    const bool previewed = dirty_ && previewDue() && renderPreview();
    if (!previewed) {
      renderer_->setCamera(camera_);
      ++runs_;
      renderer_->render(true, dirty_ ? RunKind::ProgressiveStart : RunKind::ProgressiveContinue);
      if (dirty_) lastRunMs_ = runMilliseconds();
      previewShown_ = false;
      refreshDisplay();
    }
  } catch (const InputError& e) {
    setError(e.what());
  } catch (const std::exception& e) {
    setError(std::string("internal error: ") + e.what());  // shown; the viewer goes on
  }
  dirty_ = false;
}

bool Viewer::refining() const {
  return !previewShown_ && renderer_->executor().refinement().unfinished();
}

bool Viewer::previewDue() const {
  return dragButton_ >= 0 && views_[shown_].output && !previewFailed_ && options_.previewMs >= 0 &&
         lastRunMs_ > options_.previewMs;
}

bool Viewer::renderPreview() {
  if (!preview_) {
    RenderRequest half = options_.request;
    half.size = glm::max(half.size / 2, glm::ivec2(1));
    half.keepIntermediates = false;  // the output alone is shown
    try {
      preview_ = std::make_unique<Renderer>(half, *window_);
    } catch (const std::exception& e) {
      previewFailed_ = true;
      std::cerr << "dofgraph: no half-size preview: " << e.what() << std::endl;
      return false;
    }
  }
  preview_->setCamera(camera_);
  ++runs_;
  ++previewRuns_;
  preview_->render(false, RunKind::ProgressiveStart);
  previewShown_ = true;
  TextureDisplay d = displayTexture(preview_->output(), Format::RGBA32F, true);
  d.legend += ", preview at half size";
  show(std::move(d));
  return true;
}

double Viewer::runMilliseconds() const {
  double total = 0.0;
  for (const auto& t : renderer_->executor().timings()) total += t.milliseconds;
  return total;
}

void Viewer::showResource(size_t index) {
  shown_ = index;
  refreshDisplay();
  std::cout << "showing " << views_[shown_].name << ": " << display_.legend << std::endl;
}

void Viewer::refreshDisplay() {
  const ViewableTexture& view = views_[shown_];
  const Resource& texture = renderer_->executor().resource(view.resource);
  show(displayTexture(readTexture(texture), texture.format, view.output));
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
  const GLuint program = viewerShaders_.program({"fullscreen.vert", "viewer_image.frag"});
  glProgramUniform2f(program, glGetUniformLocation(program, "u_framebuffer"), float(fb.x),
                     float(fb.y));
  glUseProgram(program);
  glBindTextureUnit(0, displayTexture_.id());
  drawFullscreenTriangle();
  const float scale = std::max(1.0f, std::floor(float(fb.x) / 400.0f));
  if (help_) {
    std::vector<std::string> lines;
    std::istringstream help(controlsHelp("\t"));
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
  parts.error = error_;
  glfwSetWindowTitle(window_->window(), viewerTitle(parts).c_str());
}

}  // namespace

int runViewer(ViewOptions options) {
  Viewer viewer(std::move(options));
  return viewer.run();
}

}  // namespace dof::viewer
