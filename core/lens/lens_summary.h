#pragma once
// The lens and camera as a render uses them, in the units people read: what `dofgraph lens`
// prints and the Python module's Renderer.lens() returns.
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "lens/lens.h"

namespace dof {

struct LensSummary {
  glm::ivec2 image{0};  // pixels
  double focalLengthMm = 0.0;
  double fNumber = 0.0;
  double apertureDiameterMm = 0.0;
  double sensorWidthMm = 0.0;
  double horizontalFovDeg = 0.0;
  double verticalFovDeg = 0.0;
  double focusDistanceM = 0.0;  // +inf: focused at infinity
  int blades = 0;               // 0: a circular aperture
  double apertureRotationDeg = 0.0;
  std::string cocModel;  // physical, thesis, linear
  int overscanPx = 0;
  // The physical and thesis models:
  double hyperfocalM = 0.0;
  double nearLimitM = 0.0;
  double farLimitM = 0.0;
  double cocAtInfinityPx = 0.0;
  // The linear model:
  double nearEndM = 0.0, nearStartM = 0.0, farStartM = 0.0, farEndM = 0.0;
  double largestCocPx = 0.0;
  double largestCocPercent = 0.0;
};

LensSummary summarizeLens(const Camera& camera, glm::ivec2 image);
// As JSON (render --lens-json, the Python module's lens()): snake_case keys, lengths in mm,
// distances in m, null for infinity; with the camera's position, target and up.
nlohmann::json lensJson(const LensSummary& lens, const Camera& camera);

}  // namespace dof
