#include "file_watcher.h"

namespace dof::viewer {

FileWatcher::Stamp FileWatcher::stampOf(const std::string& path) {
  std::error_code ec;
  Stamp s;
  s.time = std::filesystem::last_write_time(path, ec);
  if (ec) return {};
  s.size = std::filesystem::file_size(path, ec);
  s.exists = !ec;
  return s;
}

void FileWatcher::watch(const std::vector<std::string>& paths) {
  paths_ = paths;
  stamps_.clear();
  for (const auto& p : paths_) stamps_.push_back(stampOf(p));
}

std::vector<std::string> FileWatcher::changed() {
  std::vector<std::string> changed;
  for (size_t i = 0; i < paths_.size(); ++i) {
    const Stamp now = stampOf(paths_[i]);
    if (now == stamps_[i]) continue;
    stamps_[i] = now;
    changed.push_back(paths_[i]);
  }
  return changed;
}

const std::vector<std::string>& FileWatcher::paths() const {
  return paths_;
}

}  // namespace dof::viewer
