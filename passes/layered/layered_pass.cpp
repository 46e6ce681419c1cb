// layered: depth of field by layers (the introduction's layered compositing): the scene cut by
// CoC into `layers` layers, each pixel shared by the two layers around it, each layer blurred
// with its own CoC (a convolution: one bokeh for the whole layer) and composited back to front
// with its coverage. Its seams: what a nearer layer hides is in no layer, so each layer's hole
// under a nearer one is filled from around it (a guess), and a surface crossing many CoCs is
// blurred by the two nearest layer centres only. The cost is `layers` blurs, each on a fixed
// number of taps over mip levels: it grows with the layers, not with the blur.
#include <algorithm>
#include <cmath>

#include "graph/registry.h"
#include "layered/layer_planes.h"
#include "shared/aperture_taps.h"
#include "shared/coc_tiles.h"
#include "shared/image_method_slots.h"

namespace dof {
namespace {

class LayeredPass : public Pass {
 public:
  explicit LayeredPass(const ParamValues& p)
      : layers_(p.getInt("layers")), taps_(p.getInt("rings")) {}

  std::vector<SlotDecl> slots() const override {
    std::vector<SlotDecl> slots = imageMethodSlots();
    slots.push_back(SlotDecl::textureInternal(
        "layer", Format::RGBA16F,
        "the layer being blurred: premultiplied colour, coverage; mip chain (taps as coarse as "
        "the rings are apart)",
        {}, 0));
    slots.push_back(SlotDecl::textureInternal("composite", Format::RGBA32F,
                                              "the blurred layers so far, premultiplied over"));
    for (SlotDecl& s : CocTiles::slots(false)) slots.push_back(std::move(s));
    return slots;
  }

  void execute(PassContext& ctx) override {
    const glm::ivec2 size = ctx.outputSize();
    taps_.update(ctx.camera());
    const CocTileStats stats = tiles_.classify(ctx, ctx.resource("coc").id(), size, 0.25f);
    const std::vector<float> centres =
        layerCentres(layers_, -2.0f * stats.largest.y, 2.0f * stats.largest.x, 0.5f);
    ctx.report("layers", double(centres.size()));
    ctx.report("taps", taps_.count());
    const float clear[4] = {0, 0, 0, 0};
    glClearTexImage(ctx.resource("composite").id(), 0, GL_RGBA, GL_FLOAT, clear);
    // Back to front: the farthest layer first. Nothing blurred (the focus layer alone): the
    // composite stays empty and the resolve takes the sharp image as it is.
    for (int i = int(centres.size()) - 1; i >= 0 && centres.size() > 1; --i) {
      const float before = i > 0 ? centres[i - 1] : centres[i];
      const float after = i + 1 < int(centres.size()) ? centres[i + 1] : centres[i];
      splitLayer(ctx, size, {before, centres[i], after});
      blurOver(ctx, size, centres[i], i > 0 ? before : -1e30f);
    }
    resolve(ctx, size);
  }

 private:
  void splitLayer(PassContext& ctx, glm::ivec2 size, glm::vec3 centres) {
    {
      const RenderTarget target({ctx.resource("layer").id()}, 0, size.x, size.y);
      const GLuint program = ctx.program({"include/fullscreen.vert", "layered/split_layer.frag"});
      glProgramUniform3f(program, uniformLocation(program, "u_centres"), centres.x, centres.y,
                         centres.z);
      glUseProgram(program);
      glBindTextureUnit(0, ctx.resource("color").id());
      glBindTextureUnit(1, ctx.resource("coc").id());
      drawFullscreenTriangle();
    }
    glGenerateTextureMipmap(ctx.resource("layer").id());
  }

  void blurOver(PassContext& ctx, glm::ivec2 size, float centre, float nearer) {
    const RenderTarget target({ctx.resource("composite").id()}, 0, size.x, size.y);
    const GLuint program = ctx.program({"include/fullscreen.vert", "layered/blur_layer.frag"});
    glProgramUniform1i(program, uniformLocation(program, "u_tapCount"), taps_.count());
    glProgramUniform1f(program, uniformLocation(program, "u_ringSpacing"),
                       ringSpacing(taps_.rings()));
    glProgramUniform1f(program, uniformLocation(program, "u_radiusPx"), std::abs(centre) * 0.5f);
    glProgramUniform1f(program, uniformLocation(program, "u_mirror"), centre < 0.0f ? 1.0f : -1.0f);
    glProgramUniform1f(program, uniformLocation(program, "u_nearer"), nearer);
    glUseProgram(program);
    glBindTextureUnit(0, ctx.resource("layer").id());
    glBindTextureUnit(1, ctx.resource("coc").id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, taps_.id());
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // premultiplied over
    drawFullscreenTriangle();
    glDisable(GL_BLEND);
  }

  void resolve(PassContext& ctx, glm::ivec2 size) {
    const RenderTarget target({ctx.resource("color_out").id()}, 0, size.x, size.y);
    const GLuint program = ctx.program({"include/fullscreen.vert", "layered/resolve_layers.frag"});
    glUseProgram(program);
    glBindTextureUnit(0, ctx.resource("composite").id());
    glBindTextureUnit(1, ctx.resource("color").id());
    drawFullscreenTriangle();
  }

  int layers_;
  ApertureTapBuffer taps_;
  CocTiles tiles_;
};

PassType makeLayeredPassType() {
  return {.name = "layered",
          .doc = "layers cut by CoC, each blurred with its own CoC and composited back to front",
          .params = {{.name = "layers",
                      .type = ParamType::Int,
                      .defaultValue = 9,
                      .min = 1.0,
                      .max = 64.0,
                      .doc = "layers, one at the focus, the rest shared by the near and far side "
                             "by how far each reaches"},
                     ringsParam()},
          .create = [](const ParamValues& p) { return std::make_unique<LayeredPass>(p); }};
}

}  // namespace
DOFGRAPH_REGISTER_PASS(makeLayeredPassType);
}  // namespace dof
