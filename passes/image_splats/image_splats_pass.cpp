// image_splats: the single-layer scatter method's input: one splat per pixel of a pinhole
// render, nothing hidden behind it.
#include "graph/registry.h"
#include "lens/lens_uniforms.h"
#include "shared/splat_list.h"

namespace dof {
namespace {

class ImageSplatsPass : public Pass {
 public:
  explicit ImageSplatsPass(const ParamValues& p)
      : sharpCoc_(static_cast<float>(p.getFloat("sharp_coc_px"))),
        maxCoc_(p.getFloat("max_coc_px")),
        sharpFormat_(parseFormat(p.getString("sharp_format"))) {}

  std::vector<SlotDecl> slots() const override {
    return {SlotDecl::textureIn("color", Format::Any, "pinhole colour"),
            SlotDecl::textureIn("depth", Format::Depth32F, "its reversed-Z depth buffer"),
            splatListSlot(), sharpSlot(sharpFormat_)};
  }

  void execute(PassContext& ctx) override {
    const glm::ivec2 size = ctx.outputSize();
    const GLuint program =
        ctx.program({"image_splats/emit_splats.comp"}, sharpDefine(sharpFormat_));
    setLensUniforms(program, ctx.lens(), maxCoc_);
    glProgramUniform1f(program, glGetUniformLocation(program, "u_sharpCoc"), sharpCoc_);
    glProgramUniform1f(program, glGetUniformLocation(program, "u_near"), float(ctx.camera().nearM));
    glProgramUniform1f(program, glGetUniformLocation(program, "u_far"), float(ctx.camera().farM));
    resetSplatList(ctx, uint64_t(size.x) * size.y, program);
    glBindTextureUnit(0, ctx.resource("color").id());
    glBindTextureUnit(1, ctx.resource("depth").id());
    bindSharpImage(ctx, sharpFormat_);
    glUseProgram(program);
    dispatchPerPixel(size);
    reportSplatList(ctx);
  }

 private:
  float sharpCoc_;
  double maxCoc_;
  Format sharpFormat_;
};

PassType makeImageSplatsPassType() {
  return {.name = "image_splats",
          .doc = "one splat per pixel of a pinhole image (single-layer scatter)",
          .params = {sharpCocParam(), maxCocParam(), sharpFormatParam()},
          .create = [](const ParamValues& p) { return std::make_unique<ImageSplatsPass>(p); }};
}

}  // namespace
DOFGRAPH_REGISTER_PASS(makeImageSplatsPassType);
}  // namespace dof
