// forward: the pinhole render of the scene, shaded (glTF PBR: lights and environment, emissive;
// translucent surfaces far to near over the opaque ones),
// multisampled and supersampled where asked, resolved to one sample a pixel; with focus_coc_px
// the in-focus part of each pixel as well (its colour × coverage, and the coverage).
#include <algorithm>
#include <cmath>
#include <string>

#include "graph/registry.h"
#include "shared/pinhole_render.h"
#include "shared/visible_coc.h"

namespace dof {
namespace {

class ForwardPass : public Pass {
 public:
  explicit ForwardPass(const ParamValues& params)
      : ambient_(static_cast<float>(params.getFloat("ambient"))),
        samples_(params.getInt("samples")),
        supersample_(params.getInt("supersample")),
        focusCocPx_(static_cast<float>(params.getFloat("focus_coc_px"))) {}

  std::vector<SlotDecl> slots() const override {
    std::vector<SlotDecl> slots = {
        SlotDecl::textureOut("color", Format::RGBA16F, "linear HDR radiance of the pinhole render"),
        SlotDecl::textureOut("depth", Format::Depth32F, "reversed-Z depth buffer")};
    if (focusCocPx_ > 0)
      slots.push_back(SlotDecl::textureOut(
          "focus", Format::RGBA16F,
          "the opaque surfaces and sky in focus (CoC under focus_coc_px): their colour × "
          "the share of the pixel they cover, and that share"));
    return slots;
  }

  void execute(PassContext& ctx) override {
    const glm::ivec2 out = ctx.outputSize();
    const FocusCase focusCase = focusCocPx_ > 0 ? focusCaseOf(ctx) : FocusCase::None;
    const bool withFocus = focusCase == FocusCase::Mixed;
    const GLuint focus = withFocus ? ctx.resource("focus").id() : 0;
    auto finish = [&] {
      // Wholly in focus, the in-focus part is the render itself (alpha one: coverage one);
      // wholly blurred, nothing: no second target drawn either way.
      if (focusCase == FocusCase::All) {
        blit(ctx.resource("color").id(), 0, out, ctx.resource("focus").id(), 0, out);
      } else if (focusCase == FocusCase::Nothing) {
        const float zero[4] = {0, 0, 0, 0};
        glClearTexImage(ctx.resource("focus").id(), 0, GL_RGBA, GL_FLOAT, zero);
      }
    };
    if (samples_ == 1 && supersample_ == 1) {
      renderPinhole(ctx, viewUniformsFor(ctx.camera(), out), ctx.resource("color").id(),
                    ctx.resource("depth").id(), ambient_, out, {focus, focusCocPx_});
      finish();
      return;
    }
    const glm::ivec2 big = out * supersample_;
    prepare(big, withFocus);
    const GLuint color = ctx.resource("color").id(), depth = ctx.resource("depth").id();
    // Multisampled, then resolved to one sample a (supersampled) pixel; supersampled, then
    // halved: a linear blit to half size averages each 2×2 block, a box filter.
    const bool ms = samples_ > 1, ss = supersample_ > 1;
    renderPinhole(ctx, viewUniformsFor(ctx.camera(), big), ms ? msColor_.id() : bigColor_.id(),
                  ms ? msDepth_.id() : bigDepth_.id(), ambient_, big,
                  {withFocus ? (ms ? msFocus_.id() : bigFocus_.id()) : 0, focusCocPx_});
    if (ms) {
      blit(msColor_.id(), msDepth_.id(), big, ss ? bigColor_.id() : color,
           ss ? bigDepth_.id() : depth, big);
      if (withFocus) blit(msFocus_.id(), 0, big, ss ? bigFocus_.id() : focus, 0, big);
    }
    if (ss) {
      blit(bigColor_.id(), bigDepth_.id(), big, color, depth, out);
      if (withFocus) blit(bigFocus_.id(), 0, big, focus, 0, out);
    }
    finish();
    ctx.report(kScratchBytesReport, double(scratchBytes_));
  }

 private:
  // Whether the frame can hold both in-focus and blurred surfaces (shared/visible_coc.h).
  enum class FocusCase { None, Mixed, All, Nothing };
  FocusCase focusCaseOf(PassContext& ctx) const {
    const VisibleCoc seen = visibleCocOf(ctx);
    if (seen.largest < focusCocPx_) return FocusCase::All;
    if (seen.least >= focusCocPx_) return FocusCase::Nothing;
    return FocusCase::Mixed;
  }

