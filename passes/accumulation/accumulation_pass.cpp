// accumulation: the ground truth of the introduction (Haeberli & Akeley's accumulation
// buffer): the mean of N pinhole renders from points spread over the aperture, each projection
// sheared so the focus plane stays put, with a sub-pixel jitter each for anti-aliasing.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>

#include "accumulation/aperture_samples.h"
#include "graph/registry.h"
#include "shared/pinhole_render.h"

namespace dof {
namespace {

class AccumulationPass : public Pass {
 public:
  explicit AccumulationPass(const ParamValues& p)
      : autoSamples_(p.isAuto("samples")),
        samples_(autoSamples_ ? 0 : p.getInt("samples")),
        cap_(p.getInt("max_samples")),
        perRun_(p.getInt("progressive_samples")),
        progress_(p.getBool("progress")),
        jitter_(p.getBool("jitter")),
        seed_(static_cast<uint32_t>(p.getInt("seed"))) {}

  std::vector<SlotDecl> slots() const override {
    return {
        SlotDecl::textureOut("color", Format::RGBA32F, "the mean over the lens samples, linear"),
        SlotDecl::textureInternal("sample", Format::RGBA32F, "one lens sample's render"),
        SlotDecl::textureInternal("depth", Format::Depth32F, "its depth buffer")};
  }

  // A Complete run adds every sample; a progressive one adds `progressive_samples` a run,
  // starting over on ProgressiveStart. Either way the texture holds the mean of those so far.
  void execute(PassContext& ctx) override {
    if (ctx.camera().cocModel == CocModel::Linear)
      throw InputError(
          "camera.coc_model: \"linear\" is an artist's blur with no lens to sample; "
          "the accumulation buffer renders \"physical\" or \"thesis\"");
    if (ctx.runKind() != RunKind::ProgressiveContinue || done_ == 0) start(ctx);
    const int until = ctx.runKind() == RunKind::Complete ? n_ : std::min(n_, done_ + perRun_);
    const GLuint accumulate =
        ctx.program({"include/fullscreen.vert", "accumulation/accumulate.frag"});
    const bool showProgress = progress_ && ctx.runKind() == RunKind::Complete && isatty(2);
    const auto begin = std::chrono::steady_clock::now();
    for (; done_ < until; ++done_) {
      if (done_ > 0) renderSample(ctx, lens_[done_]);
      add(ctx, accumulate, done_ + 1);
      if (showProgress) printProgress(done_ + 1, n_, begin);
    }
    if (showProgress) std::fputs("\n", stderr);
    ctx.report("samples", n_);
    ctx.report("samples_done", done_);
  }

  Refinement refinement() const override { return {done_, n_}; }

 private:
  // The first sample's depth tells the largest CoC in the frame, and so N for "auto".
  void start(PassContext& ctx) {
    const Camera& camera = ctx.camera();
    const float zero[4] = {0, 0, 0, 0};
    glClearTexImage(ctx.resource("color").id(), 0, GL_RGBA, GL_FLOAT, zero);
    n_ = samples_;
    lens_ =
        apertureSamples(std::max(n_, 1), camera.apertureBlades, camera.apertureRotationDeg, seed_);
    renderSample(ctx, lens_[0]);
    if (autoSamples_) {
      const double maxCoc = largestCoc(ctx);
      n_ = samplesForCoc(maxCoc, cap_);
      ctx.report("max_coc_px", maxCoc);
      // Sample 0 stays the one rendered; the rest come from the set of n_.
      const LensSample first = lens_[0];
      lens_ = apertureSamples(n_, camera.apertureBlades, camera.apertureRotationDeg, seed_);
      lens_[0] = first;
    }
    done_ = 0;
  }

