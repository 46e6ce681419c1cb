// gather: depth of field by gathering, as engines ship it (the introduction's gather with a
// near/far split; Jimenez 2014, Filament, Unreal). The sharp image is split by CoC into a far
// field, a focus field and a near field, each of the blurred two with its own coverage; the far
// field is gathered on taps that count as far as their own CoC reaches (no sharp object bleeds
// into a blurred background), the near field on the tile-dilated reach of the foreground (it
// spreads past its silhouette). field_composite puts the three back together. Taps follow the
// aperture's shape, their count is fixed and they read the mip level as coarse as the rings are
// apart, so the cost does not grow with the blur; the fields can be half resolution.
#include <algorithm>
#include <cmath>

#include "graph/registry.h"
#include "shared/aperture_taps.h"
#include "shared/coc_tiles.h"

namespace dof {
namespace {

// The fields with their mip levels, at field resolution.
struct GatherFields {
  glm::ivec2 size{0};
  GlTexture far, near, focus, radius;
  size_t bytes = 0;

  void prepare(glm::ivec2 fieldSize) {
    if (fieldSize == size && far.id()) return;
    size = fieldSize;
    const int levels = mipLevelCount(size.x, size.y);
    far = createTexture2D(GL_RGBA16F, size.x, size.y, levels);
    near = createTexture2D(GL_RGBA16F, size.x, size.y, levels);
    focus = createTexture2D(GL_RGBA16F, size.x, size.y, levels);
    radius = createTexture2D(GL_RG16F, size.x, size.y, levels);
    bytes = size_t(size.x) * size.y * (8 + 8 + 8 + 4) * 4 / 3;  // a mip chain adds a third
  }
};

class GatherPass : public Pass {
 public:
  explicit GatherPass(const ParamValues& p)
      : block_(p.getString("resolution") == "half" ? 2 : 1), taps_(p.getInt("rings")) {}

  std::vector<SlotDecl> slots() const override {
    const TextureSize field = TextureSize::ofOutput(1.0 / block_);
    return {SlotDecl::textureIn("color", Format::Any, "the sharp image (a pinhole render)"),
            SlotDecl::textureIn("coc", Format::R32F, "signed CoC, from coc"),
            SlotDecl::textureOut("far", Format::RGBA16F,
                                 "the far field gathered: colour, the share of it found", field),
            SlotDecl::textureOut("near", Format::RGBA16F,
                                 "the near field gathered: premultiplied colour, coverage", field),
            SlotDecl::textureOut("hidden", Format::RGBA16F,
                                 "behind near texels, guessed from the nearest others: colour, "
                                 "1 where found",
                                 field)};
  }

  void execute(PassContext& ctx) override {
    fields_.prepare({ctx.resource("far").width, ctx.resource("far").height});
    taps_.update(ctx.camera());
    ctx.report("taps", taps_.count());
    splitFields(ctx);
    // A radius under half a field texel is the focus field (shaders/gather/fields.glsl).
    CocTiles::report(ctx, tiles_.classify(ctx, ctx.resource("coc").id(), ctx.outputSize(),
                                          0.25f * float(block_)));
    tiles_.dilate(ctx, {0.0f, 1.0f});
    ctx.report(kScratchBytesReport, double(fields_.bytes + tiles_.bytes()));
    gatherFields(ctx);
  }

 private:
  void splitFields(PassContext& ctx) {
    {
      const RenderTarget target(
          {fields_.far.id(), fields_.near.id(), fields_.focus.id(), fields_.radius.id()}, 0,
          fields_.size.x, fields_.size.y);
      const GLuint program = ctx.program({"include/fullscreen.vert", "gather/split_fields.frag"});
      glProgramUniform1i(program, uniformLocation(program, "u_block"), block_);
      glUseProgram(program);
      glBindTextureUnit(0, ctx.resource("color").id());
      glBindTextureUnit(1, ctx.resource("coc").id());
      drawFullscreenTriangle();
    }
    glGenerateTextureMipmap(fields_.far.id());
    glGenerateTextureMipmap(fields_.near.id());
    glGenerateTextureMipmap(fields_.focus.id());
    glGenerateTextureMipmap(fields_.radius.id());
  }

  void gatherFields(PassContext& ctx) {
    const RenderTarget target(
        {ctx.resource("far").id(), ctx.resource("near").id(), ctx.resource("hidden").id()}, 0,
        fields_.size.x, fields_.size.y);
    const GLuint program = ctx.program({"include/fullscreen.vert", "gather/gather_fields.frag"});
    glProgramUniform1i(program, uniformLocation(program, "u_tapCount"), taps_.count());
    glProgramUniform1f(program, uniformLocation(program, "u_ringSpacing"),
                       ringSpacing(taps_.rings()));
    glProgramUniform1i(program, uniformLocation(program, "u_block"), block_);
    glProgramUniform1i(program, uniformLocation(program, "u_tilePx"), CocTiles::kTilePx);
    glUseProgram(program);
    glBindTextureUnit(0, fields_.far.id());
    glBindTextureUnit(1, fields_.near.id());
    glBindTextureUnit(2, fields_.focus.id());
    glBindTextureUnit(3, fields_.radius.id());
    glBindTextureUnit(4, tiles_.reach());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, taps_.id());
    drawFullscreenTriangle();
  }

  int block_;
  ApertureTapBuffer taps_;
  GatherFields fields_;
  CocTiles tiles_;
};

PassType makeGatherPassType() {
  return {.name = "gather",
          .doc =
              "far and near fields gathered on aperture-shaped taps (mip levels: a cost "
              "independent of the CoC); field_composite puts them over the sharp image",
          .params = {{.name = "resolution",
                      .type = ParamType::Enum,
                      .defaultValue = "full",
                      .choices = {"full", "half"},
                      .doc = "the fields' resolution: full, or half each way (a quarter of "
                             "the taps' cost)"},
                     ringsParam()},
          .create = [](const ParamValues& p) { return std::make_unique<GatherPass>(p); }};
}

}  // namespace
DOFGRAPH_REGISTER_PASS(makeGatherPassType);
}  // namespace dof
