// The viewer's input: mouse and keys from GLFW, and the scripted events, through one table
// of actions (controls.h).
#include "viewer_app.h"

#include <filesystem>
#include <iostream>
#include <thread>

#include "base/error.h"
#include "base/text.h"
#include "camera_controls.h"
#include "lens/lens_uniforms.h"

namespace dof::viewer {
namespace {

constexpr double kWaitFileSeconds = 60.0;
constexpr double kOrbitRadPerPixel = 0.008;

}  // namespace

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
      if (help_)
        std::cout << controlsHelp() << (renderer_ ? describeScene(renderer_->scene()) : "")
                  << std::flush;
      return;
    case Action::Reset:
      edits_ = {};
      return cameraChanged(fileCamera_, "camera reset to the graph file's");
    case Action::ToggleShotPlaying:
      if (!shot_) return;
      shotPlaying_ = !shotPlaying_;
      shotTick_ = Clock::now();
      std::cout << (shotPlaying_ ? "playing from " : "paused at ") << shotTitle() << std::endl;
      return updateTitle();
    case Action::ShotFrameBack:
    case Action::ShotFrameForward:
      if (!shot_) return;
      shotPlaying_ = false;
      showShotFrame(shotFrame_ + (action == Action::ShotFrameForward ? 1 : -1));
      shotTime_ = shot_->timeOf(shotFrame_);
      std::cout << shotTitle() << std::endl;
      return;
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
  // The picture shown is the frame: its pixel, past the overscan in the texture.
  const int margin = renderer_->overscanAt(texture.width);
  const glm::ivec2 frame = renderer_->frameAt({texture.width, texture.height});
  const glm::ivec2 p = pixelUnder(cursor, frame);
  float value = 0.0f;
  glGetTextureSubImage(texture.texture.id(), 0, margin + p.x, margin + frame.y - 1 - p.y, 0, 1, 1,
                       1, source == linear ? GL_RED : GL_DEPTH_COMPONENT, GL_FLOAT, sizeof(value),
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

}  // namespace dof::viewer
