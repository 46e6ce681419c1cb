#include "scene/view_settings.h"

#include <cmath>
#include <filesystem>

#include "base/text.h"
#include "scene/autofocus.h"

namespace dof {

const std::vector<std::string> kCameraFields = {"position",
                                                "target",
                                                "up",
                                                "focal_length_mm",
                                                "sensor_width_mm",
                                                "f_number",
                                                "focus_distance_m",
                                                "focus",
                                                "near",
                                                "far",
                                                "aperture_blades",
                                                "aperture_rotation_deg",
                                                "coc_model",
                                                "exposure_ev",
                                                "overscan_px",
                                                "near_blur_end_m",
                                                "near_blur_start_m",
                                                "far_blur_start_m",
                                                "far_blur_end_m",
                                                "max_coc_percent"};
const std::vector<std::string> kBackgroundFields = {"color", "environment", "ambient"};

namespace {

// From the front, a little to the right and above: the framing's direction from its target.
const glm::dvec3 kThreeQuarterView{0.55, 0.45, 1.0};

class BlockReader {
 public:
  BlockReader(const nlohmann::json& block, const std::string& name, const Where& where)
      : block_(block), name_(name), where_(where) {}

  bool has(const char* key) const { return block_.contains(key); }
  Where at(const std::string& key) const { return where_.withField(name_ + "." + key); }

  double number(const char* key, double fallback, double min, bool exclusiveMin) const {
    if (!has(key)) return fallback;
    const auto& v = block_[key];
    if (!v.is_number() || !std::isfinite(v.get<double>()))
      fail(at(key), "expected a finite number, got " + v.dump());
    const double x = v.get<double>();
    if (exclusiveMin ? !(x > min) : !(x >= min))
      fail(at(key), "must be " + std::string(exclusiveMin ? "> " : ">= ") + formatNumber(min) +
                        ", got " + v.dump());
    return x;
  }

  glm::dvec3 vec3(const char* key, glm::dvec3 fallback) const {
    if (!has(key)) return fallback;
    const auto& v = block_[key];
    if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() ||
        !v[2].is_number())
      fail(at(key), "expected [x, y, z], got " + v.dump());
    glm::dvec3 out(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
    if (!std::isfinite(out.x) || !std::isfinite(out.y) || !std::isfinite(out.z))
      fail(at(key), "must be finite, got " + v.dump());
    return out;
  }

  void checkKnown(const std::vector<std::string>& known) const {
    for (const auto& [key, value] : block_.items())
      if (std::find(known.begin(), known.end(), key) == known.end())
        fail(at(key), "unknown field" + suggestion(key, known));
  }

