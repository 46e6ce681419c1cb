// field_composite: the gather's fields put back together: the focus field sharp, the far field
// blurred, both by each pixel's share (shaders/gather/fields.glsl), and the near field over
// them with its own coverage. Fields of half resolution are upsampled bilinearly.
#include "graph/registry.h"

namespace dof {
namespace {

class FieldCompositePass : public Pass {
 public:
  std::vector<SlotDecl> slots() const override {
    return {SlotDecl::textureIn("sharp", Format::Any, "the sharp image the fields came from"),
            SlotDecl::textureIn("coc", Format::R32F, "signed CoC, from coc"),
            SlotDecl::textureInAnySize("far", Format::Any, "the far field, from gather"),
            SlotDecl::textureInAnySize("near", Format::Any, "the near field, from gather"),
            SlotDecl::textureInAnySize("hidden", Format::Any,
                                       "what near pixels hide, guessed, from gather"),
            SlotDecl::textureOut("color", Format::RGBA32F, "the depth-of-field image, linear")};
  }

  void execute(PassContext& ctx) override {
    const glm::ivec2 size = ctx.outputSize();
    const RenderTarget target({ctx.resource("color").id()}, 0, size.x, size.y);
    const GLuint program =
        ctx.program({"include/fullscreen.vert", "field_composite/composite_fields.frag"});
    glUseProgram(program);
    glBindTextureUnit(0, ctx.resource("sharp").id());
    glBindTextureUnit(1, ctx.resource("coc").id());
    glBindTextureUnit(2, ctx.resource("far").id());
    glBindTextureUnit(3, ctx.resource("near").id());
    glBindTextureUnit(4, ctx.resource("hidden").id());
    if (!bilinear_.id()) bilinear_ = createBilinearSampler();
    for (GLuint unit : {2, 3, 4}) glBindSampler(unit, bilinear_.id());
    drawFullscreenTriangle();
    for (GLuint unit : {2, 3, 4}) glBindSampler(unit, 0);
  }

 private:
  GlSampler bilinear_;
};

PassType makeFieldCompositePassType() {
  return {.name = "field_composite",
          .doc = "far, focus and near fields composited back to front (gather's fields)",
          .params = {},
          .create = [](const ParamValues&) { return std::make_unique<FieldCompositePass>(); }};
}

}  // namespace
DOFGRAPH_REGISTER_PASS(makeFieldCompositePassType);
}  // namespace dof
