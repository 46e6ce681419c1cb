#pragma once
// What the command line's own JSON files (bench files, dataset specs) read alike: paths
// relative to the file, lists of --set strings, an image size.
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "base/error.h"

namespace dof {

// A scene or graph named in `file`: builtin:NAME and absolute paths as they are, the rest
// against the file's folder.
std::string resolveAgainst(const std::string& file, const std::string& relative);
// An array of strings; InputError at `at` for anything else.
std::vector<std::string> stringList(const nlohmann::json& j, const Where& at);
// [width, height], each a whole number of at least 1; InputError at `at` for anything else.
glm::ivec2 sizeField(const nlohmann::json& j, const Where& at);

}  // namespace dof