  void renderSample(PassContext& ctx, const LensSample& s) {
    const glm::ivec2 size = ctx.outputSize();
    const Camera& camera = ctx.camera();
    const double aperture = camera.focalLengthMm * 1e-3 / camera.fNumber;
    const glm::dvec2 offset = s.lens * (aperture / 2.0);
    ViewUniforms view = viewUniformsFor(camera, size);
    const glm::dvec2 j = jitter_ ? s.jitter : glm::dvec2(0.0);
    const glm::dmat4 jitter =
        glm::translate(glm::dmat4(1.0), glm::dvec3(j.x * 2.0 / size.x, j.y * 2.0 / size.y, 0.0));
    view.projection =
        glm::mat4(jitter * shearedProjectionMatrix(camera, double(size.x) / size.y, offset));
    const glm::dmat4 toWorld = glm::inverse(viewMatrix(camera));
    view.cameraPosition = glm::vec3(toWorld * glm::dvec4(offset, 0.0, 1.0));
    // Jittered, the N samples integrate the pixel box themselves: each looks a texture up at its
    // own footprint, a pixel's over √N in each direction, so the sum converges to the box over
    // the texture itself rather than the box over its already box-like mip level.
    if (jitter_) view.textureLodBias = -0.5f * std::log2(float(std::max(n_, 1)));

    renderPinhole(ctx, view, ctx.resource("sample").id(), ctx.resource("depth").id());
  }

  // The running mean: mean_k = sample/k + mean_(k-1)·(1 − 1/k), by constant-alpha blending.
  void add(PassContext& ctx, GLuint program, int k) {
    const glm::ivec2 size = ctx.outputSize();
    const RenderTarget target({ctx.resource("color").id()}, 0, size.x, size.y);
    glEnable(GL_BLEND);
    glBlendColor(0.0f, 0.0f, 0.0f, 1.0f / static_cast<float>(k));
    glBlendFunc(GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA);
    glUseProgram(program);
    glBindTextureUnit(0, ctx.resource("sample").id());
    drawFullscreenTriangle();
    glDisable(GL_BLEND);
  }

  // The largest CoC over the first sample's pixels (the background counts at infinity).
  static double largestCoc(PassContext& ctx) {
    const Resource& depth = ctx.resource("depth");
    std::vector<float> d(size_t(depth.width) * depth.height);
    glGetTextureImage(depth.texture.id(), 0, GL_DEPTH_COMPONENT, GL_FLOAT, GLsizei(d.size() * 4),
                      d.data());
    const Lens lens = ctx.lens();
    double largest = 0.0;
    for (float w : d)
      largest = std::max(largest, w > 0.0f ? lens.cocPixels(linearDepthFromWindow(ctx.camera(), w))
                                           : lens.cocPixelsAtInfinity());
    return largest;
  }

  static void printProgress(int done, int total, std::chrono::steady_clock::time_point start) {
    const int width = 30, filled = done * width / total;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "\raccumulation [%.*s%*s] %d/%d samples, %.1f s", filled,
                 "##############################", width - filled, "", done, total, seconds);
  }

  bool autoSamples_;
  int samples_;
  int cap_;
  int perRun_;
  bool progress_;
  bool jitter_;
  uint32_t seed_;
  int n_ = 0;     // samples this result takes
  int done_ = 0;  // samples in it so far
  std::vector<LensSample> lens_;
};

PassType makeAccumulationPassType() {
  return {
      .name = "accumulation",
      .doc = "ground truth: the mean of N pinhole renders over the aperture (accumulation buffer)",
      .params = {{.name = "samples",
                  .type = ParamType::IntOrAuto,
                  .defaultValue = "auto",
                  .min = 1.0,
                  .max = 65536.0,
                  .doc = "lens samples, or auto: one per 4 px of the largest CoC's area"},
                 {.name = "max_samples",
                  .type = ParamType::Int,
                  .defaultValue = 1024,
                  .min = 1.0,
                  .max = 65536.0,
                  .doc = "cap for auto"},
                 {.name = "progressive_samples",
                  .type = ParamType::Int,
                  .defaultValue = 4,
                  .min = 1.0,
                  .max = 65536.0,
                  .doc = "samples a run where the viewer refines progressively"},
                 {.name = "progress",
                  .type = ParamType::Bool,
                  .defaultValue = true,
                  .doc = "a progress bar on stderr (when it is a terminal)"},
                 {.name = "jitter",
                  .type = ParamType::Bool,
                  .defaultValue = true,
                  .doc = "sub-pixel jitter (anti-aliasing); off, pixel centres as the splatting "
                         "methods use"},
                 {.name = "seed",
                  .type = ParamType::Int,
                  .defaultValue = 0,
                  .min = 0.0,
                  .max = 1e9,
                  .doc = "shifts the sample set: two seeds measure the reference's own noise"}},
      .create = [](const ParamValues& p) { return std::make_unique<AccumulationPass>(p); }};
}

}  // namespace
DOFGRAPH_REGISTER_PASS(makeAccumulationPassType);
}  // namespace dof
