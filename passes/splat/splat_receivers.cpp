#include "splat/splat_receivers.h"

#include "shared/splat_list.h"

namespace dof {

std::vector<SlotDecl> SplatReceivers::slots() {
  return {SlotDecl::textureInternal("receivers", Format::R32UI,
                                    "each pixel's nearest surface that hides what lies behind "
                                    "it: its CoC, float bits"),
          SlotDecl::textureInternal("coarse_receivers", Format::R32UI,
                                    "the same for each coarse pyramid level drawn on (the "
                                    "farthest of its pixels'), an atlas as wide as those levels",
                                    TextureSize::atRun(1))};
}

SplatReceivers::Level SplatReceivers::level(PassContext& ctx, int level) const {
  const glm::ivec4 box = boxes_[size_t(level)];
  return {ctx.resource(level == 0 ? "receivers" : "coarse_receivers").id(), box};
}

void SplatReceivers::build(PassContext& ctx, const SpritePyramid& pyramid, uint32_t splatCount,
                           GLuint sharp) {
  const glm::ivec2 image = ctx.outputSize();
  const int levels = pyramid.drawnLevels();
  boxes_.assign(1, glm::ivec4(0, 0, image));
  glm::ivec2 atlas{0, 0};
  for (int l = 1; l < levels; ++l) {
    const glm::ivec2 size = pyramid.levelSize(l);
    boxes_.emplace_back(pyramid.levelX(l), 0, size);
    atlas = glm::max(atlas, glm::ivec2(pyramid.levelX(l) + size.x, size.y));
  }
  if (levels > 1) ctx.resizeTexture("coarse_receivers", atlas);
  const GLuint pixels = ctx.resource("receivers").id();
  const GLuint sharpSurfaces = ctx.program({"splat/receivers_sharp.comp"});
  glUseProgram(sharpSurfaces);
  glBindTextureUnit(0, sharp);
  glBindImageTexture(0, pixels, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32UI);
  dispatchPerPixel(image);
  glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
  const GLuint nearest = ctx.program({"splat/receivers_nearest.comp"});
  glProgramUniform1ui(nearest, uniformLocation(nearest, "u_splatCount"), splatCount);
  glUseProgram(nearest);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, ctx.resource("splats").buffer.id());
  glBindImageTexture(0, pixels, 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
  dispatchOverSplats(splatCount);
  const GLuint farthest = ctx.program({"splat/receivers_farthest.comp"});
  glUseProgram(farthest);
  for (int l = 1; l < levels; ++l) {
    glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    const Level finer = level(ctx, l - 1), coarse = level(ctx, l);
    glBindImageTexture(0, finer.texture, 0, GL_FALSE, 0, GL_READ_ONLY, GL_R32UI);
    glBindImageTexture(1, coarse.texture, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32UI);
    glProgramUniform4iv(farthest, uniformLocation(farthest, "u_finerBox"), 1, &finer.box.x);
    glProgramUniform4iv(farthest, uniformLocation(farthest, "u_surfaceBox"), 1, &coarse.box.x);
    dispatchPerPixel({coarse.box.z, coarse.box.w});
  }
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
}

void SplatReceivers::bind(PassContext& ctx, GLuint program, int l) const {
  const Level at = level(ctx, l);
  glBindTextureUnit(1, at.texture);
  glProgramUniform4iv(program, uniformLocation(program, "u_receiverBox"), 1, &at.box.x);
  glProgramUniform1f(program, uniformLocation(program, "u_receiverTexelPx"), float(1 << l));
}

}  // namespace dof