 private:
  const nlohmann::json& block_;
  std::string name_;
  Where where_;
};

// Defaults follow the focus: sharp only at it, full blur at half and at twice its distance.
LinearCoc resolveLinearCoc(const BlockReader& r, double focusM) {
  LinearCoc l;
  l.nearStartM = r.number("near_blur_start_m", focusM, 0.0, false);
  l.nearEndM = r.number("near_blur_end_m", std::min(0.5 * focusM, l.nearStartM), 0.0, false);
  l.farStartM = r.number("far_blur_start_m", std::max(focusM, l.nearStartM), 0.0, false);
  l.farEndM = r.number("far_blur_end_m", std::max(2.0 * focusM, l.farStartM), 0.0, false);
  l.maxCocPercent = r.number("max_coc_percent", l.maxCocPercent, 0.0, false);
  if (l.nearEndM > l.nearStartM)
    fail(r.at("near_blur_end_m"),
         "must not exceed near_blur_start_m (" + formatNumber(l.nearStartM) + ")");
  if (l.farStartM < l.nearStartM)
    fail(r.at("far_blur_start_m"),
         "must not be under near_blur_start_m (" + formatNumber(l.nearStartM) + ")");
  if (l.farEndM < l.farStartM)
    fail(r.at("far_blur_end_m"),
         "must not be under far_blur_start_m (" + formatNumber(l.farStartM) + ")");
  if (l.maxCocPercent > 100.0)
    fail(r.at("max_coc_percent"), "must be at most 100, got " + formatNumber(l.maxCocPercent));
  return l;
}

// The planar depth of a named node's centre ({"node": NAME}): a focus that follows it as the
// camera moves.
double nodeFocus(const BlockReader& r, const nlohmann::json& v, const Scene& scene,
                 const Camera& c) {
  if (v.size() != 1 || !v.contains("node") || !v["node"].is_string())
    fail(r.at("focus"), "expected {\"node\": NAME}, got " + v.dump());
  const std::string name = v["node"];
  const auto it = scene.nodes.find(name);
  if (it == scene.nodes.end()) {
    // A file may name thousands: the first 20 in order, and how many more.
    std::vector<std::string> names;
    for (const auto& [n, node] : scene.nodes)
      if (names.size() < 20) names.push_back(n);
    if (scene.nodes.size() > 20)
      names.push_back("and " + std::to_string(scene.nodes.size() - 20) + " more");
    fail(r.at("focus"),
         "the scene has no node named '" + name + "' (" +
             (names.empty() ? std::string("it names none") : "named: " + join(names, ", ")) + ")");
  }
  if (it->second.count > 1)
    fail(r.at("focus"),
         std::to_string(it->second.count) + " nodes are named '" + name + "': a focus follows one");
  if (it->second.animated)
    fail(r.at("focus"), "node '" + name +
                            "' is moved by the file's animation, which dofgraph does not play: "
                            "a focus on it would follow where it rests");
  const glm::dvec3 forward = glm::normalize(c.target - c.position);
  const double depth = glm::dot(glm::dvec3(it->second.centre) - c.position, forward);
  if (!(depth > 0))
    fail(r.at("focus"),
         "node '" + name + "' is behind the camera (" + formatNumber(depth) + " m along its view)");
  return depth;
}

// The focus: focus_distance_m where given; else the scene's own (a built-in scene's); else what
// the ray through `focus` (a pixel, or "auto": the centre) meets, the camera's target distance
// where that ray sees only sky. A pixel the user names that sees only sky is their mistake.
double resolveFocus(const BlockReader& r, const nlohmann::json& block, const Scene& scene,
                    const Camera& c, glm::ivec2 size, double targetDistance) {
  if (r.has("focus") && r.has("focus_distance_m"))
    fail(r.at("focus"), "give focus or focus_distance_m, not both");
  if (r.has("focus_distance_m")) return r.number("focus_distance_m", 0.0, 0.0, true);
  glm::dvec2 pixel = glm::dvec2(size) * 0.5;
  if (r.has("focus") && block["focus"].is_object()) return nodeFocus(r, block["focus"], scene, c);
  if (r.has("focus")) {
    const auto& v = block["focus"];
    const bool isPixel = v.is_array() && v.size() == 2 && v[0].is_number() && v[1].is_number();
    if (!(v == "auto") && !isPixel)
      fail(r.at("focus"), "expected \"auto\", a pixel [x, y] or {\"node\": NAME}, got " + v.dump());
    if (isPixel) {
      pixel = glm::dvec2(v[0].get<double>(), v[1].get<double>()) + 0.5;
      if (!(pixel.x > 0 && pixel.x < size.x && pixel.y > 0 && pixel.y < size.y))
        fail(r.at("focus"), "pixel " + v.dump() + " is outside the " + std::to_string(size.x) +
                                "x" + std::to_string(size.y) + " image");
    }
  } else if (scene.camera && scene.camera->focusDistanceM) {
    return *scene.camera->focusDistanceM;
  }
  if (const auto depth = autofocusDepth(scene, c, size, pixel)) return *depth;
  if (r.has("focus") && block["focus"].is_array())
    fail(r.at("focus"), "the ray through pixel " + block["focus"].dump() +
                            " meets nothing (sky): give focus_distance_m");
  return targetDistance;
}

// The largest CoC of anything the lens may see past the frame's edge: the background's at
// infinity, or the nearest geometry's where it lies before the focus.
double largestCoc(const Scene& scene, const Camera& c, int width) {
  const Lens lens = Lens::of(c, width);
  double largest = lens.cocPixelsAtInfinity();
  if (scene.vertices.empty()) return largest;
  const glm::dvec3 forward = glm::normalize(c.target - c.position);
  double nearest = kInfinity;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 p((corner & 1) ? scene.boundsMax.x : scene.boundsMin.x,
                       (corner & 2) ? scene.boundsMax.y : scene.boundsMin.y,
                       (corner & 4) ? scene.boundsMax.z : scene.boundsMin.z);
    nearest = std::min(nearest, glm::dot(p - c.position, forward));
  }
  return std::max(largest, lens.cocPixels(std::max(nearest, c.nearM)));
}

// overscan_px: a number, or "auto": the pixels past the edge whose splats can reach the frame
// (a splat of radius R centred k + ½ px outside reaches the first pixel where R > k + ½), at
// most a 32nd of the width, where the measured gain levels off (docs/benchmark.md, "The
// frame's edge"), rounded up to even.
int resolveOverscan(const BlockReader& r, const nlohmann::json& block, const Scene& scene,
                    const Camera& c, glm::ivec2 size) {
  constexpr const char* kExpected = "must be \"auto\" or a whole number of pixels from 0 to 4096";
  if (r.has("overscan_px") && block["overscan_px"].is_string()) {
    if (block["overscan_px"] != "auto") fail(r.at("overscan_px"), kExpected);
    const double reach = std::ceil(std::max(largestCoc(scene, c, size.x) / 2.0 - 0.5, 0.0));
    const int overscan = static_cast<int>(std::min(reach, std::ceil(size.x / 32.0)));
    return overscan + overscan % 2;  // even, so a half-resolution pass crops whole texels
  }
  const double overscan = r.number("overscan_px", 0.0, 0.0, false);
  if (overscan != std::floor(overscan) || overscan > 4096) fail(r.at("overscan_px"), kExpected);
  return static_cast<int>(overscan);
}

}  // namespace

