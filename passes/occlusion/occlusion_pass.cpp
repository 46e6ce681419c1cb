// occlusion: the occlusion factor Phi of the thesis' eq. (1), per pixel.
#include "graph/registry.h"
#include "lens/lens_uniforms.h"
#include "shared/visible_coc.h"

namespace dof {
namespace {

class OcclusionPass : public Pass {
 public:
  explicit OcclusionPass(const ParamValues& p)
      : threshold_(static_cast<float>(p.getFloat("threshold_px"))),
        epsilon_(static_cast<float>(p.getFloat("epsilon"))),
        maxCoc_(p.getFloat("max_coc_px")),
        taps_(p.getInt("taps")) {}

  std::vector<SlotDecl> slots() const override {
    return {SlotDecl::textureIn("linear_depth", Format::R32F, "planar view depth"),
            SlotDecl::textureOut("occlusion", Format::R32F,
                                 "Phi: 1 opaque, 0 see-through (the blurred foreground's edge)")};
  }

  void execute(PassContext& ctx) override {
    // Seen from the CPU to hold no CoC past the threshold: Phi is one everywhere, nothing to
    // count.
    const bool opaque = visibleCocOf(ctx).largest < threshold_;
    ctx.report("skipped_no_blur", opaque ? 1 : 0);
    if (opaque) {
      const float one = 1.0f;
      glClearTexImage(ctx.resource("occlusion").id(), 0, GL_RED, GL_FLOAT, &one);
      return;
    }
    const glm::ivec2 size = ctx.outputSize();
    const RenderTarget target({ctx.resource("occlusion").id()}, 0, size.x, size.y);
    const GLuint program = ctx.program({"include/fullscreen.vert", "occlusion/occlusion.frag"});
    setLensUniforms(program, ctx.lens(), maxCoc_);
    glProgramUniform1f(program, glGetUniformLocation(program, "u_thresholdPx"), threshold_);
    glProgramUniform1f(program, glGetUniformLocation(program, "u_epsilon"), epsilon_);
    glProgramUniform1i(program, glGetUniformLocation(program, "u_taps"), taps_);
    glUseProgram(program);
    glBindTextureUnit(0, ctx.resource("linear_depth").id());
    drawFullscreenTriangle();
  }

 private:
  float threshold_;
  float epsilon_;
  double maxCoc_;
  int taps_;
};

PassType makeOcclusionPassType() {
  return {
      .name = "occlusion",
      .doc = "occlusion factor Phi (eq. 1): the share of the CoC-sized window at the pixel's depth",
      .params = {{.name = "threshold_px",
                  .type = ParamType::Float,
                  .defaultValue = 8.0,
                  .min = 0.0,
                  .max = 4096.0,
                  .doc = "a CoC under this is opaque (Phi = 1); the thesis uses 8"},
                 {.name = "epsilon",
                  .type = ParamType::Float,
                  .defaultValue = 0.02,
                  .min = 0.0,
                  .max = 1.0,
                  .doc = "depth tolerance relative to the pixel's linear depth"},
                 {.name = "max_coc_px",
                  .type = ParamType::Float,
                  .defaultValue = 128.0,
                  .min = 1.0,
                  .max = 4096.0,
                  .doc = "the window is at most this wide (the thesis clamps at 128)"},
                 {.name = "taps",
                  .type = ParamType::Int,
                  .defaultValue = 12,
                  .min = 0.0,
                  .max = 256.0,
                  .doc = "a window wider than this counts taps × taps stratum centres instead "
                         "of every pixel (a cost independent of the CoC); 0: every pixel"}},
      .create = [](const ParamValues& p) { return std::make_unique<OcclusionPass>(p); }};
}

}  // namespace
DOFGRAPH_REGISTER_PASS(makeOcclusionPassType);
}  // namespace dof
