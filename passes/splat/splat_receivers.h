#pragma once
// What each pixel's nearest surface is, for the splats behind the focus plane to be kept from
// the pixels it hides them from (shaders/splat/sprite.frag's passedByReceiver: one tap along the
// thin-lens ray through that surface's depth). Without it the splats of a far background and of
// the nodes hidden behind a nearer surface are averaged into that surface's own splats wherever
// their sprites reach: a leaf nearly in focus takes the sky's colour 20 px in from its edge
// (docs/behind_reach.md). A pixel's value is its nearest node's CoC where that node lies behind
// the focus plane and covers the pixel wholly, or is a parted pixel's own part (with the share of
// the pixel it covers, which it hides from that much of a ray); zero where in-focus nodes
// resolved in place cover it wholly; elsewhere (no node, the near field, a translucent node) no
// limit. A pyramid level's texel takes the largest of its four finer texels' (the farthest
// surface), so a merged sprite is never kept from a texel that one of its pixels sees it from.
// The pixels' level is the internal texture "receivers"; the coarse levels share the atlas
// "coarse_receivers", laid out as the pyramid's (each level at its x, from row 0).
#include <glm/glm.hpp>
#include <vector>

#include "gl/gl.h"
#include "graph/pass.h"
#include "splat/sprite_pyramid.h"

namespace dof {

class SplatReceivers {
 public:
  // The internal slots of the pass that limits the reach: "receivers", "coarse_receivers".
  static std::vector<SlotDecl> slots();
  // Finds the nearest surface of every pixel and of every level of `pyramid` drawn on, from the
  // splat list and the in-focus nodes resolved in place (`sharp`).
  void build(PassContext& ctx, const SpritePyramid& pyramid, uint32_t splatCount, GLuint sharp);
  // Binds those of level `level` for shaders/splat/sprite.frag's `program`.
  void bind(PassContext& ctx, GLuint program, int level) const;
  // Those of the pixels (level 0).
  static GLuint pixels(PassContext& ctx) { return ctx.resource("receivers").id(); }

 private:
  // Where level `level` lies: its texture (R32UI: the CoC in pixels, float bits ordered as
  // uints) and its region of it (origin, size).
  struct Level {
    GLuint texture;
    glm::ivec4 box;
  };
  Level level(PassContext& ctx, int level) const;

  std::vector<glm::ivec4> boxes_;  // each level's region, level 0 the whole image
};

}  // namespace dof
