#include "scene/shot.h"

#include <algorithm>
#include <cmath>

#include "base/error.h"
#include "base/text.h"
#include "scene/view_settings.h"

namespace dof {
namespace {

using nlohmann::json;

const std::vector<std::string> kVectorFields = {"position", "target", "up"};
const std::vector<std::string> kNumberFields = {"focal_length_mm", "f_number", "focus_distance_m",
                                                "aperture_rotation_deg", "exposure_ev"};

bool isVectorField(const std::string& f) {
  return std::find(kVectorFields.begin(), kVectorFields.end(), f) != kVectorFields.end();
}

void checkKeyField(const std::string& field, const json& v, const Where& at) {
  if (field == "focus") {
    if (v == "auto") return;
    if (v.is_object() && v.size() == 1 && v.contains("node") && v["node"].is_string()) return;
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
      fail(at, "expected \"auto\", a pixel [x, y] or {\"node\": NAME}, got " + v.dump());
    return;
  }
  const bool vector = isVectorField(field);
  if (vector && (!v.is_array() || v.size() != 3)) fail(at, "expected [x, y, z], got " + v.dump());
  for (const json& x : vector ? v : json::array({v}))
    if (!x.is_number() || !std::isfinite(x.get<double>()))
      fail(at, "expected a finite number, got " + x.dump());
}

double positiveNumber(const json& j, const char* key, const Where& at) {
  const json& v = j[key];
  if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() <= 0)
    fail(at.withField(key), "expected a finite number > 0, got " + v.dump());
  return v.get<double>();
}

// Fritsch–Carlson: the secant's sign where both neighbours agree, else flat; then each pair
// of a segment's tangents scaled into the circle of radius 3 of its secant, which keeps the
// cubic monotone over the segment.
std::vector<double> monotoneTangents(const std::vector<double>& t, const std::vector<double>& y) {
  const size_t n = t.size();
  std::vector<double> d(n - 1), m(n);
  for (size_t k = 0; k + 1 < n; ++k) d[k] = (y[k + 1] - y[k]) / (t[k + 1] - t[k]);
  m[0] = d[0];
  m[n - 1] = d[n - 2];
  for (size_t k = 1; k + 1 < n; ++k) m[k] = d[k - 1] * d[k] <= 0 ? 0.0 : 0.5 * (d[k - 1] + d[k]);
  for (size_t k = 0; k + 1 < n; ++k) {
    if (d[k] == 0.0) {
      m[k] = m[k + 1] = 0.0;
      continue;
    }
    const double a = m[k] / d[k], b = m[k + 1] / d[k];
    const double r = a * a + b * b;
    if (r > 9.0) {
      const double tau = 3.0 / std::sqrt(r);
      m[k] = tau * a * d[k];
      m[k + 1] = tau * b * d[k];
    }
  }
  return m;
}

}  // namespace

const std::vector<std::string> kShotFields = {
    "position",   "target",           "up",    "focal_length_mm",
    "f_number",   "focus_distance_m", "focus", "aperture_rotation_deg",
    "exposure_ev"};

double interpolateTrack(const std::vector<double>& t, const std::vector<double>& y, double at,
                        bool smooth) {
  if (at <= t.front()) return y.front();
  if (at >= t.back()) return y.back();
  size_t k = 0;
  while (t[k + 1] < at) ++k;
  const double h = t[k + 1] - t[k], s = (at - t[k]) / h;
  if (!smooth) return y[k] + s * (y[k + 1] - y[k]);
  const std::vector<double> m = monotoneTangents(t, y);
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * y[k] + (s3 - 2 * s2 + s) * h * m[k] +
         (-2 * s3 + 3 * s2) * y[k + 1] + (s3 - s2) * h * m[k + 1];
}

Shot parseShotFile(const std::string& path) {
  return parseShotText(readTextFile(path), path);
}

