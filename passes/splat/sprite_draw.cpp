#include "splat/sprite_draw.h"

#include <cmath>

namespace dof {

SpriteDraw spriteDrawFor(float widestTexels) {
  GLfloat range[2] = {1, 1};
  glGetFloatv(GL_POINT_SIZE_RANGE, range);
  // A point's side is its sprite's size rounded out to whole texels either side, one more on
  // the target's edge (sprite_quad.glsl): at most three more.
  return {.points = std::isfinite(widestTexels) && widestTexels + 3.0f <= range[1]};
}

void SpriteDraw::draw(GLsizei sprites) const {
  const GlVertexArray vao = createVertexArray();
  glBindVertexArray(vao.id());
  if (points) {
    glEnable(GL_PROGRAM_POINT_SIZE);
    glDrawArrays(GL_POINTS, 0, sprites);
    glDisable(GL_PROGRAM_POINT_SIZE);
  } else {
    glDrawArrays(GL_TRIANGLES, 0, 6 * sprites);
  }
  glBindVertexArray(0);
}

}  // namespace dof
