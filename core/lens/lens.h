#pragma once
// The camera and its thin-lens math, in one place for every pass and the command line.
// Convention (Blender/Cycles, Unreal, Unity): horizontal field of view
// 2·atan(S / 2f), no focus breathing, aperture diameter A = f/N, planar focus at Zf.
#include <cmath>
#include <glm/glm.hpp>
#include <limits>
#include <string>

namespace dof {

enum class CocModel {
  Physical,  // CoC = A·f·|Z−Zf| / (Z·Zf): the sensor where the focus plane images
  Thesis,    // CoC = A·f·|Z−Zf| / (Z·(Zf−f)): the thesis' eq. (2), larger by Zf/(Zf−f)
  Linear     // the artist's model engines expose: ramps between blur start and end distances
};

// The linear model's parameters (camera.near_blur_end_m ... camera.max_coc_percent): full near
// blur nearer than nearEnd, none from nearStart to farStart, full far blur beyond farEnd,
// linear in depth between. No lens: the accumulation buffer cannot render it.
struct LinearCoc {
  double nearEndM = 0.0;
  double nearStartM = 0.0;
  double farStartM = 0.0;
  double farEndM = 0.0;
  double maxCocPercent = 2.5;  // the largest CoC diameter, in % of the image width (Unreal's unit)
};

struct Camera {
  glm::dvec3 position{0.0, 0.0, 5.0};
  glm::dvec3 target{0.0, 0.0, 0.0};
  glm::dvec3 up{0.0, 1.0, 0.0};
  double focalLengthMm = 50.0;
  double sensorWidthMm = 36.0;
  double fNumber = 2.8;
  double focusDistanceM = 5.0;
  double nearM = 0.05;
  double farM = 1000.0;
  int apertureBlades = 0;  // 0 = circle
  double apertureRotationDeg = 0.0;
  CocModel cocModel = CocModel::Physical;
  LinearCoc linearCoc;
  double exposureEv = 0.0;  // linear radiance is scaled by 2^exposure before output
  // Pixels rendered past each edge of the image and cropped from the output: what lies outside
  // the frame but blurs into it (a foreground running off the frame's edge), as the lens sees it.
  int overscanPx = 0;

  double exposureScale() const { return std::exp2(exposureEv); }
};

// The lens of a camera on an image `widthPx` wide, in metres.
struct Lens {
  double f = 0.05;   // focal length
  double A = 0.0;    // aperture diameter
  double zf = 5.0;   // focus distance
  double S = 0.036;  // sensor width
  double W = 1.0;    // image width, pixels
  CocModel model = CocModel::Physical;
  LinearCoc linear;

  static Lens of(const Camera& camera, int widthPx);

  double pixelsPerMetre() const { return W / S; }
  // Diameter in pixels of the circle of confusion of a point at planar depth z (metres).
  double cocPixels(double z) const;
  // The same, negative in front of the focus (shaders/include/lens.glsl's signedCoc).
  double signedCocPixels(double z) const;
  // The limit of cocPixels as z → ∞: finite, A·f/Zf·W/S (A·f/(Zf−f)·W/S for the thesis; the
  // largest CoC for the linear model).
  double cocPixelsAtInfinity() const;
  // Hyperfocal distance and depth-of-field limits for an acceptable CoC of one pixel
  // (eq. 3–5); farLimit is +∞ when the focus is at or beyond the hyperfocal distance. For the
  // linear model the limits are where its blur starts, and there is no hyperfocal distance.
  double hyperfocal() const;
  double nearLimit() const;
  double farLimit() const;
  double horizontalFovRad() const;
  // The linear model's largest CoC diameter, pixels.
  double linearMaxCocPixels() const { return linear.maxCocPercent * 0.01 * W; }
  // The divisor of the CoC: Zf, or Zf − f for the thesis, kept above f/1000 so focus at the
  // lens gives a large finite CoC instead of a division by zero.
  double cocDenominator() const;
};

// The camera rendering `image` with its overscan: the sensor as much wider as the image, so a
// pixel (and a CoC in pixels) stays the same size.
Camera overscanned(const Camera& camera, glm::ivec2 image);
glm::ivec2 overscannedSize(const Camera& camera, glm::ivec2 image);

glm::dmat4 viewMatrix(const Camera& camera);
// Reversed-Z perspective for glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE): depth 1 at the near
// plane, 0 at the far plane, so float depth keeps its precision far away.
glm::dmat4 projectionMatrix(const Camera& camera, double aspect);
// The same frustum seen from a point `lensOffset` (metres, camera x right / y up) on the lens:
// sheared so the focus plane maps to the same pixels (the accumulation buffer's camera).
glm::dmat4 shearedProjectionMatrix(const Camera& camera, double aspect, glm::dvec2 lensOffset);
// Planar view depth of a reversed-Z window depth.
double linearDepthFromWindow(const Camera& camera, double windowDepth);
// The terms of that mapping, (a, b) with depth = b / (window + a): for a shader that maps
// depths itself.
glm::dvec2 windowDepthTerms(const Camera& camera);

constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace dof
