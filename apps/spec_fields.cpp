#include "spec_fields.h"

#include <filesystem>

#include "scene/scene.h"

namespace dof {

std::string resolveAgainst(const std::string& file, const std::string& relative) {
  namespace fs = std::filesystem;
  if (isBuiltinSceneSpec(relative) || fs::path(relative).is_absolute()) return relative;
  return (fs::path(file).parent_path() / relative).lexically_normal().string();
}

std::vector<std::string> stringList(const nlohmann::json& j, const Where& at) {
  if (!j.is_array()) fail(at, "expected an array of strings");
  std::vector<std::string> out;
  for (const auto& s : j) {
    if (!s.is_string()) fail(at, "expected a string, got " + s.dump());
    out.push_back(s.get<std::string>());
  }
  return out;
}

glm::ivec2 sizeField(const nlohmann::json& s, const Where& at) {
  if (!s.is_array() || s.size() != 2 || !s[0].is_number_integer() || !s[1].is_number_integer() ||
      s[0].get<int>() < 1 || s[1].get<int>() < 1)
    fail(at, "expected [width, height]");
  return {s[0].get<int>(), s[1].get<int>()};
}

}  // namespace dof
