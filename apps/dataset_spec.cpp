#include "dataset_spec.h"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <regex>

#include "base/error.h"
#include "base/text.h"
#include "graph/aovs.h"
#include "spec_fields.h"

namespace dof {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

void onlyKnownKeys(const json& j, const std::vector<std::string>& known, const Where& at) {
  for (const auto& [key, value] : j.items())
    if (std::find(known.begin(), known.end(), key) == known.end())
      fail(at.within(key),
           "unknown field" + suggestion(key, known) + "; known: " + join(known, ", "));
}

// Finite numbers, at least one, each > 0 (blades: whole, 0 or 3 to 16).
std::vector<double> numbers(const json& j, const std::string& field, const Where& at) {
  if (!j.is_array() || j.empty()) fail(at, "expected a non-empty array of numbers");
  std::vector<double> out;
  for (const auto& v : j) {
    if (!v.is_number() || !std::isfinite(v.get<double>()))
      fail(at, "expected a finite number, got " + v.dump());
    const double x = v.get<double>();
    if (field == "aperture_blades") {
      if (x != std::floor(x) || (x != 0 && (x < 3 || x > 16)))
        fail(at, "expected 0 (a circle) or a whole 3 to 16, got " + v.dump());
    } else if (x <= 0) {
      fail(at, "expected a number > 0, got " + v.dump());
    }
    out.push_back(x);
  }
  return out;
}

// SplitMix64: the draw of sample `index`, field `field`, in [0, 1), whatever the shard.
double uniform(uint64_t seed, uint64_t index, uint64_t field) {
  uint64_t z = seed * 0x9E3779B97F4A7C15ull + index * 0xBF58476D1CE4E5B9ull + field + 1;
  for (int i = 0; i < 2; ++i) {
    z += 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
  }
  return double(z >> 11) * 0x1.0p-53;
}

std::string folderName(const std::string& scene, int index) {
  char number[16];
  std::snprintf(number, sizeof(number), "%05d", index);
  return scene + "_" + number;
}

struct Sweep {
  // Per swept field (sweptFields order; disparity stands for focus, as 1/m): values, or empty.
  std::vector<std::vector<double>> fields;
  bool disparity = false;
  int draws = 0;  // 0: the grid
  uint64_t seed = 0;
};

Sweep parseSweep(const json& j, const Where& at) {
  Sweep s;
  s.fields.resize(sweptFields().size());
  if (!j.is_object()) fail(at, "expected an object of swept camera fields");
  std::vector<std::string> known = sweptFields();
  known.insert(known.begin() + 1, "disparity");
  onlyKnownKeys(j, known, at);
  if (j.contains("focus_distance_m") && j.contains("disparity"))
    fail(at.within("disparity"), "give focus_distance_m or disparity, not both");
  s.disparity = j.contains("disparity");
  for (size_t f = 0; f < sweptFields().size(); ++f) {
    const std::string key = f == 0 && s.disparity ? "disparity" : sweptFields()[f];
    if (j.contains(key)) s.fields[f] = numbers(j[key], sweptFields()[f], at.within(key));
  }
  return s;
}

void planGrid(DatasetSpec& spec, const Sweep& sweep) {
  for (size_t scene = 0; scene < spec.scenes.size(); ++scene) {
    std::vector<size_t> at(sweep.fields.size(), 0);
    for (;;) {
      DatasetSample s;
      s.index = int(spec.samples.size());
      s.scene = int(scene);
      for (size_t f = 0; f < sweep.fields.size(); ++f)
        s.values.push_back(sweep.fields[f].empty() ? std::numeric_limits<double>::quiet_NaN()
                                                   : sweep.fields[f][at[f]]);
      spec.samples.push_back(s);
      // The last field turns fastest.
      size_t f = sweep.fields.size();
      while (f-- > 0) {
        if (sweep.fields[f].empty()) continue;
        if (++at[f] < sweep.fields[f].size()) break;
        at[f] = 0;
      }
      if (f == size_t(-1)) break;
    }
  }
}

// Each swept field a [low, high] range drawn uniformly (focus uniformly in disparity; blades a
// whole number in it).
void planDraws(DatasetSpec& spec, const Sweep& sweep, const Where& at) {
  for (size_t f = 0; f < sweep.fields.size(); ++f)
    if (!sweep.fields[f].empty() &&
        (sweep.fields[f].size() != 2 || sweep.fields[f][0] > sweep.fields[f][1]))
      fail(at.withField("sweep." + sweptFields()[f]), "with draws, expected a range [low, high]");
  for (size_t scene = 0; scene < spec.scenes.size(); ++scene)
    for (int d = 0; d < sweep.draws; ++d) {
      DatasetSample s;
      s.index = int(spec.samples.size());
      s.scene = int(scene);
      for (size_t f = 0; f < sweep.fields.size(); ++f) {
        const auto& range = sweep.fields[f];
        if (range.empty()) {
          s.values.push_back(std::numeric_limits<double>::quiet_NaN());
          continue;
        }
        const double u = uniform(sweep.seed, uint64_t(s.index), f);
        if (f == 0 && !sweep.disparity)  // focus: uniform in disparity between the distances
          s.values.push_back(1.0 / (1.0 / range[0] + u * (1.0 / range[1] - 1.0 / range[0])));
        else if (sweptFields()[f] == "aperture_blades")
          s.values.push_back(std::floor(range[0] + u * (range[1] - range[0] + 1)));
        else
          s.values.push_back(range[0] + u * (range[1] - range[0]));
      }
      spec.samples.push_back(s);
    }
}

}  // namespace

