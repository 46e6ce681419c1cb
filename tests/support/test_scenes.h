#pragma once
// Small synthetic scenes for pass tests.
#include <glm/glm.hpp>
#include <vector>

#include "lens/lens.h"
#include "scene/scene.h"

namespace dof::test {

struct TestQuad {
  glm::vec2 min;  // x, y extent in the plane z = depth (world units)
  glm::vec2 max;
  float z;  // plane position, facing +z
  glm::vec3 color;
};

// Unlit quads facing +z (a camera at the origin looking down −z sees them front on).
Scene quadScene(const std::vector<TestQuad>& quads);

// A camera at the origin looking down −z with this lens, near 0.1, far 100.
Camera originCamera(double focalMm, double fNumber, double focusM);

}  // namespace dof::test
