#pragma once
// Splats of a flat background left out. Where the scene's background is one colour (no
// environment), a pixel that sums nothing but splats of that colour normalizes to that colour
// whatever their weights: a splat of the background's colour whose every pixel reached is such
// a pixel changes nothing but a weight. Such splats are not drawn (found by 8-px tile: its
// background splats' reach against the reach of everything else around, in-focus pixels
// included), and the pixels they would have reached take the colour once, a quad a tile. A
// clear sky out of focus costs a few hundred quads instead of a sprite a pixel.
// shaders/splat/flat_background.glsl holds the test the draws share.
#include <glm/glm.hpp>
#include <vector>

#include "gl/gl.h"
#include "graph/pass.h"
#include "splat/sprite_pyramid.h"

namespace dof {

struct FlatBackgroundFrame {
  uint32_t splatCount = 0;
  float largestCoc = 0.0f;
  glm::vec3 color{0.0f};  // the background's, as the splats carry it (exposed)
  bool nearLayer = false;
  GLuint sharp = 0;  // the in-focus nodes resolved in place
};

class FlatBackground {
 public:
  // The internal slots of the pass that leaves flat splats out: "flat_tiles", "flat_count".
  static std::vector<SlotDecl> slots();
  // Finds this frame's flat tiles (after the pyramid is prepared: the reach of a merged splat
  // depends on its level).
  void classify(PassContext& ctx, const SpritePyramid& pyramid, const FlatBackgroundFrame& frame);
  // Every splat drawn this frame.
  void disable() { enabled_ = false; }
  // Sets the uniforms of shaders/splat/flat_background.glsl on `program` and binds the tiles.
  void bind(GLuint program) const;
  // Adds the background's colour, weight one, over each flat tile's reach into `accum`; returns
  // how many tiles were flat.
  uint32_t fill(PassContext& ctx, GLuint accum) const;

 private:
  int tileCount() const { return tiles_.x * tiles_.y; }
  // Three words a tile: the two reaches and the flag (shaders/splat/flat_background.glsl).
  size_t tilesBytes() const { return size_t(tileCount()) * 3 * sizeof(uint32_t); }
  bool enabled_ = false;
  glm::ivec2 image_{0};
  glm::ivec2 tiles_{0};
  glm::vec3 color_{0.0f};
  bool nearLayer_ = false;
  float largestCoc_ = 0.0f;
  GLuint reach_ = 0;    // this frame's flat_tiles: shaders/splat/flat_background.glsl's flatTiles
  GLuint counter_ = 0;  // and flat_count: flat tiles found
};

}  // namespace dof
