#pragma once
// How the viewer's mouse and keys change the camera: orbit, pan and dolly about the target,
// and the lens in the steps a photographer knows (full f-stops, common focal lengths).
#include <glm/glm.hpp>

#include "lens/lens.h"

namespace dof::viewer {

// Turns the camera about its target: yaw about `up`, pitch about the camera's right axis,
// kept a degree short of looking straight along `up`.
Camera orbit(const Camera& camera, double yawRad, double pitchRad);
// Slides camera and target across the view so the point at the target's distance follows a
// drag of `pixels` (x right, y down) on an image `size` big.
Camera pan(const Camera& camera, glm::dvec2 pixels, glm::ivec2 size);
// Moves the camera toward the target (steps > 0) or away, 15% of the distance a step; the
// focus distance stays (a real camera's does).
Camera dolly(const Camera& camera, double steps);

// The next full stop above (direction > 0) or below the f-number, within f/0.7 to f/64.
double stepFNumber(double fNumber, int direction);
// The next common focal length (10 to 600 mm) above or below.
double stepFocalLength(double focalLengthMm, int direction);
// Aperture blades cycle 0 (a circle), 5, 6, 8; any other count goes to 0.
int nextBlades(int blades);

}  // namespace dof::viewer
