#include "shot_command.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <regex>
#include <sstream>

#include "base/error.h"
#include "base/text.h"
#include "memory_check.h"
#include "scene/shot.h"

namespace dof {
namespace {
namespace fs = std::filesystem;

bool isVideo(const std::string& out) {
  const std::string ext = fs::path(out).extension().string();
  return ext == ".mp4" || ext == ".webm";
}

// The one printf field of a frame pattern (%d, %04d), which must be there.
std::string framePath(const std::string& pattern, int frame) {
  char path[4096];
  std::snprintf(path, sizeof(path), pattern.c_str(), frame);
  return path;
}

void checkPattern(const std::string& pattern) {
  static const std::regex one(R"([^%]*%0?\d*d[^%]*)");
  if (!std::regex_match(pattern, one))
    throw InputError("--out " + pattern +
                     ": a shot's frames need one frame number in the name (name_%04d.png), or "
                     "a .mp4 or .webm for a video");
  checkOutputPath(framePath(pattern, 0));
}

std::string findFfmpeg() {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && ::access((fs::path(dir) / "ffmpeg").c_str(), X_OK) == 0)
      return (fs::path(dir) / "ffmpeg").string();
  throw InputError(
      "--out: a video is encoded by ffmpeg, which is not on the PATH "
      "(apt-get install ffmpeg; scripts/install-deps.sh installs it)");
}

// H.264 in yuv420p (what every player plays; an even size) or VP9, at the shot's rate.
void encode(const std::string& ffmpeg, const fs::path& frames, int first, double fps,
            const std::string& out) {
  const bool webm = fs::path(out).extension() == ".webm";
  const fs::path temp = fs::path(out).parent_path() / (".tmp-" + fs::path(out).stem().string() +
                                                       fs::path(out).extension().string());
  std::ostringstream command;
  command << "'" << ffmpeg << "' -y -loglevel error -framerate " << formatNumber(fps)
          << " -start_number " << first << " -i '" << (frames / "frame_%05d.png").string()
          << "' -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' "
          << (webm ? "-c:v libvpx-vp9 -b:v 0 -crf 30" : "-c:v libx264 -crf 18")
          << " -pix_fmt yuv420p '" << temp.string() << "'";
  if (std::system(command.str().c_str()) != 0)
    throw std::runtime_error("ffmpeg failed: " + command.str());
  fs::rename(temp, out);
}

// Frames [range.first, range.second) into `frames` (a video's, as frame_NNNNN.png) or after
// `pattern`, with the progress on one line of a terminal (a line a frame elsewhere).
void renderFrames(Renderer& renderer, const Shot& shot, const std::vector<Camera>& cameras,
                  std::pair<int, int> range, const fs::path& frames, const std::string& pattern) {
  const auto [first, end] = range;
  const bool terminal = ::isatty(STDOUT_FILENO);
  const auto start = std::chrono::steady_clock::now();
  for (int frame = first; frame < end; ++frame) {
    renderer.setCamera(cameras[size_t(frame)]);
    renderer.render(false);
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%05d.png", frame);
    writeImage(frames.empty() ? framePath(pattern, frame) : (frames / name).string(),
               renderer.output());
    const int done = frame - first + 1;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << (terminal ? "\r" : "") << "frame " << frame + 1 << " of " << shot.frames << "  "
              << std::fixed << std::setprecision(2) << seconds / done << " s a frame, "
              << std::setprecision(1) << seconds / done * (end - frame - 1) << " s left"
              << (terminal ? "" : "\n") << std::flush;
  }
  if (terminal) std::cout << "\n";
}

}  // namespace

std::pair<int, int> parseFrameRange(const std::string& text, int frames) {
  static const std::regex form(R"((\d*):(\d*))");
  std::smatch m;
  if (!std::regex_match(text, m, form))
    throw InputError("--frames " + text + ": expected A:B, frames A to B - 1 (counted from 0)");
  const int a = m[1].length() ? std::stoi(m[1].str()) : 0;
  const int b = m[2].length() ? std::stoi(m[2].str()) : frames;
  if (a >= b || b > frames)
    throw InputError("--frames " + text + ": the shot has frames 0 to " +
                     std::to_string(frames - 1) + "; expected A < B <= " + std::to_string(frames));
  return {a, b};
}

int runShot(const RenderRequest& request, const ShotOptions& options) {
  const Shot shot = parseShotFile(options.shot);
  const auto [first, end] = options.frames.empty() ? std::pair{0, shot.frames}
                                                   : parseFrameRange(options.frames, shot.frames);
  const bool video = isVideo(options.out);
  const std::string ffmpeg = video ? findFfmpeg() : "";
  if (!video) checkPattern(options.out);
  auto context = createHeadlessContext(false, options.device);
  Renderer renderer(request, *context);
  checkMemoryEstimate(renderer.executor().estimate(), request.size, options.maxMemoryMib,
                      context->info());
  // Every frame's camera resolved before the first is drawn: a bad one writes nothing.
  const std::vector<Camera> cameras = renderer.shotCameras(shot, end - 1);
  const fs::path frames =
      video ? fs::path(options.out).parent_path() / (".frames-" + std::to_string(::getpid()))
            : fs::path();
  if (video) fs::create_directories(frames);
  try {
    renderFrames(renderer, shot, cameras, {first, end}, frames, options.out);
    if (video) encode(ffmpeg, frames, first, shot.fps, options.out);
  } catch (...) {
    if (video) fs::remove_all(frames);
    throw;
  }
  if (video) {
    fs::remove_all(frames);
    std::cout << "wrote " << options.out << " (" << end - first << " frames at "
              << formatNumber(shot.fps) << " fps)\n";
  } else {
    std::cout << "wrote " << framePath(options.out, first) << " .. "
              << framePath(options.out, end - 1) << "\n";
  }
  return 0;
}

}  // namespace dof
