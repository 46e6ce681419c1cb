#include "graph/params.h"

#include <cmath>
#include <sstream>

#include "base/text.h"

namespace dof {

const char* paramTypeName(ParamType type) {
  switch (type) {
    case ParamType::Float:
      return "float";
    case ParamType::Int:
      return "int";
    case ParamType::IntOrAuto:
      return "int|auto";
    case ParamType::Bool:
      return "bool";
    case ParamType::String:
      return "string";
    case ParamType::Enum:
      return "enum";
  }
  return "?";
}

std::string describeRange(const ParamDecl& decl) {
  if (decl.type == ParamType::Enum) return "{" + join(decl.choices, ", ") + "}";
  if (!decl.min && !decl.max) return "";
  std::ostringstream s;
  s << "[" << (decl.min ? formatNumber(*decl.min) : "-inf") << ", "
    << (decl.max ? formatNumber(*decl.max) : "inf") << "]";
  return s.str();
}

nlohmann::json checkParamValue(const ParamDecl& decl, const nlohmann::json& value,
                               const Where& where) {
  const Where at = where.withField(decl.name);
  auto mistyped = [&]() {
    fail(at, std::string("expected ") + paramTypeName(decl.type) + ", got " + value.dump());
  };
  switch (decl.type) {
    case ParamType::IntOrAuto:
      if (value == "auto") return value;
      [[fallthrough]];
    case ParamType::Float:
    case ParamType::Int: {
      if (!value.is_number()) mistyped();
      const double v = value.get<double>();
      if (!std::isfinite(v)) mistyped();
      if (decl.type != ParamType::Float && v != std::floor(v)) mistyped();
      if ((decl.min && v < *decl.min) || (decl.max && v > *decl.max))
        fail(at, "value " + value.dump() + " is outside " + describeRange(decl));
      return decl.type == ParamType::Float ? nlohmann::json(v)
                                           : nlohmann::json(static_cast<long long>(v));
    }
    case ParamType::Bool:
      if (!value.is_boolean()) mistyped();
      return value;
    case ParamType::String:
      if (!value.is_string()) mistyped();
      return value;
    case ParamType::Enum: {
      if (!value.is_string()) mistyped();
      const auto s = value.get<std::string>();
      for (const auto& c : decl.choices)
        if (c == s) return value;
      fail(at, "'" + s + "' is not one of " + describeRange(decl));
    }
  }
  mistyped();
  return {};
}

ParamValues checkParams(const std::vector<ParamDecl>& decls, const nlohmann::json& given,
                        const Where& where) {
  if (!given.is_object()) fail(where.withField("params"), "expected an object");
  nlohmann::json values = nlohmann::json::object();
  for (const auto& [key, value] : given.items()) {
    const ParamDecl* decl = nullptr;
    std::vector<std::string> names;
    for (const auto& d : decls) {
      names.push_back(d.name);
      if (d.name == key) decl = &d;
    }
    if (!decl && key == "ambient")
      fail(where.withField(key),
           "no longer a pass parameter: the scene's ambient light is the "
           "graph's background.ambient, read by every pass that shades");
    if (!decl) fail(where.withField(key), "unknown parameter" + suggestion(key, names));
    values[key] = checkParamValue(*decl, value, where);
  }
  for (const auto& d : decls)
    if (!values.contains(d.name)) values[d.name] = d.defaultValue;
  return ParamValues(std::move(values));
}

}  // namespace dof
