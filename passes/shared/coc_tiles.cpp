#include "shared/coc_tiles.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace dof {

std::vector<SlotDecl> CocTiles::slots(bool withReach) {
  std::vector<SlotDecl> slots = {SlotDecl::textureInternal(
      "coc_tiles", Format::RG32F, "each 16-px tile's largest far and near CoC radius",
      TextureSize::tiles(kTilePx))};
  if (withReach)
    slots.push_back(SlotDecl::textureInternal(
        "coc_reach", Format::R32F,
        "each tile's reach: the largest radius of a tile whose blur reaches it",
        TextureSize::tiles(kTilePx)));
  return slots;
}

CocTileStats CocTiles::classify(PassContext& ctx, GLuint coc, glm::ivec2 size,
                                float blurredRadius) {
  count_ = (size + kTilePx - 1) / kTilePx;
  const GLuint tiles = ctx.resource("coc_tiles").id();
  const GLuint program = ctx.program({"include/coc_tiles.comp"});
  glUseProgram(program);
  glBindTextureUnit(0, coc);
  glBindImageTexture(0, tiles, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RG32F);
  glDispatchCompute(GLuint(count_.x), GLuint(count_.y), 1);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
  std::vector<glm::vec2> maxima(size_t(count_.x) * count_.y);
  glGetTextureImage(tiles, 0, GL_RG, GL_FLOAT, GLsizei(maxima.size() * 8), maxima.data());
  stats_ = {.tiles = int(maxima.size())};
  for (const glm::vec2& t : maxima) {
    stats_.farBlurred += t.x >= blurredRadius ? 1 : 0;
    stats_.nearBlurred += t.y >= blurredRadius ? 1 : 0;
    stats_.largest = glm::max(stats_.largest, t);
  }
  return stats_;
}

void CocTiles::dilate(PassContext& ctx, glm::vec2 fields) const {
  const float largest = std::max(stats_.largest.x * fields.x, stats_.largest.y * fields.y);
  const GLuint program = ctx.program({"include/dilate_reach.comp"});
  glProgramUniform1i(program, glGetUniformLocation(program, "u_tilePx"), kTilePx);
  glProgramUniform1i(program, glGetUniformLocation(program, "u_range"),
                     int(std::ceil(largest / kTilePx)) + 1);
  glProgramUniform2f(program, glGetUniformLocation(program, "u_fields"), fields.x, fields.y);
  glUseProgram(program);
  glBindTextureUnit(0, ctx.resource("coc_tiles").id());
  glBindImageTexture(0, ctx.resource("coc_reach").id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
  glDispatchCompute(GLuint((count_.x + 7) / 8), GLuint((count_.y + 7) / 8), 1);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
}

void CocTiles::bindReach(PassContext& ctx, GLuint unit) {
  if (!bilinear_.id()) bilinear_ = createBilinearSampler();
  glBindTextureUnit(unit, ctx.resource("coc_reach").id());
  glBindSampler(unit, bilinear_.id());
}

void CocTiles::report(PassContext& ctx, const CocTileStats& stats) {
  ctx.report("tiles", stats.tiles);
  ctx.report("tiles_far_blurred", stats.farBlurred);
  ctx.report("tiles_near_blurred", stats.nearBlurred);
}

}  // namespace dof
