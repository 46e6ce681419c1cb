// normalize: C / alpha (eq. 7); a pixel no splat reached shows the background. The in-focus
// layer (splat's focus_accum) is composited over that, then the near field (splats in front of
// the focus plane, near_accum), each with its own coverage: near to far, as they lie.
#include <glm/gtc/type_ptr.hpp>

#include "graph/registry.h"
#include "scene/gpu_scene.h"

namespace dof {
namespace {

class NormalizePass : public Pass {
 public:
  explicit NormalizePass(const ParamValues& p)
      : minAlpha_(static_cast<float>(p.getFloat("min_alpha"))),
        format_(parseFormat(p.getString("format"))),
        skyFill_(p.getBool("sky_fill")) {}

  std::vector<SlotDecl> slots() const override {
    std::vector<SlotDecl> slots = {
        SlotDecl::textureIn("accum", Format::Any, "Σ colour × weight, Σ weight, from splat"),
        SlotDecl::textureIn("focus_accum", Format::Any,
                            "the in-focus layer's Σ colour × weight, Σ weight (its coverage)"),
        SlotDecl::textureIn("near_accum", Format::Any,
                            "the near field's Σ colour × weight, Σ weight (its coverage)"),
        SlotDecl::textureOut("color", format_, "the depth-of-field image, linear")};
    if (skyFill_)
      slots.push_back(SlotDecl::textureIn(
          "coc", Format::Any, "each pixel's signed CoC, from coc: which pixels see the sky"));
    return slots;
  }

  void execute(PassContext& ctx) override {
    const glm::ivec2 size = ctx.outputSize();
    // Made even where a copy serves: an error in the shader shows in the frame it is edited in.
    const GLuint program = ctx.program({"include/fullscreen.vert", "normalize/normalize.frag"});
    if (const char* whole = onlyWholeLayer(ctx)) {
      // One layer covers every pixel with weight one, the others are empty: the image is that
      // layer as it is (builtin:cubes at f/16, 512²: 2.3 ms of the shader, 0.1 a blit).
      copyColor(ctx.resource(whole).id(), ctx.resource("color").id(), size.x, size.y);
      return;
    }
    const RenderTarget target({ctx.resource("color").id()}, 0, size.x, size.y);
    const glm::vec3 background =
        ctx.scene().background().color * float(ctx.camera().exposureScale());
    glProgramUniform3fv(program, glGetUniformLocation(program, "u_background"), 1,
                        glm::value_ptr(background));
    glProgramUniform1f(program, glGetUniformLocation(program, "u_minAlpha"), minAlpha_);
    // An environment is no one colour: what is missing behind a pixel of it is not known. The
    // linear model's CoC is as large as the sky's past its far end: it does not tell the sky.
    const bool skyFill =
        skyFill_ && !ctx.scene().hasEnvironment() && ctx.camera().cocModel != CocModel::Linear;
    glProgramUniform1i(program, glGetUniformLocation(program, "u_skyFill"), skyFill);
    glProgramUniform1f(program, glGetUniformLocation(program, "u_skyCoc"),
                       float(ctx.lens().cocPixelsAtInfinity()));
    if (skyFill) glBindTextureUnit(3, ctx.resource("coc").id());
    glUseProgram(program);
    glBindTextureUnit(0, ctx.resource("accum").id());
    glBindTextureUnit(1, ctx.resource("near_accum").id());
    glBindTextureUnit(2, ctx.resource("focus_accum").id());
    drawFullscreenTriangle();
  }

 private:
  // The layer whose producer says every texel of it weighs one while each other layer weighs
  // nothing anywhere; none where that is not known. Divided by one, under and over nothing,
  // each of its pixels is its colour, the sky's fill aside (it fills only where neither the
  // splats behind nor the in-focus layer cover the pixel).
  static const char* onlyWholeLayer(PassContext& ctx) {
    const char* layers[] = {"accum", "focus_accum", "near_accum"};
    const char* whole = nullptr;
    for (const char* layer : layers) {
      const std::optional<float> alpha = ctx.resource(layer).uniformAlpha;
      if (alpha == 1.0f && !whole)
        whole = layer;
      else if (alpha != 0.0f)
        return nullptr;
    }
    return whole;
  }

  float minAlpha_;
  Format format_;
  bool skyFill_;
};

PassType makeNormalizePassType() {
  return {.name = "normalize",
          .doc = "divides colour by accumulated weight; the background where none arrived",
          .params = {{.name = "min_alpha",
                      .type = ParamType::Float,
                      .defaultValue = 1e-6,
                      .min = 0.0,
                      .max = 1.0,
                      .doc = "a weight at or under this counts as no splat"},
                     floatFormatParam("format",
                                      "the image's format: half floats round a colour to 2^-11 "
                                      "of itself, under what any 8-bit output or a PSNR "
                                      "against a reference sees"),
                     {.name = "sky_fill",
                      .type = ParamType::Bool,
                      .defaultValue = false,
                      .doc = "true: input `coc`: where a pixel sees a one-coloured sky, "
                             "the weight the splats behind leave short of one is the sky's (its "
                             "own splats there miss where the sky is hidden in the image)"}},
          .create = [](const ParamValues& p) { return std::make_unique<NormalizePass>(p); }};
}

}  // namespace
DOFGRAPH_REGISTER_PASS(makeNormalizePassType);
}  // namespace dof
