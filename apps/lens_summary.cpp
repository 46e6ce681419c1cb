#include "lens_summary.h"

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

}  // namespace dof
