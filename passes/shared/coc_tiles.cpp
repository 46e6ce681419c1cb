#include "shared/coc_tiles.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace dof {

CocTileStats CocTiles::classify(PassContext& ctx, GLuint coc, glm::ivec2 size,
                                float blurredRadius) {
  const glm::ivec2 count = (size + kTilePx - 1) / kTilePx;
  if (count != count_ || !tiles_.id()) {
    count_ = count;
    tiles_ = createTexture2D(GL_RG32F, count.x, count.y);
    reach_ = createTexture2D(GL_R32F, count.x, count.y);
    glTextureParameteri(reach_.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(reach_.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  }
  const GLuint program = ctx.program({"include/coc_tiles.comp"});
  glUseProgram(program);
  glBindTextureUnit(0, coc);
  glBindImageTexture(0, tiles_.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RG32F);
  glDispatchCompute(GLuint(count.x), GLuint(count.y), 1);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
  std::vector<glm::vec2> tiles(size_t(count.x) * count.y);
  glGetTextureImage(tiles_.id(), 0, GL_RG, GL_FLOAT, GLsizei(tiles.size() * 8), tiles.data());
  stats_ = {.tiles = int(tiles.size())};
  for (const glm::vec2& t : tiles) {
    stats_.farBlurred += t.x >= blurredRadius ? 1 : 0;
    stats_.nearBlurred += t.y >= blurredRadius ? 1 : 0;
    stats_.largest = glm::max(stats_.largest, t);
  }
  return stats_;
}

void CocTiles::dilate(PassContext& ctx, glm::vec2 fields) {
  const float largest = std::max(stats_.largest.x * fields.x, stats_.largest.y * fields.y);
  const GLuint program = ctx.program({"include/dilate_reach.comp"});
  glProgramUniform1i(program, glGetUniformLocation(program, "u_tilePx"), kTilePx);
  glProgramUniform1i(program, glGetUniformLocation(program, "u_range"),
                     int(std::ceil(largest / kTilePx)) + 1);
  glProgramUniform2f(program, glGetUniformLocation(program, "u_fields"), fields.x, fields.y);
  glUseProgram(program);
  glBindTextureUnit(0, tiles_.id());
  glBindImageTexture(0, reach_.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
  glDispatchCompute(GLuint((count_.x + 7) / 8), GLuint((count_.y + 7) / 8), 1);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
}

void CocTiles::report(PassContext& ctx, const CocTileStats& stats) {
  ctx.report("tiles", stats.tiles);
  ctx.report("tiles_far_blurred", stats.farBlurred);
  ctx.report("tiles_near_blurred", stats.nearBlurred);
}

}  // namespace dof
