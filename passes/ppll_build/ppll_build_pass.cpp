// ppll_build: the scene, shaded as the forward pass shades it, appended to per-pixel linked
// lists: each pixel's visible fragment and, where Phi < 1, the hidden ones (weight 1 − Phi),
// the background at infinity included. The node pool is sized from what this frame needs
// (counted by a first draw, or the previous frame's need with a quarter more, drawn again where
// that falls short: one draw a frame while the view holds still), and a pixel whose visible surface
// is in focus with nothing hidden behind it takes no node at all: ppll_sort takes the pinhole
// render there (at f/8 hardly a pixel needs a list).
#include <algorithm>
#include <cmath>
#include <glm/gtc/type_ptr.hpp>
#include <iostream>
#include <optional>

#include "graph/registry.h"
#include "lens/lens_uniforms.h"
#include "scene/gpu_scene.h"
#include "shared/ppll_node.h"
#include "shared/visible_coc.h"

namespace dof {
namespace {

// For the memory estimate: two 16-byte nodes a pixel (builtin:cubes has 1.05, foliage more).
constexpr size_t kNodeEstimatePerPixel = 32;

class PpllBuildPass : public Pass {
 public:
  explicit PpllBuildPass(const ParamValues& p)
      : countFirst_(p.getString("pool_sizing") == "count"),
        maxPerPixel_(p.getFloat("max_nodes_per_pixel")),
        resolveSharp_(static_cast<float>(p.getFloat("resolve_sharp_px"))) {}

  std::vector<SlotDecl> slots() const override {
    return {SlotDecl::textureIn("linear_depth", Format::R32F, "visible depth, from the depth pass"),
            SlotDecl::textureIn("occlusion", Format::R32F, "Phi, from the occlusion pass"),
            SlotDecl::textureIn("depth", Format::Depth32F,
                                "reversed-Z depth buffer, from the depth pass: where Phi is one, "
                                "what lies behind it is turned away before it is shaded"),
            SlotDecl::textureOut("heads", Format::R32UI, "first node of each pixel's list"),
            SlotDecl::bufferOut("nodes", BufferSize::dynamicEachRun(kNodeEstimatePerPixel),
                                "node pool, 16 B a node: sized from the fragments counted"),
            SlotDecl::counterOut("counter", "fragments appended (stored or not)"),
            SlotDecl::textureInternal("early_depth", Format::Depth32F,
                                      "the depth the scene draw is tested against: where Phi is "
                                      "one, the visible surface's, so what lies behind is "
                                      "turned away before it is shaded")};
  }

  void execute(PassContext& ctx) override {
    const glm::ivec2 size = ctx.outputSize();
    const double pixels = double(size.x) * size.y;
    const uint64_t cap =
        std::max<uint64_t>(1, static_cast<uint64_t>(std::ceil(maxPerPixel_ * pixels)));
    uint64_t capacity;
    uint64_t counted = 0;
    // Seen from the CPU to hold nothing blurred: no pixel asks for a node, no count drawn.
    const bool noBlur = nothingToList(ctx);
    ctx.report("skipped_no_blur", noBlur ? 1 : 0);
    // Counted where asked, and on a first frame (no previous count to size it from).
    const bool count = !noBlur && (countFirst_ || !previousNeed_);
    if (!noBlur) prepareEarlyDepth(ctx);
    if (noBlur) {
      capacity = 1;
    } else if (count) {
      counted = appendAll(ctx, true, 0);
      capacity = std::min<uint64_t>(cap, std::max<uint64_t>(1, counted));
    } else {
      const double guess = double(*previousNeed_) * 1.25;
      capacity = std::min<uint64_t>(cap, std::max<uint64_t>(1, static_cast<uint64_t>(guess)));
    }
    ctx.resizeBuffer("nodes", capacity * kPpllNodeBytes);
    // Nothing to list (every pixel in focus, nothing hidden): empty heads, no second draw.
    const bool nothing = noBlur || (count && counted == 0);
    if (nothing) clearHeads(ctx);
    uint64_t needed = nothing ? 0 : appendAll(ctx, false, capacity);
    const bool redraw = !count && needed > capacity && capacity < cap;
    ctx.report("redrawn", redraw ? 1 : 0);
    if (redraw) {
      // The view changed past the headroom: drawn again into a pool of what it asked for, so
      // a frame never loses fragments the cap would have kept.
      capacity = std::min(cap, needed);
      ctx.resizeBuffer("nodes", capacity * kPpllNodeBytes);
      needed = appendAll(ctx, false, capacity);
    }
    previousNeed_ = needed;
    const uint64_t stored = std::min(needed, capacity);
    ctx.report("nodes_needed", double(needed));
    ctx.report("nodes_stored", double(stored));
    ctx.report("overflow", double(needed - stored));
    ctx.report("pool_bytes", double(capacity * kPpllNodeBytes));
    if (needed > stored)
      std::cerr << "warning: " << ctx.passName() << ": " << needed - stored << " of " << needed
                << " fragments did not fit the node pool (" << capacity
                << " nodes; raise max_nodes_per_pixel)\n";
  }