  // Colour filtered linearly, depth (where given) taken from one sample (depth does not blend).
  static void blit(GLuint fromColor, GLuint fromDepth, glm::ivec2 from, GLuint toColor,
                   GLuint toDepth, glm::ivec2 to) {
    const RenderTarget source({fromColor}, fromDepth, from.x, from.y);
    const RenderTarget target({toColor}, toDepth, to.x, to.y);
    glBlitNamedFramebuffer(source.id(), target.id(), 0, 0, from.x, from.y, 0, 0, to.x, to.y,
                           GL_COLOR_BUFFER_BIT, GL_LINEAR);
    if (fromDepth)
      glBlitNamedFramebuffer(source.id(), target.id(), 0, 0, from.x, from.y, 0, 0, to.x, to.y,
                             GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  }

  // The multisampled and supersampled targets for `big`; the in-focus ones only once a frame
  // has both in-focus and blurred surfaces (`withFocus`).
  void prepare(glm::ivec2 big, bool withFocus) {
    if (big == preparedSize_ && (!withFocus || focusPrepared_)) return;
    scratchBytes_ = 0;
    focusPrepared_ = withFocus;
    msFocus_ = GlTexture();
    bigFocus_ = GlTexture();
    if (samples_ > 1) {
      GLint most = 0;
      glGetIntegerv(GL_MAX_SAMPLES, &most);
      if (samples_ > most)
        throw InputError("field 'samples': " + std::to_string(samples_) +
                         " samples a pixel, but this GL allows at most " + std::to_string(most));
      msColor_ = createMultisampled(GL_RGBA16F, big);
      msDepth_ = createMultisampled(GL_DEPTH_COMPONENT32F, big);
      scratchBytes_ += size_t(big.x) * big.y * samples_ * (8 + 4);
      if (withFocus) {
        msFocus_ = createMultisampled(GL_RGBA16F, big);
        scratchBytes_ += size_t(big.x) * big.y * samples_ * 8;
      }
    }
    if (supersample_ > 1) {
      bigColor_ = createTexture2D(GL_RGBA16F, big.x, big.y);
      bigDepth_ = createTexture2D(GL_DEPTH_COMPONENT32F, big.x, big.y);
      scratchBytes_ += size_t(big.x) * big.y * (8 + 4);
      if (withFocus) {
        bigFocus_ = createTexture2D(GL_RGBA16F, big.x, big.y);
        scratchBytes_ += size_t(big.x) * big.y * 8;
      }
    }
    preparedSize_ = big;
  }
  GlTexture createMultisampled(GLenum format, glm::ivec2 size) const {
    GLuint id = 0;
    glCreateTextures(GL_TEXTURE_2D_MULTISAMPLE, 1, &id);
    glTextureStorage2DMultisample(id, samples_, format, size.x, size.y, GL_TRUE);
    return GlTexture(id);
  }

  float ambient_;
  int samples_;
  int supersample_;
  float focusCocPx_;
  glm::ivec2 preparedSize_{0, 0};
  bool focusPrepared_ = false;
  size_t scratchBytes_ = 0;
  GlTexture msColor_, msDepth_, msFocus_, bigColor_, bigDepth_, bigFocus_;
};

PassType makeForwardPassType() {
  return {.name = "forward",
          .doc =
              "pinhole render of the scene: glTF PBR with its lights and the environment (or a "
              "uniform sky of `ambient`), emissive, translucent surfaces composited far to near",
          .params = {{.name = "ambient",
                      .type = ParamType::Float,
                      .defaultValue = 0.08,
                      .min = 0.0,
                      .max = 10.0,
                      .doc = "radiance of a uniform white sky lighting the scene where the "
                             "background has no environment map (which lights it otherwise)"},
                     {.name = "samples",
                      .type = ParamType::Int,
                      .defaultValue = 1,
                      .min = 1.0,
                      .max = 16.0,
                      .doc = "multisamples a pixel (anti-aliasing), resolved by their mean; "
                             "llvmpipe allows 4"},
                     {.name = "supersample",
                      .type = ParamType::Int,
                      .defaultValue = 1,
                      .min = 1.0,
                      .max = 2.0,
                      .doc = "2: rendered at twice the size (textures too looked up at half a "
                             "pixel's footprint) and box-filtered down; with samples 4, 16 "
                             "samples a pixel"},
                     {.name = "focus_coc_px",
                      .type = ParamType::Float,
                      .defaultValue = 0.0,
                      .min = 0.0,
                      .max = 1024.0,
                      .doc = "> 0: also the output `focus`, the opaque surfaces and sky whose CoC "
                             "is under this many pixels: their colour × coverage of each pixel, "
                             "and the coverage (for ppll_sort's focus input)"}},
          .create = [](const ParamValues& p) { return std::make_unique<ForwardPass>(p); }};
}

}  // namespace
DOFGRAPH_REGISTER_PASS(makeForwardPassType);
}  // namespace dof