Shot parseShotText(const std::string& text, const std::string& path) {
  const Where where{path, "", ""};
  const json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) fail(where, "malformed JSON (a shot file is an object)");
  const std::vector<std::string> known = {
      "$schema",    "name",   "description",   "fps",
      "duration_s", "frames", "interpolation", "focus_speed_dioptres_per_s",
      "keys"};
  for (const auto& [key, value] : j.items())
    if (std::find(known.begin(), known.end(), key) == known.end())
      fail(where.withField(key), "unknown field" + suggestion(key, known));
  Shot shot;
  shot.path = path;
  if (j.contains("fps")) shot.fps = positiveNumber(j, "fps", where);
  if (j.contains("duration_s") == j.contains("frames"))
    fail(where.withField("duration_s"), "give duration_s or frames, one of them");
  double duration = 0.0;
  if (j.contains("frames")) {
    if (!j["frames"].is_number_integer() || j["frames"].get<int>() < 1)
      fail(where.withField("frames"),
           "expected a whole number of at least 1, got " + j["frames"].dump());
    shot.frames = j["frames"];
    duration = double(shot.frames - 1) / shot.fps;
  } else {
    duration = positiveNumber(j, "duration_s", where);
    shot.frames = std::max(1, int(std::lround(duration * shot.fps)));
  }
  if (j.contains("interpolation")) {
    const json& v = j["interpolation"];
    if (v != "smooth" && v != "linear")
      fail(where.withField("interpolation"), "expected \"smooth\" or \"linear\", got " + v.dump());
    shot.smooth = v == "smooth";
  }
  if (j.contains("focus_speed_dioptres_per_s"))
    shot.focusSpeedDioptresPerS = positiveNumber(j, "focus_speed_dioptres_per_s", where);
  if (!j.contains("keys") || !j["keys"].is_array() || j["keys"].empty())
    fail(where.withField("keys"), "expected a non-empty array of keys");
  bool focusKeys = false, distanceKeys = false;
  for (size_t i = 0; i < j["keys"].size(); ++i) {
    const json& k = j["keys"][i];
    const Where at = where.withField("keys[" + std::to_string(i) + "]");
    if (!k.is_object() || !k.contains("t"))
      fail(at, "expected an object with a time t and camera fields");
    const json& t = k["t"];
    if (!t.is_number() || !std::isfinite(t.get<double>()) || t.get<double>() < 0)
      fail(at.withField(at.field + ".t"), "expected a time >= 0 in seconds, got " + t.dump());
    ShotKey key{t.get<double>(), json::object()};
    if (key.t > duration + 1e-9)
      fail(at.withField(at.field + ".t"), "at " + formatNumber(key.t) +
                                              " s, past the shot's end at " +
                                              formatNumber(duration) + " s");
    if (!shot.keys.empty() && key.t <= shot.keys.back().t)
      fail(at.withField(at.field + ".t"), "keys must run forward in time: " + formatNumber(key.t) +
                                              " s after " + formatNumber(shot.keys.back().t) +
                                              " s");
    for (const auto& [field, value] : k.items()) {
      if (field == "t") continue;
      if (std::find(kShotFields.begin(), kShotFields.end(), field) == kShotFields.end())
        fail(at.withField(at.field + "." + field), "not a field a key may set" +
                                                       suggestion(field, kShotFields) +
                                                       "; known: " + join(kShotFields, ", "));
      checkKeyField(field, value, at.withField(at.field + "." + field));
      key.camera[field] = value;
    }
    if (key.camera.empty()) fail(at, "a key sets at least one camera field");
    focusKeys |= key.camera.contains("focus");
    distanceKeys |= key.camera.contains("focus_distance_m");
    shot.keys.push_back(std::move(key));
  }
  if (focusKeys && distanceKeys)
    fail(where.withField("keys"), "give focus or focus_distance_m keys, not both");
  return shot;
}

json shotFieldsAt(const Shot& shot, double t) {
  json out = json::object();
  for (const std::string& field : kShotFields) {
    std::vector<double> times;
    std::vector<json> values;
    for (const ShotKey& k : shot.keys)
      if (k.camera.contains(field)) {
        times.push_back(k.t);
        values.push_back(k.camera[field]);
      }
    if (times.empty()) continue;
    if (field == "focus") {  // held from its key to the next
      size_t i = 0;
      while (i + 1 < times.size() && times[i + 1] <= t) ++i;
      out[field] = values[i];
      continue;
    }
    const bool dioptres = field == "focus_distance_m";
    auto track = [&](size_t component, bool vector) {
      std::vector<double> y;
      for (const json& v : values) {
        const double x = vector ? v[component].get<double>() : v.get<double>();
        y.push_back(dioptres ? 1.0 / x : x);
      }
      const double v = interpolateTrack(times, y, t, shot.smooth);
      return dioptres ? 1.0 / v : v;
    };
    if (isVectorField(field))
      out[field] = json::array({track(0, true), track(1, true), track(2, true)});
    else
      out[field] = track(0, false);
  }
  return out;
}

std::vector<Camera> shotCameras(const Shot& shot, const json& block, const Scene& scene,
                                glm::ivec2 size, int last) {
  std::vector<Camera> cameras;
  double dioptres = 0.0;
  for (int frame = 0; frame <= last; ++frame) {
    json merged = block;
    const json fields = shotFieldsAt(shot, shot.timeOf(frame));
    if (fields.contains("focus")) merged.erase("focus_distance_m");
    if (fields.contains("focus_distance_m")) merged.erase("focus");
    merged.update(fields);
    const Where at{shot.path + ": frame " + std::to_string(frame), "", ""};
    Camera camera = resolveCamera(merged, scene, size, at);
    const bool byRay = !merged.contains("focus_distance_m");
    if (byRay && shot.focusSpeedDioptresPerS > 0) {
      // The ray's target approached at the autofocus' speed, from the first frame's.
      const double target = 1.0 / camera.focusDistanceM;
      const double step = shot.focusSpeedDioptresPerS / shot.fps;
      dioptres = frame == 0 ? target : dioptres + std::clamp(target - dioptres, -step, step);
      merged.erase("focus");
      merged["focus_distance_m"] = 1.0 / std::max(dioptres, 1e-9);
      camera = resolveCamera(merged, scene, size, at);
    }
    cameras.push_back(camera);
  }
  return cameras;
}

}  // namespace dof
