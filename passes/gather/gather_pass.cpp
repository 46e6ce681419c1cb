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

class GatherPass : public Pass {
 public:
  explicit GatherPass(const ParamValues& p)
      : block_(p.getString("resolution") == "half" ? 2 : 1), taps_(p.getInt("rings")) {}

  std::vector<SlotDecl> slots() const override {
    const TextureSize field = TextureSize::ofOutput(1.0 / block_);
    std::vector<SlotDecl> slots = {
        SlotDecl::textureIn("color", Format::Any, "the sharp image (a pinhole render)"),
        SlotDecl::textureIn("coc", Format::R32F, "signed CoC, from coc"),
        SlotDecl::textureOut("far", Format::RGBA16F,
                             "the far field gathered: colour, the share of it found", field),
        SlotDecl::textureOut("near", Format::RGBA16F,
                             "the near field gathered: premultiplied colour, coverage", field),
        SlotDecl::textureOut("hidden", Format::RGBA16F,
                             "behind near texels, guessed from the nearest others: colour, "
                             "1 where found",
                             field),
        // The split fields with their mip chains, for taps as coarse as the rings are apart.
        SlotDecl::textureInternal("far_field", Format::RGBA16F,
                                  "the sharp image's far field: colour, coverage", field, 0),
        SlotDecl::textureInternal("near_field", Format::RGBA16F,
                                  "the near field: premultiplied colour, coverage", field, 0),
        SlotDecl::textureInternal("focus_field", Format::RGBA16F,
                                  "the focus field: colour, coverage", field, 0),
        SlotDecl::textureInternal("radius_field", Format::RG16F,
                                  "each field texel's far and near CoC radius", field, 0)};
    for (SlotDecl& s : CocTiles::slots()) slots.push_back(std::move(s));
    return slots;
  }

  void execute(PassContext& ctx) override {
    taps_.update(ctx.camera());
    ctx.report("taps", taps_.count());
    ctx.beginStage("split");
    splitFields(ctx);
    ctx.beginStage("tiles");
    // A radius under half a field texel is the focus field (shaders/gather/fields.glsl).
    CocTiles::report(ctx, tiles_.classify(ctx, ctx.resource("coc").id(), ctx.outputSize(),
                                          0.25f * float(block_)));
    tiles_.dilate(ctx, {0.0f, 1.0f});
    ctx.beginStage("gather");
    gatherFields(ctx);
  }

 private:
  static constexpr const char* kFields[] = {"far_field", "near_field", "focus_field",
                                            "radius_field"};

  void splitFields(PassContext& ctx) {
    {
      const Resource& far = ctx.resource("far_field");
      const RenderTarget target(
          {far.id(), ctx.resource("near_field").id(), ctx.resource("focus_field").id(),
           ctx.resource("radius_field").id()},
          0, far.width, far.height);
      const GLuint program = ctx.program({"include/fullscreen.vert", "gather/split_fields.frag"});
      glProgramUniform1i(program, uniformLocation(program, "u_block"), block_);
      glUseProgram(program);
      glBindTextureUnit(0, ctx.resource("color").id());
      glBindTextureUnit(1, ctx.resource("coc").id());
      drawFullscreenTriangle();
    }
    for (const char* field : kFields) glGenerateTextureMipmap(ctx.resource(field).id());
  }

  void gatherFields(PassContext& ctx) {
    const Resource& far = ctx.resource("far");
    const RenderTarget target({far.id(), ctx.resource("near").id(), ctx.resource("hidden").id()}, 0,
                              far.width, far.height);
    const GLuint program = ctx.program({"include/fullscreen.vert", "gather/gather_fields.frag"});
    glProgramUniform1i(program, uniformLocation(program, "u_tapCount"), taps_.count());
    glProgramUniform1f(program, uniformLocation(program, "u_ringSpacing"),
                       ringSpacing(taps_.rings()));
    glProgramUniform1i(program, uniformLocation(program, "u_block"), block_);
    glProgramUniform1i(program, uniformLocation(program, "u_tilePx"), CocTiles::kTilePx);
    glUseProgram(program);
    for (GLuint unit = 0; unit < 4; ++unit)
      glBindTextureUnit(unit, ctx.resource(kFields[unit]).id());
    tiles_.bindReach(ctx, 4);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, taps_.id());
    drawFullscreenTriangle();
    CocTiles::unbindReach(4);
  }

  int block_;
  ApertureTapBuffer taps_;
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
