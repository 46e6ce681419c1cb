// resolve: a supersampled image filtered down to the pass' own size by a box over each output
// pixel (the pixel box every other method's anti-aliasing integrates over): the DOF pipeline
// runs at `scale` 2 (or more) and this pass, at scale 1, brings it to the output.
#include "graph/registry.h"

namespace dof {
namespace {

class ResolvePass : public Pass {
 public:
  std::vector<SlotDecl> slots() const override {
    return {SlotDecl::textureInAnySize("color", Format::Any,
                                       "a whole multiple of this pass' size in each direction"),
            SlotDecl::textureOut("resolved", Format::RGBA32F, "the box-filtered image, linear")};
  }

  void execute(PassContext& ctx) override {
    const glm::ivec2 size = ctx.outputSize();
    const Resource& in = ctx.resource("color");
    const glm::ivec2 factor(in.width / size.x, in.height / size.y);
    if (factor.x < 1 || factor.y < 1 || factor.x * size.x != in.width ||
        factor.y * size.y != in.height)
      throw InputError("the input is " + std::to_string(in.width) + "x" +
                       std::to_string(in.height) + ", not a whole multiple of " +
                       std::to_string(size.x) + "x" + std::to_string(size.y) +
                       ": give the passes before it a whole scale");
    const GLuint program = ctx.program({"include/fullscreen.vert", "resolve/box_filter.frag"});
    glProgramUniform2i(program, glGetUniformLocation(program, "u_factor"), factor.x, factor.y);
    const RenderTarget target({ctx.resource("resolved").id()}, 0, size.x, size.y);
    glUseProgram(program);
    glBindTextureUnit(0, in.id());
    drawFullscreenTriangle();
    ctx.report("factor", factor.x);
  }
};

PassType makeResolvePassType() {
  return {.name = "resolve",
          .doc = "box-filters a supersampled image (passes at scale 2 or more) down to the output",
          .params = {},
          .create = [](const ParamValues&) { return std::make_unique<ResolvePass>(); }};
}

}  // namespace
DOFGRAPH_REGISTER_PASS(makeResolvePassType);
}  // namespace dof
