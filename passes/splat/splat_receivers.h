#pragma once
// What each pixel's nearest surface is, for the splats behind the focus plane to be kept from
// the pixels it hides them from (shaders/splat/sprite.frag's hiddenByReceiver: one tap along the
// thin-lens ray through that surface's depth). Without it the splats of a far background and of
// the nodes hidden behind a nearer surface are averaged into that surface's own splats wherever
// their sprites reach: a leaf nearly in focus takes the sky's colour 20 px in from its edge
// (docs/behind_reach.md). A pixel's value is its nearest node's CoC where that node lies behind
// the focus plane and covers the pixel wholly; zero where in-focus nodes resolved in place cover
// it wholly; elsewhere (no node, the near field, a translucent node, a pixel partly in focus) no
// limit. A pyramid level's texel takes the largest of its four finer texels' (the farthest
// surface), so a merged sprite is never kept from a texel that one of its pixels sees it from.
#include <glm/glm.hpp>
#include <vector>

#include "gl/gl.h"
#include "graph/pass.h"
#include "splat/sprite_pyramid.h"

namespace dof {

class SplatReceivers {
 public:
  // Finds the nearest surface of every pixel and of every level of `pyramid` drawn on, from the
  // splat list and the in-focus nodes resolved in place (`sharp`).
  void build(PassContext& ctx, const SpritePyramid& pyramid, uint32_t splatCount, GLuint sharp);
  // Binds those of level `level` for shaders/splat/sprite.frag's `program`.
  void bind(GLuint program, int level) const;
  // Those of the pixels (level 0).
  GLuint pixels() const { return levels_.front().id(); }
  size_t bytes() const;

 private:
  void prepare(const SpritePyramid& pyramid, glm::ivec2 image);

  glm::ivec2 image_{0};
  std::vector<glm::ivec2> sizes_;
  std::vector<GlTexture> levels_;  // R32UI: the CoC in pixels, float bits (ordered as uints)
};

}  // namespace dof
