#pragma once
// The viewer's state, and the steps it is made of: viewer.cpp (the window and the loop),
// viewer_input.cpp (mouse, keys and scripts), viewer_runs.cpp (graph builds, runs and file
// watching), viewer_display.cpp (the picture, its title and screenshots). Private to apps/viewer.
#define GLFW_INCLUDE_NONE  // GL comes from epoxy (gl/gl.h)
#include <GLFW/glfw3.h>

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "event_script.h"
#include "file_watcher.h"
#include "graph/renderer.h"
#include "overlay.h"
#include "resource_view.h"
#include "scene/shot.h"
#include "viewer.h"
#include "window_context.h"

namespace dof::viewer {

using Clock = std::chrono::steady_clock;

constexpr double kFilePollSeconds = 0.25;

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

  // The shot (viewer_shot.cpp): read (keeping the time; reload() makes its cameras), played
  // on each loop, stepped, paused.
  void loadShot();
  void advanceShot();
  void showShotFrame(int frame);
  bool shotPlaying() const { return shot_ && shotPlaying_; }
  std::string shotTitle() const;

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

  std::optional<Shot> shot_;
  std::vector<Camera> shotCameras_;  // every frame's, for the graph as built
  bool shotPlaying_ = true;
  int shotFrame_ = 0;
  double shotTime_ = 0.0;  // seconds into the shot
  Clock::time_point shotTick_{};
};

}  // namespace dof::viewer
