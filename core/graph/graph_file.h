#pragma once
// A graph file as written: passes with unique names, types and params; connections
// "pass.slot" → "pass.slot"; marked outputs; camera, background, scene and plugins.
// Parsing checks structure; the graph compiler checks meaning against the registry.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "base/error.h"

namespace dof {

struct Endpoint {
  std::string pass;
  std::string slot;
  std::string text() const { return pass + "." + slot; }
};

struct PassSpec {
  std::string name;
  std::string type;
  nlohmann::json params = nlohmann::json::object();
  // The params as the file wrote them, where a --set changed them: a slot those declare and the
  // set ones do not was turned off by the --set, and its connections go with it.
  std::optional<nlohmann::json> paramsBeforeSet;
  // The pass runs at this multiple of the graph's output size: 2 renders supersampled, for a
  // resolve pass to filter down.
  double scale = 1.0;
};

struct Connection {
  Endpoint from;
  Endpoint to;
};

struct GraphFile {
  std::string path;  // as given, for messages
  std::string name;
  std::string description;
  std::optional<std::string> scene;  // builtin:NAME, or a path resolved against the file
  nlohmann::json camera = nlohmann::json::object();
  nlohmann::json background = nlohmann::json::object();
  std::vector<std::string> plugins;  // resolved against the file's directory
  std::vector<PassSpec> passes;
  std::vector<Connection> connections;
  std::vector<Endpoint> outputs;

  Where where() const { return {path, "", ""}; }
};

GraphFile parseGraphFile(const std::string& path);
GraphFile parseGraphText(const std::string& text, const std::string& path);

// Applies one --set PASS.PARAM=VALUE, camera.FIELD=VALUE or background.FIELD=VALUE. VALUE is
// JSON where it parses as JSON, a string otherwise.
void applyOverride(GraphFile& graph, const std::string& assignment);

}  // namespace dof