 private:
  // Draws the scene and the background into the lists (or only counts, with countOnly) and
  // returns how many fragments asked for a node.
  uint64_t appendAll(PassContext& ctx, bool countOnly, uint64_t capacity) {
    const glm::ivec2 size = ctx.outputSize();
    Resource& heads = ctx.resource("heads");
    Resource& counter = ctx.resource("counter");
    const uint32_t zero = 0;
    if (!countOnly) clearHeads(ctx);
    glNamedBufferSubData(counter.buffer.id(), 0, 4, &zero);

    const std::string defines = countOnly ? "#define COUNT_ONLY" : "";
    const GLuint scene =
        ctx.program({"include/scene.vert", "ppll_build/append_fragments.frag"}, defines);
    const GLuint background =
        ctx.program({"include/fullscreen.vert", "ppll_build/append_background.frag"}, defines);
    const ViewUniforms view = viewUniformsFor(ctx.camera(), size);
    GpuScene& gpuScene = ctx.scene();
    gpuScene.setViewUniforms(scene, view);
    for (GLuint program : {scene, background}) {
      // The CoC unclamped (the limit only matters past any sharp threshold).
      setLensUniforms(program, ctx.lens(), 1e30);
      glProgramUniform1ui(program, glGetUniformLocation(program, "u_capacity"),
                          static_cast<GLuint>(std::min<uint64_t>(capacity, 0xFFFFFFFEu)));
      glProgramUniform1f(program, glGetUniformLocation(program, "u_resolveSharpPx"), resolveSharp_);
      glProgramUniform1i(program, glGetUniformLocation(program, "u_listEveryPixel"),
                         gpuScene.hasTranslucent());
    }
    glProgramUniform1f(scene, glGetUniformLocation(scene, "u_ambient"),
                       ctx.scene().background().ambient);
    glProgramUniform1i(background, glGetUniformLocation(background, "u_hasEnvironment"),
                       gpuScene.hasEnvironment());
    glProgramUniform3fv(background, glGetUniformLocation(background, "u_backgroundColor"), 1,
                        glm::value_ptr(gpuScene.background().color));
    glProgramUniform1f(background, glGetUniformLocation(background, "u_exposure"), view.exposure);
    glProgramUniformMatrix4fv(background,
                              glGetUniformLocation(background, "u_inverseViewProjection"), 1,
                              GL_FALSE, glm::value_ptr(directionUnprojection(view)));

    const RenderTarget target({}, ctx.resource("early_depth").id(), size.x, size.y);
    glBindImageTexture(0, heads.texture.id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, ctx.resource("nodes").buffer.id());
    glBindBufferBase(GL_ATOMIC_COUNTER_BUFFER, 0, counter.buffer.id());
    glBindTextureUnit(4, ctx.resource("linear_depth").id());
    glBindTextureUnit(5, ctx.resource("occlusion").id());
    glBindTextureUnit(10, gpuScene.environmentTexture());
    // Tested, not written: the hidden fragments are the point where Phi < 1.
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GEQUAL);
    glDepthMask(GL_FALSE);
    gpuScene.draw(scene);
    glDepthMask(GL_TRUE);
    glDisable(GL_DEPTH_TEST);
    glUseProgram(background);
    drawFullscreenTriangle();
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
                    GL_ATOMIC_COUNTER_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    uint32_t count = 0;
    glGetNamedBufferSubData(counter.buffer.id(), 0, 4, &count);
    return count;
  }

