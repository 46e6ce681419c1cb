#include "splat/splat_receivers.h"

#include "shared/splat_list.h"

namespace dof {

void SplatReceivers::prepare(const SpritePyramid& pyramid, glm::ivec2 image) {
  const size_t levels = size_t(pyramid.drawnLevels());
  if (image == image_ && levels_.size() == levels) return;
  image_ = image;
  sizes_.resize(levels);
  levels_.clear();
  for (size_t level = 0; level < levels; ++level) {
    sizes_[level] = pyramid.levelSize(int(level));
    levels_.push_back(createTexture2D(GL_R32UI, sizes_[level].x, sizes_[level].y));
  }
}

void SplatReceivers::build(PassContext& ctx, const SpritePyramid& pyramid, uint32_t splatCount,
                           GLuint sharp) {
  prepare(pyramid, ctx.outputSize());
  const GLuint sharpSurfaces = ctx.program({"splat/receivers_sharp.comp"});
  glUseProgram(sharpSurfaces);
  glBindTextureUnit(0, sharp);
  glBindImageTexture(0, levels_[0].id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32UI);
  dispatchPerPixel(image_);
  glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
  const GLuint nearest = ctx.program({"splat/receivers_nearest.comp"});
  glProgramUniform1ui(nearest, uniformLocation(nearest, "u_splatCount"), splatCount);
  glUseProgram(nearest);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, ctx.resource("splats").buffer.id());
  glBindImageTexture(0, levels_[0].id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
  glDispatchCompute((splatCount + 63) / 64, 1, 1);
  const GLuint farthest = ctx.program({"splat/receivers_farthest.comp"});
  glUseProgram(farthest);
  for (size_t level = 1; level < levels_.size(); ++level) {
    glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    glBindImageTexture(0, levels_[level - 1].id(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_R32UI);
    glBindImageTexture(1, levels_[level].id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32UI);
    dispatchPerPixel(sizes_[level]);
  }
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
}

void SplatReceivers::bind(GLuint program, int level) const {
  glBindTextureUnit(1, levels_[size_t(level)].id());
  glProgramUniform1f(program, uniformLocation(program, "u_receiverTexelPx"), float(1 << level));
}

size_t SplatReceivers::bytes() const {
  size_t bytes = 0;
  for (const glm::ivec2 size : sizes_) bytes += size_t(size.x) * size_t(size.y) * 4;
  return bytes;
}

}  // namespace dof
