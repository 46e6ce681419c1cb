#pragma once
// How a draw of PSF sprites (shaders/splat/sprite_quad.glsl) is made: one point a sprite where
// every square of it fits the largest point size, else one quad (six vertices) a sprite. Either
// covers the texels the sprite touches (a point perhaps a row more, where its PSF gives nothing);
// a point costs llvmpipe one vertex and one primitive set-up instead of six and two.
#include <string>

#include "gl/gl.h"

namespace dof {

struct SpriteDraw {
  bool points;
  // The shader's SPRITE_POINTS define where `points`, to add to the program's defines.
  std::string define() const { return points ? "#define SPRITE_POINTS\n" : ""; }
  // Draws `sprites` sprites with the program in use.
  void draw(GLsizei sprites) const;
};

// For sprites whose squares are at most `widestTexels` texels on a side.
SpriteDraw spriteDrawFor(float widestTexels);

}  // namespace dof
