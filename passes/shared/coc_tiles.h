#pragma once
// The CoC by 16-px tiles, for passes that gather: each tile's largest far and near radius
// (read back, so the frame says how many tiles have a blur), and each tile's reach: the largest
// radius of any tile whose blur reaches it. Sampled bilinearly, the reach has no seam where it
// steps between tiles. Both live in internal slots of the pass that uses them (slots()).
#include <glm/glm.hpp>
#include <vector>

#include "graph/pass.h"

namespace dof {

struct CocTileStats {
  int tiles = 0;
  int farBlurred = 0;  // tiles whose largest far radius is at least `blurredRadius`
  int nearBlurred = 0;
  glm::vec2 largest{0.0f};  // the frame's largest far and near radius, pixels
};

class CocTiles {
 public:
  static constexpr int kTilePx = 16;  // shaders/include/coc_tiles.comp's workgroup

  // The internal slots a pass that uses the tiles declares: "coc_tiles", and "coc_reach"
  // where it dilates them.
  static std::vector<SlotDecl> slots(bool withReach = true);
  // Tile maxima of `coc` (signed CoC diameter, an image `size` large).
  CocTileStats classify(PassContext& ctx, GLuint coc, glm::ivec2 size, float blurredRadius);
  // The reach over the fields `fields` picks (1 where one counts: far, near).
  void dilate(PassContext& ctx, glm::vec2 fields) const;
  // Binds the reach, bilinear, to texture unit `unit`; unbindReach gives the unit back its
  // own filtering (graph textures are shared: their parameters stay as created).
  void bindReach(PassContext& ctx, GLuint unit);
  static void unbindReach(GLuint unit) { glBindSampler(unit, 0); }
  // Counted under "tiles", "tiles_far_blurred", "tiles_near_blurred".
  static void report(PassContext& ctx, const CocTileStats& stats);

 private:
  glm::ivec2 count_{0};
  CocTileStats stats_;
  GlSampler bilinear_;
};

}  // namespace dof
