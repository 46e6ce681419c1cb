#pragma once
// How far a splat behind the focus plane reaches each pixel. Behind the focus plane a surface
// hides what lies farther back except within its own blur: the lens sees past a surface whose
// CoC is c only within c/2 of its edge. So a splat of CoC c_s reaches a pixel whose nearest
// surface has CoC c_p only within min(c_s, c_p)/2 (and a texel to fade out), the rule the
// scatter-as-gather filters take from it (Jimenez 2014, McGuire 2012). Without it the splats of
// a far background and of the nodes hidden behind a near surface are averaged into that
// surface's own splats wherever their sprites reach: a leaf nearly in focus takes the sky's
// colour 20 px in from its edge. Each pixel's reach is its nearest node's CoC (in front of the
// focus plane, or no node: no limit; an in-focus node resolved in place: zero); a pyramid
// level's texel takes the widest of its pixels', so a level never hides what one of them sees.
#include <glm/glm.hpp>
#include <vector>

#include "gl/gl.h"
#include "graph/pass.h"
#include "splat/sprite_pyramid.h"

namespace dof {

class SplatReceivers {
 public:
  // Finds the reach of every pixel and every level of `pyramid` drawn on, from the splat list
  // and the in-focus nodes resolved in place (`sharp`).
  void build(PassContext& ctx, const SpritePyramid& pyramid, uint32_t splatCount, GLuint sharp);
  // Binds the reach of level `level` for shaders/splat/sprite.frag's `program`.
  void bind(GLuint program, int level) const;
  size_t bytes() const;

 private:
  void prepare(const SpritePyramid& pyramid, glm::ivec2 image);

  glm::ivec2 image_{0};
  std::vector<glm::ivec2> sizes_;
  std::vector<GlTexture> levels_;  // R32UI: the reach in pixels, float bits (ordered as uints)
};

}  // namespace dof
