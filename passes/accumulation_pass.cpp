// accumulation: the ground truth of the introduction (Haeberli & Akeley's accumulation
// buffer): the mean of N pinhole renders from points spread over the aperture, each projection
// sheared so the focus plane stays put, with a sub-pixel jitter each for anti-aliasing.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>

#include "aperture_samples.h"
#include "pinhole_render.h"
#include "registry.h"

namespace dof {
namespace {

class AccumulationPass : public Pass {
 public:
  explicit AccumulationPass(const ParamValues& p)
      : autoSamples_(p.isAuto("samples")),
        samples_(autoSamples_ ? 0 : p.getInt("samples")),
        cap_(p.getInt("max_samples")),
        ambient_(static_cast<float>(p.getFloat("ambient"))),
        progress_(p.getBool("progress")),
        jitter_(p.getBool("jitter")) {}

  std::vector<SlotDecl> slots() const override {
    return {
        SlotDecl::textureOut("color", Format::RGBA32F, "the mean over the lens samples, linear"),
        SlotDecl::textureOut("sample", Format::RGBA32F, "scratch: one lens sample's render"),
        SlotDecl::textureOut("depth", Format::Depth32F, "scratch: its depth buffer")};
  }

  void execute(PassContext& ctx) override {
    const Camera& camera = ctx.camera();
    const GLuint accumulate = ctx.program({"fullscreen.vert", "accumulate.frag"});
    const float zero[4] = {0, 0, 0, 0};
    glClearTexImage(ctx.resource("color").id(), 0, GL_RGBA, GL_FLOAT, zero);

    // The first sample's depth tells the largest CoC in the frame, and so N for "auto";
    // every sample then weighs 1/N (the first is added once N is known).
    int n = samples_;
    const auto start = std::chrono::steady_clock::now();
    const bool showProgress = progress_ && isatty(2);
    std::vector<LensSample> lens =
        apertureSamples(std::max(n, 1), camera.apertureBlades, camera.apertureRotationDeg);
    renderSample(ctx, lens[0]);
    if (autoSamples_) {
      const double maxCoc = largestCoc(ctx);
      n = samplesForCoc(maxCoc, cap_);
      ctx.report("max_coc_px", maxCoc);
      lens = apertureSamples(n, camera.apertureBlades, camera.apertureRotationDeg);
    }
    ctx.report("samples", n);
    for (int i = 0; i < n; ++i) {
      if (i > 0) renderSample(ctx, lens[i]);
      add(ctx, accumulate, 1.0f / n);
      if (showProgress) printProgress(i + 1, n, start);
    }
    if (showProgress) std::fputs("\n", stderr);
  }

 private:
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

    renderPinhole(ctx, view, ctx.resource("sample").id(), ctx.resource("depth").id(), ambient_);
  }

  void add(PassContext& ctx, GLuint program, float weight) {
    const glm::ivec2 size = ctx.outputSize();
    const RenderTarget target({ctx.resource("color").id()}, 0, size.x, size.y);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glProgramUniform1f(program, glGetUniformLocation(program, "u_weight"), weight);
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
  float ambient_;
  bool progress_;
  bool jitter_;
};

PassType makeAccumulationPassType() {
  return {
      "accumulation",
      "ground truth: the mean of N pinhole renders over the aperture (accumulation buffer)",
      {{"samples",
        ParamType::IntOrAuto,
        "auto",
        1.0,
        65536.0,
        {},
        "lens samples, or auto: one per 4 px of the largest CoC's area"},
       {"max_samples", ParamType::Int, 1024, 1.0, 65536.0, {}, "cap for auto"},
       {"ambient", ParamType::Float, 0.08, 0.0, 10.0, {}, "ambient light, as the forward pass'"},
       {"progress",
        ParamType::Bool,
        true,
        {},
        {},
        {},
        "a progress bar on stderr (when it is a terminal)"},
       {"jitter",
        ParamType::Bool,
        true,
        {},
        {},
        {},
        "sub-pixel jitter (anti-aliasing); off, pixel centres as the splatting methods use"}},
      [](const ParamValues& p) { return std::make_unique<AccumulationPass>(p); }};
}

}  // namespace
DOFGRAPH_REGISTER_PASS(makeAccumulationPassType);
}  // namespace dof
