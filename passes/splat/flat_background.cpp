#include "splat/flat_background.h"

#include "shared/splat_list.h"

namespace dof {
namespace {

constexpr int kTilePx = 8;  // kFlatTilePx in shaders/splat/flat_background.glsl

}  // namespace

std::vector<SlotDecl> FlatBackground::slots() {
  return {SlotDecl::bufferInternal("flat_tiles", BufferSize::dynamic(1),
                                   "by 8-px tile: the background splats' reach, everything "
                                   "else's, and whether the tile is flat (3 words)"),
          SlotDecl::bufferInternal("flat_count", BufferSize::fixed(sizeof(uint32_t)),
                                   "flat tiles found")};
}

void FlatBackground::bind(GLuint program) const {
  glProgramUniform1i(program, uniformLocation(program, "u_flatCull"), enabled_);
  glProgramUniform3f(program, uniformLocation(program, "u_flatBackground"), color_.r, color_.g,
                     color_.b);
  glProgramUniform1i(program, uniformLocation(program, "u_flatTilesX"), tiles_.x);
  glProgramUniform1i(program, uniformLocation(program, "u_flatTileCount"), tileCount());
  glProgramUniform1f(program, uniformLocation(program, "u_largestCoc"), largestCoc_);
  glProgramUniform1i(program, uniformLocation(program, "u_flatNearLayer"), nearLayer_);
  if (enabled_) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, reach_);
}

void FlatBackground::classify(PassContext& ctx, const SpritePyramid& pyramid,
                              const FlatBackgroundFrame& frame) {
  image_ = ctx.outputSize();
  tiles_ = (image_ + kTilePx - 1) / kTilePx;
  ctx.resizeBuffer("flat_tiles", tilesBytes());
  reach_ = ctx.resource("flat_tiles").buffer.id();
  counter_ = ctx.resource("flat_count").buffer.id();
  enabled_ = true;
  color_ = frame.color;
  nearLayer_ = frame.nearLayer;
  largestCoc_ = frame.largestCoc;
  const uint32_t zero = 0;
  glClearNamedBufferData(reach_, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
  glClearNamedBufferData(counter_, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
  auto program = [&](const char* file) {
    const GLuint p = ctx.program({file});
    pyramid.setLayout(p);
    bind(p);
    glUseProgram(p);
    return p;
  };
  const GLuint reach = program("splat/flat_reach.comp");
  glProgramUniform1ui(reach, uniformLocation(reach, "u_splatCount"), frame.splatCount);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, ctx.resource("splats").buffer.id());
  dispatchOverSplats(frame.splatCount);
  program("splat/flat_sharp.comp");
  glBindTextureUnit(0, frame.sharp);
  dispatchPerPixel(image_);
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
  const GLuint tiles = program("splat/flat_tiles.comp");
  glProgramUniform2i(tiles, uniformLocation(tiles, "u_flatTiles"), tiles_.x, tiles_.y);
  glBindBufferBase(GL_ATOMIC_COUNTER_BUFFER, 0, counter_);
  dispatchPerPixel(tiles_);
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_ATOMIC_COUNTER_BARRIER_BIT);
}

uint32_t FlatBackground::fill(PassContext& ctx, GLuint accum) const {
  if (!enabled_) return 0;
  const RenderTarget target({accum}, 0, image_.x, image_.y);
  const GLuint program = ctx.program({"splat/flat_fill.vert", "splat/flat_fill.frag"});
  bind(program);
  glProgramUniform2f(program, uniformLocation(program, "u_viewport"), float(image_.x),
                     float(image_.y));
  glUseProgram(program);
  enableAdditiveBlending();
  const GlVertexArray vao = createVertexArray();
  glBindVertexArray(vao.id());
  glDrawArrays(GL_TRIANGLES, 0, 6 * tileCount());
  glBindVertexArray(0);
  glDisable(GL_BLEND);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  uint32_t flat = 0;
  glGetNamedBufferSubData(counter_, 0, sizeof(flat), &flat);
  return flat;
}

}  // namespace dof