  // Every surface the view can see, and the sky, has a CoC under the sharp threshold and under
  // a pixel (so no occlusion window is wider than its pixel: Phi is one everywhere), and no
  // surface is translucent.
  bool nothingToList(PassContext& ctx) const {
    return !ctx.scene().hasTranslucent() &&
           visibleCocOf(ctx).largest < std::min(double(resolveSharp_), 1.0);
  }

  // The depth the scene draw is tested against (shaders/ppll_build/early_depth.frag).
  void prepareEarlyDepth(PassContext& ctx) {
    const glm::ivec2 size = ctx.outputSize();
    const RenderTarget target({}, ctx.resource("early_depth").id(), size.x, size.y);
    glUseProgram(ctx.program({"include/fullscreen.vert", "ppll_build/early_depth.frag"}));
    glBindTextureUnit(0, ctx.resource("depth").id());
    glBindTextureUnit(1, ctx.resource("occlusion").id());
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    drawFullscreenTriangle();
    glDisable(GL_DEPTH_TEST);
  }

  // And the count: a frame that draws nothing leaves no earlier frame's count for ppll_sort.
  static void clearHeads(PassContext& ctx) {
    const uint32_t null = 0xFFFFFFFFu, none = 0;
    glClearTexImage(ctx.resource("heads").texture.id(), 0, GL_RED_INTEGER, GL_UNSIGNED_INT, &null);
    glNamedBufferSubData(ctx.resource("counter").buffer.id(), 0, 4, &none);
  }

  bool countFirst_;
  double maxPerPixel_;
  float resolveSharp_;
  std::optional<uint64_t> previousNeed_;  // none before the first frame
};

PassType makePpllBuildPassType() {
  return {
      .name = "ppll_build",
      .doc = "per-pixel linked lists of the visible and the partially occluded fragments",
      .params =
          {{.name = "pool_sizing",
            .type = ParamType::Enum,
            .defaultValue = "count",
            .choices = {"count", "previous_frame"},
            .doc = "size the node pool from a counting pass (two draws a frame), or from the "
                   "previous frame's need with a quarter more (one draw a frame; counted on the "
                   "first, and drawn again into a pool of its need where a frame asks for more: "
                   "build.redrawn)"},
           {.name = "max_nodes_per_pixel",
            .type = ParamType::Float,
            .defaultValue = 16.0,
            .min = 0.001,
            .max = 1024.0,
            .doc = "cap on the pool, in nodes per output pixel; fragments past it are counted, not "
                   "stored"},
           {.name = "resolve_sharp_px",
            .type = ParamType::Float,
            .defaultValue = 1.0,
            .min = 0.0,
            .max = 64.0,
            .doc = "a visible surface with a CoC under this and nothing hidden behind it gets "
                   "no list: ppll_sort takes the pinhole render there (its sharp_coc_px); 0: "
                   "every pixel gets a list (the thesis)"}},
      .create = [](const ParamValues& p) { return std::make_unique<PpllBuildPass>(p); }};
}

}  // namespace
DOFGRAPH_REGISTER_PASS(makePpllBuildPassType);
}  // namespace dof
