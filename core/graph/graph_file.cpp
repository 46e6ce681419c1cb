#include "graph/graph_file.h"

#include <filesystem>

#include "base/text.h"
#include "scene/scene.h"

namespace dof {
namespace {

// "line L, column C" of a byte offset, as editors count them.
std::string lineColumn(const std::string& text, size_t byte) {
  size_t line = 1, column = 1;
  for (size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

const std::vector<std::string> kTopLevel = {"name",       "description", "scene",  "camera",
                                            "background", "plugins",     "passes", "connections",
                                            "outputs",    "$schema"};

std::string requireString(const nlohmann::json& obj, const std::string& key, const Where& at) {
  if (!obj.contains(key)) fail(at.withField(key), "missing");
  if (!obj[key].is_string() || obj[key].get<std::string>().empty())
    fail(at.withField(key), "expected a non-empty string, got " + obj[key].dump());
  return obj[key].get<std::string>();
}

Endpoint parseEndpoint(const nlohmann::json& value, const Where& at) {
  if (!value.is_string()) fail(at, "expected \"pass.slot\", got " + value.dump());
  const auto s = value.get<std::string>();
  const auto dot = s.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == s.size())
    fail(at, "expected \"pass.slot\", got \"" + s + "\"");
  return {s.substr(0, dot), s.substr(dot + 1)};
}

std::string resolveAgainst(const std::string& file, const std::string& relative) {
  namespace fs = std::filesystem;
  if (fs::path(relative).is_absolute()) return relative;
  return (fs::path(file).parent_path() / relative).lexically_normal().string();
}

}  // namespace

GraphFile parseGraphFile(const std::string& path) {
  return parseGraphText(readTextFile(path), path);
}

GraphFile parseGraphText(const std::string& text, const std::string& path) {
  GraphFile graph;
  graph.path = path;
  const Where where = graph.where();
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    std::string what = e.what();
    const auto cut = what.find("parse error");
    fail(where, "malformed JSON at " + lineColumn(text, e.byte > 0 ? e.byte - 1 : 0) + ": " +
                    (cut == std::string::npos ? what : what.substr(cut)));
  } catch (const nlohmann::json::exception& e) {
    // A number too large for a double, say: not a syntax error, still not a graph file.
    fail(where, std::string("malformed JSON: ") + e.what());
  }
  if (!doc.is_object()) fail(where, "a graph file is a JSON object");
  for (const auto& [key, value] : doc.items())
    if (std::find(kTopLevel.begin(), kTopLevel.end(), key) == kTopLevel.end())
      fail(where.withField(key), "unknown top-level field" + suggestion(key, kTopLevel));

  graph.name = doc.contains("name") ? requireString(doc, "name", where)
                                    : std::filesystem::path(path).stem().string();
  if (doc.contains("description")) graph.description = requireString(doc, "description", where);
  if (doc.contains("scene")) {
    const auto scene = requireString(doc, "scene", where);
    graph.scene = isBuiltinSceneSpec(scene) ? scene : resolveAgainst(path, scene);
  }
  for (const char* block : {"camera", "background"}) {
    if (!doc.contains(block)) continue;
    if (!doc[block].is_object()) fail(where.withField(block), "expected an object");
    (std::string(block) == "camera" ? graph.camera : graph.background) = doc[block];
  }
  if (graph.background.contains("environment") && graph.background["environment"].is_string())
    graph.background["environment"] =
        resolveAgainst(path, graph.background["environment"].get<std::string>());

  if (doc.contains("plugins")) {
    if (!doc["plugins"].is_array()) fail(where.withField("plugins"), "expected an array of paths");
    for (const auto& p : doc["plugins"]) {
      if (!p.is_string()) fail(where.withField("plugins"), "expected a path, got " + p.dump());
      graph.plugins.push_back(resolveAgainst(path, p.get<std::string>()));
    }
  }

  if (!doc.contains("passes") || !doc["passes"].is_array())
    fail(where.withField("passes"), "missing or not an array");
  for (size_t i = 0; i < doc["passes"].size(); ++i) {
    const auto& p = doc["passes"][i];
    const Where at = where.withField("passes[" + std::to_string(i) + "]");
    if (!p.is_object()) fail(at, "expected an object with name, type and params");
    PassSpec spec;
    spec.name = requireString(p, "name", at);
    const Where named = where.withPass(spec.name);
    if (spec.name.find('.') != std::string::npos)
      fail(named.withField("name"), "a pass name may not contain '.'");
    spec.type = requireString(p, "type", named);
    if (p.contains("params")) spec.params = p["params"];
    if (!spec.params.is_object()) fail(named.withField("params"), "expected an object");
    if (p.contains("scale")) {
      const auto& scale = p["scale"];
      if (!scale.is_number() || scale.get<double>() < 0.125 || scale.get<double>() > 8.0)
        fail(named.withField("scale"), "expected a number from 0.125 to 8, got " + scale.dump());
      spec.scale = scale.get<double>();
    }
    for (const auto& [key, value] : p.items())
      if (key != "name" && key != "type" && key != "params" && key != "scale" && key != "doc")
        fail(named.withField(key),
             "unknown field" + suggestion(key, {"name", "type", "params", "scale"}));
    for (const auto& other : graph.passes)
      if (other.name == spec.name) fail(named.withField("name"), "duplicate pass name");
    graph.passes.push_back(std::move(spec));
  }

  if (doc.contains("connections")) {
    if (!doc["connections"].is_array()) fail(where.withField("connections"), "expected an array");
    for (size_t i = 0; i < doc["connections"].size(); ++i) {
      const auto& c = doc["connections"][i];
      const Where at = where.withField("connections[" + std::to_string(i) + "]");
      if (!c.is_object() || !c.contains("from") || !c.contains("to"))
        fail(at, "expected {\"from\": \"pass.slot\", \"to\": \"pass.slot\"}");
      graph.connections.push_back({parseEndpoint(c["from"], at.withField(at.field + ".from")),
                                   parseEndpoint(c["to"], at.withField(at.field + ".to"))});
    }
  }

  if (!doc.contains("outputs") || !doc["outputs"].is_array() || doc["outputs"].empty())
    fail(where.withField("outputs"), "no marked output: list at least one \"pass.slot\"");
  for (const auto& o : doc["outputs"])
    graph.outputs.push_back(parseEndpoint(o, where.withField("outputs")));
  return graph;
}

void applyOverride(GraphFile& graph, const std::string& assignment) {
  const Where at{"--set " + assignment, "", ""};
  const auto eq = assignment.find('=');
  const auto dot = assignment.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq || dot == 0 || dot + 1 == eq)
    fail(at, "expected PASS.PARAM=VALUE, camera.FIELD=VALUE or background.FIELD=VALUE");
  const std::string target = assignment.substr(0, dot);
  const std::string field = assignment.substr(dot + 1, eq - dot - 1);
  const std::string raw = assignment.substr(eq + 1);
  nlohmann::json value = nlohmann::json::parse(raw, nullptr, false);
  if (value.is_discarded()) value = raw;
  if (target == "camera") {
    graph.camera[field] = value;
    return;
  }
  if (target == "background") {
    graph.background[field] = value;
    return;
  }
  std::vector<std::string> names = {"camera", "background"};
  for (auto& pass : graph.passes) {
    names.push_back(pass.name);
    if (pass.name == target) {
      if (!pass.paramsBeforeSet) pass.paramsBeforeSet = pass.params;
      pass.params[field] = value;
      return;
    }
  }
  fail(at, "no pass named '" + target + "' in " + graph.path + suggestion(target, names));
}

}  // namespace dof
