#include "bench_file.h"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "base/error.h"
#include "base/text.h"
#include "scene/shot.h"
#include "spec_fields.h"

namespace dof {
namespace {
namespace fs = std::filesystem;

// An entry's "set": none where it has none (or null).
std::vector<std::string> setOf(const nlohmann::json& entry, const Where& at) {
  const nlohmann::json set = entry.value("set", nlohmann::json());
  return set.is_null() ? std::vector<std::string>{} : stringList(set, at);
}

BenchConfig parseConfig(const nlohmann::json& j, const std::string& path, const Where& at) {
  if (!j.is_object()) fail(at, "expected an object with graph, method, label and set");
  for (const char* key : {"graph", "method", "label"})
    if (!j.contains(key) || !j[key].is_string()) fail(at.within(key), "missing or not a string");
  BenchConfig c{j["method"], j["label"], resolveAgainst(path, j["graph"]),
                setOf(j, at.within("set"))};
  if (j.contains("repeats")) {
    if (!j["repeats"].is_number_integer() || j["repeats"].get<int>() < 1)
      fail(at.within("repeats"), "expected a whole number of at least 1");
    c.repeats = j["repeats"].get<int>();
    c.label += " (" + std::to_string(c.repeats) + (c.repeats == 1 ? " frame)" : " frames)");
  }
  return c;
}

}  // namespace

BenchFile parseBenchFile(const std::string& path) {
  const std::string text = readTextFile(path);
  const Where where{path, "", ""};
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) fail(where, "malformed JSON (a bench file is an object)");
  BenchFile b;
  b.path = path;
  b.name = j.value("name", fs::path(path).stem().string());
  b.description = j.value("description", "");
  if (j.contains("size")) b.size = sizeField(j["size"], where.withField("size"));
  b.repeats = j.value("repeats", 3);
  if (b.repeats < 1) fail(where.withField("repeats"), "must be at least 1");
  if (j.contains("rounds")) {
    if (!j["rounds"].is_number_integer() || j["rounds"].get<int>() < 1)
      fail(where.withField("rounds"), "expected a whole number of at least 1");
    b.rounds = j["rounds"].get<int>();
  }
  if (!j.contains("reference")) fail(where.withField("reference"), "missing");
  b.reference = parseConfig(j["reference"], path, where.withField("reference"));
  if (!j.contains("scenes") || !j["scenes"].is_array() || j["scenes"].empty())
    fail(where.withField("scenes"), "missing or empty");
  for (size_t i = 0; i < j["scenes"].size(); ++i) {
    const auto& s = j["scenes"][i];
    const Where at = where.withField("scenes[" + std::to_string(i) + "]");
    if (!s.is_object() || !s.contains("scene") || !s["scene"].is_string())
      fail(at, "expected {\"scene\": …}");
    if (s.contains("sweep") && !s["sweep"].is_string())
      fail(at.within("sweep"), "expected the sweep's name");
    if (s.contains("shot") && !s["shot"].is_string())
      fail(at.within("shot"), "expected a shot file's path");
    BenchScene scene{s.value("name", s["scene"].get<std::string>()),
                     resolveAgainst(path, s["scene"]),
                     setOf(s, at.within("set")),
                     s.value("sweep", ""),
                     s.contains("shot") ? resolveAgainst(path, s["shot"]) : "",
                     glm::ivec2(0),
                     ""};
    if (s.contains("size")) scene.size = sizeField(s["size"], at.within("size"));
    if (s.contains("resolution_sweep")) {
      if (!s["resolution_sweep"].is_string())
        fail(at.within("resolution_sweep"), "expected the sweep's name");
      scene.resolutionSweep = s["resolution_sweep"];
    }
    // Read now, so a bad shot stops the bench before its first render.
    if (!scene.shot.empty() && parseShotFile(scene.shot).frames < 2)
      fail(at.within("shot"), scene.shot + " has one frame: a temporal figure needs two");
    b.scenes.push_back(scene);
  }
  if (!j.contains("configs") || !j["configs"].is_array() || j["configs"].empty())
    fail(where.withField("configs"), "missing or empty");
  for (size_t i = 0; i < j["configs"].size(); ++i)
    b.configs.push_back(
        parseConfig(j["configs"][i], path, where.withField("configs[" + std::to_string(i) + "]")));
  return b;
}

}  // namespace dof
