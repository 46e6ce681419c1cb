#pragma once
// Small string helpers for messages.
#include <string>
#include <vector>

namespace dof {

std::string join(const std::vector<std::string>& parts, const std::string& sep);
std::string formatNumber(double v);
// " (did you mean 'x'?)" for the nearest of `known` by edit distance, or "".
std::string suggestion(const std::string& given, const std::vector<std::string>& known);
std::string readTextFile(const std::string& path);  // throws InputError naming the path

}  // namespace dof
