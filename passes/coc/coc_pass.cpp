// coc: the signed circle of confusion of every pixel, from its planar depth, by the camera's
// CoC model (physical, thesis or linear): what gather-type methods read instead of depth.
#include "graph/registry.h"
#include "lens/lens_uniforms.h"

namespace dof {
namespace {

class CocPass : public Pass {
 public:
  explicit CocPass(const ParamValues& p)
      : maxCoc_(p.getFloat("max_coc_px")), format_(parseFormat(p.getString("format"))) {}

  std::vector<SlotDecl> slots() const override {
    return {SlotDecl::textureIn("linear_depth", Format::R32F, "planar view depth"),
            SlotDecl::textureOut("coc", format_,
                                 "CoC diameter, pixels; negative in front of the focus")};
  }

  void execute(PassContext& ctx) override {
    const glm::ivec2 size = ctx.outputSize();
    const RenderTarget target({ctx.resource("coc").id()}, 0, size.x, size.y);
    const GLuint program = ctx.program({"include/fullscreen.vert", "coc/signed_coc.frag"});
    setLensUniforms(program, ctx.lens(), maxCoc_);
    glUseProgram(program);
    glBindTextureUnit(0, ctx.resource("linear_depth").id());
    drawFullscreenTriangle();
  }

 private:
  double maxCoc_;
  Format format_;
};

PassType makeCocPassType() {
  return {.name = "coc",
          .doc =
              "signed CoC diameter per pixel (negative in front of the focus), by the "
              "camera's coc_model",
          .params = {{.name = "max_coc_px",
                      .type = ParamType::Float,
                      .defaultValue = 512.0,
                      .min = 1.0,
                      .max = 4096.0,
                      .doc = "the CoC's magnitude is clamped to this"},
                     {.name = "format",
                      .type = ParamType::Enum,
                      .defaultValue = "r32f",
                      .choices = {"r32f", "r16f"},
                      .doc = "r16f: half the memory, the CoC to 2^-11 of itself (what reads it "
                             "for a pixel's own blur under a pixel, or whether it sees the sky, "
                             "needs no more)"}},
          .create = [](const ParamValues& p) { return std::make_unique<CocPass>(p); }};
}

}  // namespace
DOFGRAPH_REGISTER_PASS(makeCocPassType);
}  // namespace dof