Camera resolveCamera(const nlohmann::json& block, const Scene& scene, glm::ivec2 size,
                     const Where& where) {
  const BlockReader r(block, "camera", where);
  r.checkKnown(kCameraFields);
  Camera c;
  const double aspect = static_cast<double>(size.x) / size.y;

  // The lens first: the framing below fits the field of view.
  c.sensorWidthMm = r.number("sensor_width_mm", c.sensorWidthMm, 0.0, true);
  if (!r.has("focal_length_mm") && scene.camera && scene.camera->yfovRad) {
    // Sensor height is sensor width / aspect; f follows from the vertical field of view.
    c.focalLengthMm = (c.sensorWidthMm / aspect) / (2.0 * std::tan(*scene.camera->yfovRad / 2.0));
  }
  c.focalLengthMm = r.number("focal_length_mm", c.focalLengthMm, 0.0, true);
  c.fNumber = r.number("f_number", c.fNumber, 0.0, true);

  // Placement: the scene's camera, else a three-quarter view from above of what matters (the
  // framing box leaves out a ground plane kilometres wide), the box's sphere filling the
  // narrower field of view.
  const glm::dvec3 lo(scene.framingMin), hi(scene.framingMax);
  const glm::dvec3 center = (lo + hi) * 0.5;
  const double radius = std::max(glm::length(hi - lo) * 0.5, 1e-3);
  if (scene.camera) {
    c.position = scene.camera->position;
    c.target = scene.camera->target;
    c.up = scene.camera->up;
  } else {
    const double halfFov =
        std::atan(c.sensorWidthMm / (2.0 * c.focalLengthMm) / std::max(1.0, aspect));
    c.target = center;
    c.position = center + glm::normalize(kThreeQuarterView) * (radius / std::sin(halfFov));
  }
  c.position = r.vec3("position", c.position);
  c.target = r.vec3("target", c.target);
  c.up = r.vec3("up", c.up);
  const glm::dvec3 forward = c.target - c.position;
  if (glm::length(forward) < 1e-12) fail(r.at("target"), "equals the camera position");
  if (glm::length(glm::cross(forward, c.up)) < 1e-12 * glm::length(forward))
    fail(r.at("up"), "is parallel to the view direction");

  double nearFallback = c.nearM, farFallback = c.farM;
  if (scene.camera && scene.camera->nearM) nearFallback = *scene.camera->nearM;
  if (scene.camera && scene.camera->farM) farFallback = *scene.camera->farM;
  if (!scene.camera) {
    // Near from what is framed, far to the whole scene (the ground plane's far edge too).
    const double distance = glm::length(c.position - center);
    const glm::dvec3 allLo(scene.boundsMin), allHi(scene.boundsMax);
    const double reach =
        glm::length(c.position - (allLo + allHi) * 0.5) + glm::length(allHi - allLo) * 0.5;
    nearFallback = std::max(1e-3, (distance - radius) * 0.1);
    farFallback = std::max(nearFallback * 10.0, reach * 1.5);
  }
  c.nearM = r.number("near", nearFallback, 0.0, true);
  c.farM = r.number("far", std::max(farFallback, c.nearM * 2.0), 0.0, true);
  if (!(c.farM > c.nearM))
    fail(r.at("far"), "must be greater than near (" + formatNumber(c.nearM) + ")");
  c.focusDistanceM = resolveFocus(r, block, scene, c, size, glm::length(forward));

  const double blades = r.number("aperture_blades", c.apertureBlades, 0.0, false);
  if (blades != std::floor(blades) || blades == 1 || blades == 2 || blades > 64)
    fail(r.at("aperture_blades"), "must be 0 (a circle) or a whole number from 3 to 64");
  c.apertureBlades = static_cast<int>(blades);
  c.apertureRotationDeg =
      r.number("aperture_rotation_deg", c.apertureRotationDeg, -kInfinity, false);
  c.exposureEv = r.number("exposure_ev", c.exposureEv, -kInfinity, false);
  if (r.has("coc_model")) {
    const auto& v = block["coc_model"];
    if (v == "physical") {
      c.cocModel = CocModel::Physical;
    } else if (v == "thesis") {
      c.cocModel = CocModel::Thesis;
    } else if (v == "linear") {
      c.cocModel = CocModel::Linear;
    } else {
      fail(r.at("coc_model"), "expected \"physical\", \"thesis\" or \"linear\", got " + v.dump());
    }
  }
  c.linearCoc = resolveLinearCoc(r, c.focusDistanceM);
  c.overscanPx = resolveOverscan(r, block, scene, c, size);
  return c;
}

Background resolveBackground(const nlohmann::json& block, const Where& where) {
  const BlockReader r(block, "background", where);
  r.checkKnown(kBackgroundFields);
  Background b;
  const glm::dvec3 color = r.vec3("color", glm::dvec3(0.0));
  if (color.x < 0 || color.y < 0 || color.z < 0) fail(r.at("color"), "must not be negative");
  b.color = glm::vec3(color);
  b.ambient = static_cast<float>(r.number("ambient", b.ambient, 0.0, false));
  if (r.has("environment")) {
    const auto& v = block["environment"];
    if (!v.is_string()) fail(r.at("environment"), "expected a path to an .hdr file");
    b.environmentPath = v.get<std::string>();
    if (!std::filesystem::is_regular_file(b.environmentPath))
      fail(r.at("environment"), b.environmentPath + ": file not found");
  }
  return b;
}

}  // namespace dof
