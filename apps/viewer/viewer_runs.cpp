// The viewer's graph: built from its files (keeping the camera edits), run when something
// changed, at half size during a slow drag, and rebuilt when a file it read changes.
#include "viewer_app.h"

#include <iomanip>
#include <iostream>
#include <sstream>

#include "base/error.h"
#include "base/text.h"

namespace dof::viewer {
namespace {

std::string fixed(double v, int decimals) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(decimals) << v;
  return s.str();
}

}  // namespace

// Builds the graph afresh from its files, keeping the camera edits. Where that fails the
// current graph stays, and so does its picture.
void Viewer::reload(bool firstTime) {
  std::unique_ptr<Renderer> next;
  const auto start = Clock::now();
  try {
    next = std::make_unique<Renderer>(options_.request, *window_);
    const Camera file = next->camera();
    std::vector<Camera> shotCameras =
        shot_ ? next->shotCameras(*shot_, shot_->frames - 1) : std::vector<Camera>{};
    // A shot's frame is its camera; else the file's, with the mouse's and keys' edits kept.
    const Camera camera = shot_ ? shotCameras[size_t(shotFrame_)] : edits_.merge(file, camera_);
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
    shotCameras_ = std::move(shotCameras);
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
  if (!options_.shotPath.empty()) paths.push_back(options_.shotPath);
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
  if (std::find(changed.begin(), changed.end(), options_.shotPath) != changed.end()) {
    try {
      loadShot();  // at the time it was at
    } catch (const InputError& e) {
      setError(e.what());  // the shot as it was plays on
      return;
    }
  }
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
  for (const auto& t : renderer_->executor().timings())
    if (t.stage.empty()) total += t.milliseconds;
  return total;
}

}  // namespace dof::viewer
