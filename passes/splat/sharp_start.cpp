#include "splat/sharp_start.h"

#include "shared/splat_list.h"

namespace dof {

namespace {
constexpr int kTilePx = 8;  // spread_tiles.comp's and spread_tile.vert's
}

SlotDecl SharpStart::slot() {
  return SlotDecl::textureInternal("spread_tiles", Format::R32UI,
                                   "the 8-px tiles within a pixel of in-focus light (one), which "
                                   "the light spread under a pixel is drawn over",
                                   TextureSize::tiles(kTilePx));
}

void SharpStart::start(PassContext& ctx, const char* layer, bool spread,
                       const std::function<void()>& bindSources) {
  const glm::ivec2 size = ctx.outputSize();
  copyColor(ctx.resource("sharp").id(), ctx.resource(layer).id(), size.x, size.y);
  if (!spread) return;
  const Resource& tiles = ctx.resource("spread_tiles");
  const uint32_t none = 0;
  glClearTexImage(tiles.id(), 0, GL_RED_INTEGER, GL_UNSIGNED_INT, &none);
  glUseProgram(ctx.program({"splat/spread_tiles.comp"}));
  glBindTextureUnit(0, ctx.resource("sharp").id());
  glBindImageTexture(0, tiles.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32UI);
  dispatchPerPixel(size);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);

  const RenderTarget target({ctx.resource(layer).id()}, 0, size.x, size.y);
  const GLuint program = ctx.program({"splat/spread_tile.vert", "splat/start_from_sharp.frag"});
  glProgramUniform2f(program, uniformLocation(program, "u_viewport"), float(size.x), float(size.y));
  bindSources();
  glBindTextureUnit(0, ctx.resource("sharp").id());
  glBindTextureUnit(5, tiles.id());
  glUseProgram(program);
  const GlVertexArray vao = createVertexArray();
  glBindVertexArray(vao.id());
  glDrawArrays(GL_TRIANGLES, 0, 6 * tiles.width * tiles.height);
  glBindVertexArray(0);
}

}  // namespace dof
