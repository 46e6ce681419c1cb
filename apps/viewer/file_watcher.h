#pragma once
// Tells when any of a set of files changed, by polling their modification time and size (an
// editor's save-by-rename shows as well as an in-place write; no platform API needed).
#include <filesystem>
#include <string>
#include <vector>

namespace dof::viewer {

class FileWatcher {
 public:
  // Starts over with these files, as they are now.
  void watch(const std::vector<std::string>& paths);
  // The files that differ from when they were last seen (then seen as they are now).
  std::vector<std::string> changed();
  const std::vector<std::string>& paths() const;

 private:
  struct Stamp {
    bool exists = false;
    std::filesystem::file_time_type time{};
    std::uintmax_t size = 0;
    bool operator==(const Stamp&) const = default;
  };
  static Stamp stampOf(const std::string& path);

  std::vector<std::string> paths_;
  std::vector<Stamp> stamps_;
};

}  // namespace dof::viewer
