// The viewer playing a shot: each loop the time moves on (real time, or a frame a loop in a
// bounded run), the frame's camera is shown; space pauses, the arrows step; an edit of the
// shot file is read again at the same time.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "base/error.h"
#include "viewer_app.h"

namespace dof::viewer {

void Viewer::loadShot() {
  if (options_.shotPath.empty()) return;
  const double time = shotTime_;
  shot_ = parseShotFile(options_.shotPath);
  const double end = double(shot_->frames) / shot_->fps;
  shotTime_ = std::fmod(std::max(time, 0.0), end);
  shotFrame_ = std::min(int(shotTime_ * shot_->fps), shot_->frames - 1);
  shotTick_ = Clock::now();
}

void Viewer::showShotFrame(int frame) {
  // The cameras are the last good graph's: a shot edited longer while the graph is broken
  // plays the frames those cover.
  const int n = std::min(shot_ ? shot_->frames : 0, int(shotCameras_.size()));
  if (n == 0) return;
  shotFrame_ = ((frame % n) + n) % n;
  camera_ = shotCameras_[size_t(shotFrame_)];
  dirty_ = true;
  updateTitle();
}

void Viewer::advanceShot() {
  if (!shotPlaying()) return;
  if (options_.frames > 0 || !options_.eventsPath.empty()) {  // bounded: a frame a loop
    showShotFrame(shotFrame_ + 1);
    shotTime_ = shot_->timeOf(shotFrame_);
    return;
  }
  const auto now = Clock::now();
  shotTime_ += std::chrono::duration<double>(now - shotTick_).count();
  shotTick_ = now;
  const double end = double(shot_->frames) / shot_->fps;
  shotTime_ = std::fmod(shotTime_, end);
  const int frame = std::min(int(shotTime_ * shot_->fps), shot_->frames - 1);
  if (frame != shotFrame_) showShotFrame(frame);
}

std::string Viewer::shotTitle() const {
  if (!shot_) return "";
  std::ostringstream t;
  t << std::fixed << std::setprecision(2) << shot_->timeOf(shotFrame_) << " s, frame "
    << shotFrame_ + 1 << "/" << shot_->frames << (shotPlaying_ ? "" : ", paused");
  return t.str();
}

}  // namespace dof::viewer
