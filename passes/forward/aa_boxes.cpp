#include "forward/aa_boxes.h"

#include "lens/lens_uniforms.h"

namespace dof {

AaBoxes findAaBoxes(PassContext& ctx, const VisibleCoc& seen, float aaCocPx, float msCocPx) {
  const glm::ivec2 out = ctx.outputSize();
  const PixelBox whole{{0, 0}, out}, empty{{0, 0}, {0, 0}};
  if (seen.largest < aaCocPx) return {whole, whole};
  if (seen.least >= aaCocPx) return {empty, empty};
  const GLuint program = ctx.program({"forward/aa_region.comp"});
  setLensUniforms(program, ctx.lens(), 1e30);
  glProgramUniform2f(program, uniformLocation(program, "u_cocPx"), aaCocPx, msCocPx);
  const int none[8] = {out.x, out.y, -1, -1, out.x, out.y, -1, -1};
  static_assert(sizeof(none) == kAaBoxBytes);
  const GLuint aaBox = ctx.resource("aa_box").id();
  glNamedBufferSubData(aaBox, 0, sizeof(none), none);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, aaBox);
  glBindTextureUnit(0, ctx.resource("linear_depth").id());
  glUseProgram(program);
  glDispatchCompute((out.x + 7) / 8, (out.y + 7) / 8, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  int found[8];
  glGetNamedBufferSubData(aaBox, 0, sizeof(found), found);
  auto widened = [&](const int* box) {
    constexpr int kMargin = 2;
    if (box[2] < 0) return empty;
    return PixelBox{glm::max(glm::ivec2(box[0], box[1]) - kMargin, glm::ivec2(0)),
                    glm::min(glm::ivec2(box[2], box[3]) + 1 + kMargin, out)};
  };
  const PixelBox aa = widened(found);
  if (aa.area() == 0) return {empty, empty};
  if (aa.area() > 0.5 * double(out.x) * out.y) return {whole, whole};
  return {aa, widened(found + 4)};
}

}  // namespace dof
