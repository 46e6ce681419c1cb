#pragma once
// Frames of colour and signed CoC built column by column, for the passes that gather (gather,
// sayg), and the profile their edges must have: the disc convolved with the edge.
#include <cmath>
#include <glm/glm.hpp>
#include <numbers>

#include "image/image_io.h"

namespace dof::test {

// The share of a disc of radius r whose centre lies `d` inside a half-plane's edge (d < 0:
// outside): the disc convolved with the edge, worked by hand.
inline double discOverEdge(double d, double r) {
  if (d >= r) return 1.0;
  if (d <= -r) return 0.0;
  const double a = std::abs(d);
  const double cap =
      (r * r * std::acos(a / r) - a * std::sqrt(r * r - a * a)) / (std::numbers::pi * r * r);
  return d >= 0 ? 1.0 - cap : cap;
}

struct CocFrame {
  int width, height;
  ImageF color{width, height, std::vector<float>(size_t(width) * height * 4, 1.0f)};
  ImageF coc{width, height, std::vector<float>(size_t(width) * height * 4, 0.0f)};

  // Columns [x0, x1) of every row take this colour and CoC.
  void columns(int x0, int x1, glm::vec3 c, float cocPx) {
    for (int y = 0; y < height; ++y)
      for (int x = x0; x < x1; ++x) {
        for (int i = 0; i < 3; ++i) color.at(x, y)[i] = c[i];
        coc.at(x, y)[0] = cocPx;
      }
  }
};

}  // namespace dof::test
