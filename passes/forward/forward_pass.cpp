// forward: the pinhole render of the scene, shaded (Blinn-Phong, lights, ambient, emissive),
// multisampled where asked and resolved to one sample a pixel.
#include <string>

#include "graph/registry.h"
#include "shared/pinhole_render.h"

namespace dof {
namespace {

class ForwardPass : public Pass {
 public:
  explicit ForwardPass(const ParamValues& params)
      : ambient_(static_cast<float>(params.getFloat("ambient"))),
        samples_(params.getInt("samples")) {}

  std::vector<SlotDecl> slots() const override {
    return {
        SlotDecl::textureOut("color", Format::RGBA16F, "linear HDR radiance of the pinhole render"),
        SlotDecl::textureOut("depth", Format::Depth32F, "reversed-Z depth buffer")};
  }

  void execute(PassContext& ctx) override {
    const glm::ivec2 size = ctx.outputSize();
    const ViewUniforms view = viewUniformsFor(ctx.camera(), size);
    if (samples_ == 1) {
      renderPinhole(ctx, view, ctx.resource("color").id(), ctx.resource("depth").id(), ambient_);
      return;
    }
    prepareMultisampled(size);
    renderPinhole(ctx, view, msColor_.id(), msDepth_.id(), ambient_);
    // The resolve: colour averaged over the samples, depth of one sample (depth does not blend).
    const RenderTarget from({msColor_.id()}, msDepth_.id(), size.x, size.y);
    const RenderTarget to({ctx.resource("color").id()}, ctx.resource("depth").id(), size.x, size.y);
    glBlitNamedFramebuffer(from.id(), to.id(), 0, 0, size.x, size.y, 0, 0, size.x, size.y,
                           GL_COLOR_BUFFER_BIT, GL_LINEAR);
    glBlitNamedFramebuffer(from.id(), to.id(), 0, 0, size.x, size.y, 0, 0, size.x, size.y,
                           GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    ctx.report(kScratchBytesReport, double(size.x) * size.y * samples_ * (8 + 4));
  }

 private:
  void prepareMultisampled(glm::ivec2 size) {
    if (size == msSize_) return;
    GLint most = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &most);
    if (samples_ > most)
      throw InputError("field 'samples': " + std::to_string(samples_) +
                       " samples a pixel, but this GL allows at most " + std::to_string(most));
    msColor_ = createMultisampled(GL_RGBA16F, size);
    msDepth_ = createMultisampled(GL_DEPTH_COMPONENT32F, size);
    msSize_ = size;
  }
  GlTexture createMultisampled(GLenum format, glm::ivec2 size) const {
    GLuint id = 0;
    glCreateTextures(GL_TEXTURE_2D_MULTISAMPLE, 1, &id);
    glTextureStorage2DMultisample(id, samples_, format, size.x, size.y, GL_TRUE);
    return GlTexture(id);
  }

  float ambient_;
  int samples_;
  glm::ivec2 msSize_{0, 0};
  GlTexture msColor_, msDepth_;
};

PassType makeForwardPassType() {
  return {.name = "forward",
          .doc =
              "pinhole render of the scene: Blinn-Phong with its lights, ambient, base colour, "
              "emissive",
          .params = {{.name = "ambient",
                      .type = ParamType::Float,
                      .defaultValue = 0.08,
                      .min = 0.0,
                      .max = 10.0,
                      .doc = "ambient light, as a fraction of the base colour"},
                     {.name = "samples",
                      .type = ParamType::Int,
                      .defaultValue = 1,
                      .min = 1.0,
                      .max = 16.0,
                      .doc = "multisamples a pixel (anti-aliasing), resolved by their mean; "
                             "llvmpipe allows 4"}},
          .create = [](const ParamValues& p) { return std::make_unique<ForwardPass>(p); }};
}

}  // namespace
DOFGRAPH_REGISTER_PASS(makeForwardPassType);
}  // namespace dof