std::vector<std::string> DatasetSample::cameraOverrides() const {
  std::vector<std::string> out;
  for (size_t f = 0; f < values.size(); ++f)
    if (!std::isnan(values[f]))
      out.push_back("camera." + sweptFields()[f] + "=" + formatNumber(values[f]));
  return out;
}

DatasetSpec parseDatasetSpec(const std::string& path, const std::string& defaultGraph) {
  const Where where{path, "", ""};
  const json j = json::parse(readTextFile(path), nullptr, false);
  if (j.is_discarded() || !j.is_object())
    fail(where, "malformed JSON (a dataset spec is an object)");
  onlyKnownKeys(j,
                {"$schema", "name", "description", "size", "graph", "set", "aovs", "scenes",
                 "sweep", "draws", "seed"},
                where);
  DatasetSpec spec;
  spec.path = path;
  spec.name = j.value("name", fs::path(path).stem().string());
  if (j.contains("size")) spec.size = sizeField(j["size"], where.withField("size"));
  if (j.contains("graph") && !j["graph"].is_string())
    fail(where.withField("graph"), "expected a graph file");
  spec.graph = j.contains("graph") ? resolveAgainst(path, j["graph"]) : defaultGraph;
  if (j.contains("set")) spec.overrides = stringList(j["set"], where.withField("set"));
  spec.aovs = aovNames();
  if (j.contains("aovs")) {
    const auto names = stringList(j["aovs"], where.withField("aovs"));
    spec.aovs = names.empty() ? names : parseAovList(join(names, ","), path + ": field 'aovs'");
  }
  if (!j.contains("scenes") || !j["scenes"].is_array() || j["scenes"].empty())
    fail(where.withField("scenes"), "expected a non-empty array of scenes");
  static const std::regex safe("[A-Za-z0-9_-]+");
  for (size_t i = 0; i < j["scenes"].size(); ++i) {
    const json& s = j["scenes"][i];
    const Where at = where.withField("scenes[" + std::to_string(i) + "]");
    if (!s.is_object()) fail(at, "expected an object with name and scene");
    onlyKnownKeys(s, {"name", "scene", "camera_index", "set"}, at);
    for (const char* key : {"name", "scene"})
      if (!s.contains(key) || !s[key].is_string()) fail(at.within(key), "missing or not a string");
    DatasetScene scene{s["name"], resolveAgainst(path, s["scene"]), 0, {}};
    if (!std::regex_match(scene.name, safe))
      fail(at.within("name"), "'" + scene.name +
                                  "': letters, digits, '_' and '-' only (it "
                                  "names folders)");
    for (const auto& other : spec.scenes)
      if (other.name == scene.name) fail(at.within("name"), "'" + scene.name + "' named twice");
    if (s.contains("camera_index")) {
      if (!s["camera_index"].is_number_integer() || s["camera_index"].get<int>() < 0)
        fail(at.within("camera_index"), "expected a whole number >= 0");
      scene.cameraIndex = s["camera_index"];
    }
    if (s.contains("set")) {
      scene.overrides = stringList(s["set"], at.within("set"));
      for (const auto& o : scene.overrides)
        if (o.rfind("camera.", 0) != 0)
          fail(at.within("set"), "'" + o +
                                     "': a scene places its camera only "
                                     "(camera.FIELD=VALUE)");
    }
    spec.scenes.push_back(scene);
  }
  Sweep sweep = parseSweep(j.value("sweep", json::object()), where.withField("sweep"));
  if (j.contains("draws")) {
    if (!j["draws"].is_number_integer() || j["draws"].get<int>() < 1)
      fail(where.withField("draws"), "expected a whole number of at least 1");
    sweep.draws = j["draws"];
    if (!j.contains("seed") || !j["seed"].is_number_unsigned())
      fail(where.withField("seed"), "draws need a seed: a whole number >= 0");
    sweep.seed = j["seed"];
    planDraws(spec, sweep, where);
  } else {
    if (j.contains("seed")) fail(where.withField("seed"), "a seed is for draws; this is a grid");
    planGrid(spec, sweep);
  }
  for (auto& s : spec.samples) {
    if (sweep.disparity && !std::isnan(s.values[0])) s.values[0] = 1.0 / s.values[0];
    s.folder = folderName(spec.scenes[size_t(s.scene)].name, s.index);
  }
  return spec;
}

glm::ivec2 parseShard(const std::string& text) {
  static const std::regex form(R"((\d{1,6})/(\d{1,6}))");
  std::smatch m;
  if (!std::regex_match(text, m, form))
    throw InputError("--shard " + text + ": expected I/N, shard I of N counted from 0");
  const glm::ivec2 shard(std::stoi(m[1].str()), std::stoi(m[2].str()));
  if (shard.y < 1 || shard.x >= shard.y)
    throw InputError("--shard " + text + ": expected 0 <= I < N");
  return shard;
}

}  // namespace dof
