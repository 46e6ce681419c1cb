// sayg: scatter as you gather (the introduction's method; Jimenez 2014, Call of Duty: Advanced
// Warfare). One layer, no split into fields: each pixel gathers its neighbours within the
// tile-dilated reach of any blur, and keeps a tap only where that tap's own CoC reaches back
// (its bokeh's shape, its density 1 / (π r²)). Taps nearer than the pixel build the near
// field's alpha explicitly and go over the rest; taps at or behind it count only within the
// pixel's own CoC, so a sharp pixel keeps its colour. Taps follow the aperture's shape and read
// the mip level as coarse as the rings are apart: a cost that does not grow with the blur.
#include <algorithm>
#include <cmath>

#include "graph/registry.h"
#include "shared/aperture_taps.h"
#include "shared/coc_tiles.h"
#include "shared/image_method_slots.h"

namespace dof {
namespace {

class SaygPass : public Pass {
 public:
  explicit SaygPass(const ParamValues& p) : taps_(p.getInt("rings")) {}

  std::vector<SlotDecl> slots() const override {
    std::vector<SlotDecl> slots = imageMethodSlots();
    // The sharp image and its CoC with mip chains, for taps as coarse as the rings are apart.
    slots.push_back(
        SlotDecl::textureInternal("sources", Format::RGBA16F, "the sharp image, mip chain", {}, 0));
    slots.push_back(
        SlotDecl::textureInternal("source_coc", Format::R16F, "its signed CoC, mip chain", {}, 0));
    for (SlotDecl& s : CocTiles::slots()) slots.push_back(std::move(s));
    return slots;
  }

  void execute(PassContext& ctx) override {
    const glm::ivec2 size = ctx.outputSize();
    taps_.update(ctx.camera());
    ctx.report("taps", taps_.count());
    ctx.beginStage("sources");
    copySources(ctx, size);
    ctx.beginStage("tiles");
    CocTiles::report(ctx, tiles_.classify(ctx, ctx.resource("coc").id(), size, 0.5f));
    tiles_.dilate(ctx, {1.0f, 1.0f});
    ctx.beginStage("gather");
    gather(ctx, size);
  }

 private:
  // The sharp image and its CoC with mip levels, for taps as coarse as the rings are apart.
  void copySources(PassContext& ctx, glm::ivec2 size) {
    {
      const RenderTarget target({ctx.resource("sources").id(), ctx.resource("source_coc").id()}, 0,
                                size.x, size.y);
      const GLuint program = ctx.program({"include/fullscreen.vert", "sayg/copy_sources.frag"});
      glUseProgram(program);
      glBindTextureUnit(0, ctx.resource("color").id());
      glBindTextureUnit(1, ctx.resource("coc").id());
      drawFullscreenTriangle();
    }
    glGenerateTextureMipmap(ctx.resource("sources").id());
    glGenerateTextureMipmap(ctx.resource("source_coc").id());
  }

  void gather(PassContext& ctx, glm::ivec2 size) {
    const RenderTarget target({ctx.resource("color_out").id()}, 0, size.x, size.y);
    const GLuint program = ctx.program({"include/fullscreen.vert", "sayg/scatter_as_gather.frag"});
    glProgramUniform1i(program, uniformLocation(program, "u_tapCount"), taps_.count());
    glProgramUniform1f(program, uniformLocation(program, "u_ringSpacing"),
                       ringSpacing(taps_.rings()));
    glProgramUniform1i(program, uniformLocation(program, "u_tilePx"), CocTiles::kTilePx);
    glUseProgram(program);
    glBindTextureUnit(0, ctx.resource("sources").id());
    glBindTextureUnit(1, ctx.resource("source_coc").id());
    tiles_.bindReach(ctx, 2);
    glBindTextureUnit(3, ctx.resource("color").id());
    glBindTextureUnit(4, ctx.resource("coc").id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, taps_.id());
    drawFullscreenTriangle();
    CocTiles::unbindReach(2);
  }

  ApertureTapBuffer taps_;
  CocTiles tiles_;
};

PassType makeSaygPassType() {
  return {.name = "sayg",
          .doc =
              "scatter as you gather: one layer, each tap kept where its own CoC reaches, "
              "the near field's alpha built explicitly",
          .params = {ringsParam()},
          .create = [](const ParamValues& p) { return std::make_unique<SaygPass>(p); }};
}

}  // namespace
DOFGRAPH_REGISTER_PASS(makeSaygPassType);
}  // namespace dof
