#pragma once
// Pass parameters: each pass type declares them (name, type, default, range, doc); a graph
// file's values are checked against the declaration before any pass is created.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "base/error.h"

namespace dof {

enum class ParamType { Float, Int, IntOrAuto, Bool, String, Enum };

// Declared with designated initializers, each field named where it is set:
//   {.name = "keep", .type = ParamType::Int, .defaultValue = 2, .min = 1.0, .max = 8.0,
//    .doc = "..."}
struct ParamDecl {
  std::string name{};
  ParamType type = ParamType::Float;
  nlohmann::json defaultValue{};
  std::optional<double> min{};  // inclusive bounds for Float and Int
  std::optional<double> max{};
  std::vector<std::string> choices{};  // Enum only
  std::string doc{};
};

// A float texture's format, rgba32f or rgba16f, rgba32f unless the graph says.
inline ParamDecl floatFormatParam(std::string name, std::string doc) {
  return {.name = std::move(name),
          .type = ParamType::Enum,
          .defaultValue = "rgba32f",
          .choices = {"rgba32f", "rgba16f"},
          .doc = std::move(doc)};
}

const char* paramTypeName(ParamType type);
std::string describeRange(const ParamDecl& decl);

// The checked values of one pass instance, every declared parameter present.
class ParamValues {
 public:
  ParamValues() = default;
  explicit ParamValues(nlohmann::json values) : values_(std::move(values)) {}

  double getFloat(const std::string& name) const { return values_.at(name).get<double>(); }
  int getInt(const std::string& name) const { return values_.at(name).get<int>(); }
  // IntOrAuto: the string "auto", else an int.
  bool isAuto(const std::string& name) const { return values_.at(name).is_string(); }
  bool getBool(const std::string& name) const { return values_.at(name).get<bool>(); }
  std::string getString(const std::string& name) const {
    return values_.at(name).get<std::string>();
  }
  const nlohmann::json& json() const { return values_; }

 private:
  nlohmann::json values_ = nlohmann::json::object();
};

// Checks `given` (a JSON object, possibly empty) against `decls` and fills in defaults.
ParamValues checkParams(const std::vector<ParamDecl>& decls, const nlohmann::json& given,
                        const Where& where);

// The one check of a single value, shared by graph files and --set.
nlohmann::json checkParamValue(const ParamDecl& decl, const nlohmann::json& value,
                               const Where& where);

}  // namespace dof
