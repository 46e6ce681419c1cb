#pragma once
// A box of pixels, as the forward pass draws, resolves and tiles its anti-aliased render.
#include <glm/glm.hpp>
#include <vector>

namespace dof {

// lo included, hi excluded.
struct PixelBox {
  glm::ivec2 lo{0, 0}, hi{0, 0};
  glm::ivec2 size() const { return hi - lo; }
  double area() const { return double(size().x) * size().y; }
  PixelBox scaled(int by) const { return {lo * by, hi * by}; }
  PixelBox shifted(glm::ivec2 by) const { return {lo + by, hi + by}; }
  // Empty where they do not overlap.
  PixelBox intersect(PixelBox o) const {
    const PixelBox both{glm::max(lo, o.lo), glm::min(hi, o.hi)};
    return both.size().x > 0 && both.size().y > 0 ? both : PixelBox{};
  }
  bool covers(glm::ivec2 image) const { return area() >= double(image.x) * image.y; }
  // The cells of the grid of `px` pixels from (0, 0) that the box overlaps (so a box within
  // the first cell is drawn from the image's origin, as the whole image would be).
  std::vector<PixelBox> tiles(glm::ivec2 px) const {
    std::vector<PixelBox> all;
    for (int y = lo.y / px.y * px.y; y < hi.y; y += px.y)
      for (int x = lo.x / px.x * px.x; x < hi.x; x += px.x)
        all.push_back({{x, y}, glm::ivec2(x, y) + px});
    return all;
  }
};

}  // namespace dof
