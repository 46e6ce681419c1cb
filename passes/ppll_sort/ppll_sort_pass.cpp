// ppll_sort: keeps each list's K nearest nodes in depth order; in-focus ones resolve in place,
// blurred ones become splats.
#include <algorithm>

#include "graph/registry.h"
#include "lens/lens_uniforms.h"
#include "scene/gpu_scene.h"
#include "shared/pixel_parts.h"
#include "shared/ppll_node.h"
#include "shared/splat_list.h"

namespace dof {
namespace {

// The most slots a pixel may keep (shaders/ppll_sort/sort_lists.comp's KEEP_SLOTS) where
// translucent nodes and their tint nodes come before the K opaque ones.
constexpr int kMaxKeepSlots = 16;

class PpllSortPass : public Pass {
 public:
  explicit PpllSortPass(const ParamValues& p)
      : keep_(p.getInt("keep")),
        sharpCoc_(static_cast<float>(p.getFloat("sharp_coc_px"))),
        nearestFromPinhole_(p.getString("nearest_color") == "pinhole"),
        edgeParts_(p.getBool("edge_parts")),
        maxCoc_(p.getFloat("max_coc_px")),
        sharpFormat_(parseFormat(p.getString("sharp_format"))) {}

  std::vector<SlotDecl> slots() const override {
    std::vector<SlotDecl> slots = {
        SlotDecl::textureIn("heads", Format::R32UI, "list heads, from ppll_build"),
        SlotDecl::bufferIn("nodes", "node pool, from ppll_build"),
        SlotDecl::counterIn("counter", "fragments appended, from ppll_build"),
        SlotDecl::textureIn("pinhole", Format::Any,
                            "the pinhole render (forward), taken where a pixel has no list; "
                            "alpha zero where it left a pixel undrawn (outside_aa \"none\")"),
        splatListSlot(),
        sharpSlot(sharpFormat_),
        SlotDecl::textureOut("complexity", Format::R32F,
                             "list length per pixel (depth complexity)")};
    if (edgeParts_) {
      slots.push_back(SlotDecl::textureIn(
          "pinhole_part_index", Format::R32UI,
          "the same render's record of each pixel its samples' CoCs part (forward's part_index)"));
      slots.push_back(
          SlotDecl::bufferIn("pinhole_parts",
                             "the records (forward's parts): each pixel's near part, colour × "
                             "coverage and coverage, and the mean CoC of each part; a splat each "
                             "at most"));
    }
    return slots;
  }

  void execute(PassContext& ctx) override {
    const glm::ivec2 size = ctx.outputSize();
    uint32_t appended = 0;
    glGetNamedBufferSubData(ctx.resource("counter").buffer.id(), 0, 4, &appended);
    const uint64_t nodeCapacity = ctx.resource("nodes").bytes / kPpllNodeBytes;
    const uint64_t stored = std::min<uint64_t>(appended, nodeCapacity);
    const int slots = ctx.scene().hasTranslucent() ? std::min(4 * keep_, kMaxKeepSlots) : keep_;
    // A parted pixel adds the splat of the part its centre is not on.
    uint32_t parted = 0;
    if (edgeParts_)
      glGetNamedBufferSubData(ctx.resource("pinhole_parts").buffer.id(), 0, 4, &parted);
    const uint64_t capacity =
        std::min<uint64_t>(stored, uint64_t(slots) * size.x * size.y) + parted;

    if (appended == 0) {
      resolveEveryPixelInPlace(ctx);
      return;
    }
    // The pixels the pinhole parted, which this walk may split: a frame with no list parts none.
    if (edgeParts_) ctx.report("pixels_parted", parted);
    const GLuint program = ctx.program(
        {"ppll_sort/sort_lists.comp"},
        sharpDefine(sharpFormat_) + "#define KEEP_SLOTS " + std::to_string(slots) + "\n");
    setLensUniforms(program, ctx.lens(), maxCoc_);
    glProgramUniform1i(program, glGetUniformLocation(program, "u_keep"), keep_);
    glProgramUniform1f(program, glGetUniformLocation(program, "u_sharpCoc"), sharpCoc_);
    glProgramUniform1i(program, glGetUniformLocation(program, "u_nearestFromPinhole"),
                       nearestFromPinhole_);
    glProgramUniform1ui(program, glGetUniformLocation(program, "u_nodeCapacity"),
                        static_cast<GLuint>(nodeCapacity));
    resetSplatList(ctx, capacity, program);
    glBindImageTexture(0, ctx.resource("heads").texture.id(), 0, GL_FALSE, 0, GL_READ_ONLY,
                       GL_R32UI);
    bindSharpImage(ctx, sharpFormat_);
    glBindImageTexture(2, ctx.resource("complexity").texture.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY,
                       GL_R32F);
    glBindTextureUnit(3, ctx.resource("pinhole").texture.id());
    // No pixel parted: forward left its index as it was.
    glProgramUniform1i(program, glGetUniformLocation(program, "u_edgeParts"),
                       edgeParts_ && parted > 0);
    if (edgeParts_) {
      glBindTextureUnit(4, ctx.resource("pinhole_part_index").texture.id());
      glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, ctx.resource("pinhole_parts").buffer.id());
    }
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, ctx.resource("nodes").buffer.id());
    glUseProgram(program);
    dispatchPerPixel(size);
    reportPixels(ctx);
  }

