#include "lens/lens_summary.h"

#include <cmath>

namespace dof {
namespace {

const char* cocModelName(CocModel model) {
  switch (model) {
    case CocModel::Thesis:
      return "thesis";
    case CocModel::Linear:
      return "linear";
    case CocModel::Physical:
      break;
  }
  return "physical";
}

double degrees(double radians) {
  return radians * 180.0 / 3.14159265358979;
}

}  // namespace

LensSummary summarizeLens(const Camera& camera, glm::ivec2 image) {
  const Lens lens = Lens::of(camera, image.x);
  LensSummary s;
  s.image = image;
  s.focalLengthMm = camera.focalLengthMm;
  s.fNumber = camera.fNumber;
  s.apertureDiameterMm = lens.A * 1e3;
  s.sensorWidthMm = camera.sensorWidthMm;
  s.horizontalFovDeg = degrees(lens.horizontalFovRad());
  s.verticalFovDeg =
      degrees(2.0 * std::atan(std::tan(lens.horizontalFovRad() / 2.0) * image.y / image.x));
  s.focusDistanceM = lens.zf;
  s.blades = camera.apertureBlades;
  s.apertureRotationDeg = camera.apertureRotationDeg;
  s.cocModel = cocModelName(camera.cocModel);
  s.overscanPx = camera.overscanPx;
  if (camera.cocModel == CocModel::Linear) {
    const LinearCoc& l = camera.linearCoc;
    s.nearEndM = l.nearEndM;
    s.nearStartM = l.nearStartM;
    s.farStartM = l.farStartM;
    s.farEndM = l.farEndM;
    s.largestCocPx = lens.linearMaxCocPixels();
    s.largestCocPercent = l.maxCocPercent;
  } else {
    s.hyperfocalM = lens.hyperfocal();
    s.nearLimitM = lens.nearLimit();
    s.farLimitM = lens.farLimit();
    s.cocAtInfinityPx = lens.cocPixelsAtInfinity();
  }
  return s;
}

nlohmann::json lensJson(const LensSummary& s, const Camera& camera) {
  // JSON has no infinity: null stands for it.
  auto distance = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
  auto point = [](glm::dvec3 v) { return nlohmann::json::array({v.x, v.y, v.z}); };
  nlohmann::json j = {{"width_px", s.image.x},
                      {"height_px", s.image.y},
                      {"position", point(camera.position)},
                      {"target", point(camera.target)},
                      {"up", point(camera.up)},
                      {"focal_length_mm", s.focalLengthMm},
                      {"f_number", s.fNumber},
                      {"aperture_diameter_mm", s.apertureDiameterMm},
                      {"sensor_width_mm", s.sensorWidthMm},
                      {"horizontal_fov_deg", s.horizontalFovDeg},
                      {"vertical_fov_deg", s.verticalFovDeg},
                      {"focus_distance_m", distance(s.focusDistanceM)},
                      {"blades", s.blades},
                      {"aperture_rotation_deg", s.apertureRotationDeg},
                      {"coc_model", s.cocModel},
                      {"overscan_px", s.overscanPx}};
  if (s.cocModel == "linear") {
    j["near_end_m"] = distance(s.nearEndM);
    j["near_start_m"] = distance(s.nearStartM);
    j["far_start_m"] = distance(s.farStartM);
    j["far_end_m"] = distance(s.farEndM);
    j["largest_coc_px"] = s.largestCocPx;
  } else {
    j["hyperfocal_m"] = distance(s.hyperfocalM);
    j["near_limit_m"] = distance(s.nearLimitM);
    j["far_limit_m"] = distance(s.farLimitM);
    j["coc_at_infinity_px"] = s.cocAtInfinityPx;
  }
  return j;
}

}  // namespace dof