 private:
  // No pixel has a list (ppll_build found nothing blurred or hidden): every one takes the
  // pinhole render with weight one, as the sort would give it, without walking 0 lists.
  static void resolveEveryPixelInPlace(PassContext& ctx) {
    const glm::ivec2 size = ctx.outputSize();
    resetSplatList(ctx, 0, 0, uint32_t(size.x) * uint32_t(size.y));
    const float zero[4] = {0, 0, 0, 0};
    glClearTexImage(ctx.resource("complexity").texture.id(), 0, GL_RED, GL_FLOAT, zero);
    // forward's alpha is one everywhere (opaque, sky and blended surfaces alike): the weight of
    // a pixel resolved in place.
    copyColor(ctx.resource("pinhole").id(), ctx.resource("sharp").id(), size.x, size.y);
    ctx.resource("sharp").uniformAlpha = ctx.resource("pinhole").uniformAlpha;
    reportPixels(ctx);
  }

  // The splat list's counts, and how many pixels had a list.
  static void reportPixels(PassContext& ctx) {
    const glm::ivec2 size = ctx.outputSize();
    const uint32_t unlisted = reportSplatList(ctx).resolvedInPlace;
    ctx.report("pixels_resolved_in_place", unlisted);
    ctx.report("pixels_listed", double(size.x) * size.y - unlisted);
  }

  int keep_;
  float sharpCoc_;
  bool nearestFromPinhole_;
  bool edgeParts_;
  double maxCoc_;
  Format sharpFormat_;
};

PassType makePpllSortPassType() {
  return {
      .name = "ppll_sort",
      .doc = "sorts each pixel's list by depth and keeps the K nearest; splats the blurred ones",
      .params = {{.name = "keep",
                  .type = ParamType::Int,
                  .defaultValue = 2,
                  .min = 1.0,
                  .max = 8.0,
                  .doc = "K, nodes kept a pixel (the thesis keeps 2)"},
                 sharpCocParam(),
                 {.name = "nearest_color",
                  .type = ParamType::Enum,
                  .defaultValue = "pinhole",
                  .choices = {"pinhole", "node"},
                  .doc = "where a pixel's nearest node takes its colour: from `pinhole` "
                         "(multisampled, the mean over the pixel's area: a blurred edge is not "
                         "an aliased edge blurred; not where it left the pixel undrawn) or "
                         "from its own node (the pixel's centre)"},
                 {.name = "edge_parts",
                  .type = ParamType::Bool,
                  .defaultValue = false,
                  .doc = "true: inputs `pinhole_part_index` and `pinhole_parts` (forward's "
                         "part_index and parts) part each pixel whose samples lie at CoCs "
                         "apart (an edge): the part its centre is on goes with its nodes, the "
                         "other is a splat of its own coverage, colour and CoC (in place where "
                         "sharp; with nearest_color pinhole)"},
                 maxCocParam(),
                 sharpFormatParam()},
      .create = [](const ParamValues& p) { return std::make_unique<PpllSortPass>(p); }};
}

}  // namespace
DOFGRAPH_REGISTER_PASS(makePpllSortPassType);
}  // namespace dof
