// splat: every splat as a sprite of its CoC, weighted so each sums to one, added into a float
// target that starts from the in-focus nodes resolved in place. With near_field "layer" the
// splats in front of the focus plane add into a target of their own: its weight is the near
// field's coverage, and normalize composites it over the rest (a blurred foreground spreads
// over what is behind it instead of being averaged away by it); with in_focus "layer" too the
// in-focus nodes resolved in place are a layer between the near field and the rest (what lies
// behind a surface in focus does not show through it). With spread "pyramid" a CoC
// wider than sprite_px is merged with its neighbours on a coarser level (sprite_pyramid.h), so
// a source pixel costs no more fragments than one of CoC sprite_px and the cost stops growing
// with the blur. With flat_background a one-coloured sky's splats are left out wherever only
// the sky reaches (flat_background.h).
#include "graph/registry.h"
#include "scene/gpu_scene.h"
#include "shared/pixel_parts.h"
#include "shared/splat_list.h"
#include "splat/flat_background.h"
#include "splat/sharp_start.h"
#include "splat/splat_receivers.h"
#include "splat/sprite_draw.h"
#include "splat/sprite_pyramid.h"
#include "splat/surface_ends_list.h"

namespace dof {
namespace {

class SplatPass : public Pass {
 public:
  explicit SplatPass(const ParamValues& p)
      : format_(parseFormat(p.getString("format"))),
        nearFormat_(p.getString("near_format") == "as_format"
                        ? format_
                        : parseFormat(p.getString("near_format"))),
        focusFormat_(parseFormat(p.getString("focus_format"))),
        autoThreshold_(p.getFloat("auto_threshold_px")),
        nearLayer_(p.getString("near_field") == "layer"),
        focusLayer_(nearLayer_ && p.getString("in_focus") == "layer"),
        pyramid_(p.getString("spread") == "pyramid" ? float(p.getFloat("sprite_px")) : 0.0f,
                 p.getInt("detail"),
                 {.contrast = float(p.getFloat("merge_contrast")),
                  .unmergedPx = float(p.getFloat("unmerged_px")),
                  .budget = float(p.getFloat("unmerged_budget"))},
                 sumsFormat(format_), sumsFormat(nearFormat_)),
        flatBackground_(p.getBool("flat_background")),
        limitReach_(p.getString("behind_reach") == "receiver"),
        partShapes_(p.getBool("part_shapes")),
        sharpSpread_(p.getBool("sharp_spread")) {
    if (sharpSpread_ && !partShapes_)
      throw InputError(
          "field 'sharp_spread': true needs part_shapes true (the parts say where a part lies in "
          "its pixel, which it spreads from)");
  }

  std::vector<SlotDecl> slots() const override {
    std::vector<SlotDecl> slots = {
        SlotDecl::bufferIn("splats", "splat list, from ppll_sort or image_splats"),
        SlotDecl::textureIn("sharp", Format::Any, "in-focus nodes, from the same pass"),
        SlotDecl::textureIn("psf_sat", Format::RGBA32F, "PSF summed-area table, from psf"),
        accumSlot("accum", format_,
                  focusLayer_ ? "Σ colour × weight, Σ weight behind the focus plane"
                              : "Σ colour × weight, Σ weight, behind and in the "
                                "focus plane"),
        SlotDecl::textureOut("focus_accum", focusFormat_,
                             focusLayer_ ? "the in-focus nodes, Σ colour × weight, Σ weight "
                                           "(the layer's coverage)"
                                         : "zero: in_focus mixed keeps them in accum"),
        accumSlot("near_accum", nearFormat_,
                  nearLayer_ ? "Σ colour × weight, Σ weight in front of the focus plane"
                             : "zero: near_field mixed keeps every splat in accum")};
    if (partShapes_) {
      slots.push_back(SlotDecl::textureIn(
          "part_index", Format::R32UI,
          "each parted pixel's record in `parts` (forward's part_index), for the splats of its "
          "parts (ppll_sort's edge_parts)"));
      slots.push_back(SlotDecl::bufferIn(
          "parts", "the records (forward's parts): where each part of the pixel lies in it"));
    }
    if (sharpSpread_)
      slots.push_back(SlotDecl::textureIn(
          "coc", Format::Any,
          "each pixel's signed CoC, from coc: an in-focus pixel spreads into a neighbour on "
          "another surface"));
    auto add = [&](std::vector<SlotDecl> internals) {
      for (SlotDecl& s : internals) slots.push_back(std::move(s));
    };
    add(pyramid_.slots());
    if (flatBackground_) add(FlatBackground::slots());
    if (limitReach_) add(SplatReceivers::slots());
    if (sharpSpread_) {
      slots.push_back(SurfaceEndsList::slot());
      slots.push_back(SharpStart::slot());
    }
    return slots;
  }

  void execute(PassContext& ctx) override {
    const glm::ivec2 size = ctx.outputSize();
    const SplatListStats list = readSplatStats(ctx.resource("splats").buffer.id());
    // An empty list has nothing to limit (and no sprite to draw).
    limitingReach_ = limitReach_ && list.count > 0;
    pyramid_.prepare(ctx, pyramid_.levelsFor(list.maxCoc, size), limitingReach_, nearLayer_);
    ctx.report("pyramid_levels", pyramid_.levels());
    // An environment is no one colour: every splat of it is drawn.
    ctx.beginStage("flat_background");
    if (flatBackground_ && list.count > 0 && !ctx.scene().hasEnvironment())
      flat_.classify(ctx, pyramid_,
                     {.splatCount = list.count,
                      .largestCoc = list.maxCoc,
                      .color = ctx.scene().background().color * float(ctx.camera().exposureScale()),
                      .nearLayer = nearLayer_,
                      .sharp = ctx.resource("sharp").id()});
    else
      flat_.disable();
    ctx.beginStage("receivers");
    if (limitingReach_) receivers_.build(ctx, pyramid_, list.count, ctx.resource("sharp").id());
    ctx.beginStage("sprites");
    if (format_ == Format::Any || nearFormat_ == Format::Any) {
      // Half floats hold a sprite's weight Kn/CoC² well while the CoC is small; past the
      // threshold the sums need 32 bits (docs/splat_precision.md measures where).
      const Format chosen = list.maxCoc > autoThreshold_ ? Format::RGBA32F : Format::RGBA16F;
      if (format_ == Format::Any) ctx.setTextureFormat("accum", chosen);
      if (nearFormat_ == Format::Any) ctx.setTextureFormat("near_accum", chosen);
      ctx.report("format_bits", chosen == Format::RGBA32F ? 32 : 16);
    }
    const char* sharpLayer = focusLayer_ ? "focus_accum" : "accum";
    const char* emptyLayer = focusLayer_ ? "accum" : "focus_accum";
    const bool spread = startFromSharp(ctx, sharpLayer);
    const float zero[4] = {0, 0, 0, 0};
    glClearTexImage(ctx.resource(emptyLayer).id(), 0, GL_RGBA, GL_FLOAT, zero);
    glClearTexImage(ctx.resource("near_accum").id(), 0, GL_RGBA, GL_FLOAT, zero);
    // One draw a layer, each into its own target: a fragment writes one texture, and a splat
    // of the other layer is dropped in the vertex shader before it makes any.
    const SpriteDraw draw = spriteDrawFor(pyramid_.widestTexels(0, list.maxCoc));
    ctx.report("sprite_points", draw.points ? 1 : 0);
    uint32_t endsCount = 0;  // the splats whose surface ends at a side, listed
    if (sharpSpread_ && list.count > 0) {
      bindParts(ctx);
      glBindTextureUnit(7, ctx.resource("coc").id());
      endsCount = ends_.list(ctx, list.count);
    }
    const SplatCounts counts{list.count, endsCount};
    if (nearLayer_) drawSplats(ctx, counts, draw, "near_accum", "#define LAYER_NEAR\n");
    drawSplats(ctx, counts, draw, "accum", nearLayer_ ? "#define LAYER_FAR\n" : "");
    ctx.beginStage("pyramid");
    pyramid_.splat(
        ctx, list.count, list.maxCoc, [&](GLuint gather) { flat_.bind(gather); },
        [&](GLuint program, int level) { bindReceivers(ctx, program, level); });
    ctx.report("unmerged", pyramid_.unmerged());
    pyramid_.addInto(ctx, ctx.resource("accum").id(), false,
                     limitingReach_ ? SplatReceivers::pixels(ctx) : 0);
    if (nearLayer_) pyramid_.addInto(ctx, ctx.resource("near_accum").id(), true);
    ctx.beginStage("flat_fill");
    ctx.report("flat_background_tiles", flat_.fill(ctx, ctx.resource("accum").id()));
    if (list.count == 0) {
      // Nothing was drawn: each layer is as it started, which normalize need not read to know.
      ctx.resource(sharpLayer).uniformAlpha =
          spread ? std::nullopt : ctx.resource("sharp").uniformAlpha;
      ctx.resource(emptyLayer).uniformAlpha = 0.0f;
      ctx.resource("near_accum").uniformAlpha = 0.0f;
    }
  }

 private:
  // The in-focus nodes resolved in place start `layer`; returns whether their light spread
  // over the neighbours rather than being copied. A frame that parts no pixel (its parts list
  // holds no record) spreads nothing: the layer starts as a copy.
  bool startFromSharp(PassContext& ctx, const char* layer) const {
    const bool spread = sharpSpread_ && ctx.resource("parts").bytes > kPixelPartsHeaderBytes;
    SharpStart::start(ctx, layer, spread, [&] {
      bindParts(ctx);
      glBindTextureUnit(7, ctx.resource("coc").id());
    });
    return spread;
  }

  // A coarse level's sums as the image's they are added into; where the image's is chosen as
  // the frame runs, the wider.
  static Format sumsFormat(Format image) { return image == Format::Any ? Format::RGBA32F : image; }
  // Adds the splats `layer` selects (every one where it is empty) of level 0 into the target
  // `slot`, drawn as `draw` says.
  struct SplatCounts {
    uint32_t all, ends;
  };
  void drawSplats(PassContext& ctx, SplatCounts count, const SpriteDraw& draw, const char* slot,
                  const std::string& layer) const {
    const glm::ivec2 size = ctx.outputSize();
    const RenderTarget target({ctx.resource(slot).id()}, 0, size.x, size.y);
    enableAdditiveBlending();
    // With sharp_spread, a second draw adds what whole pixels' light crossing the ends of their
    // surfaces from their boxes changes (sprite.frag's ENDS_ONLY), of the few splats listed.
    for (const char* ends : {"", "#define ENDS_ONLY\n"}) {
      if (*ends && (!sharpSpread_ || count.ends == 0)) break;
      const GLuint program =
          ctx.program({"splat/sprite.vert", "splat/sprite.frag"}, layer + draw.define() + ends);
      pyramid_.setLayout(program);
      flat_.bind(program);
      bindReceivers(ctx, program, 0);
      glProgramUniform2f(program, glGetUniformLocation(program, "u_regionOrigin"), 0.0f, 0.0f);
      glProgramUniform2f(program, glGetUniformLocation(program, "u_viewport"), float(size.x),
                         float(size.y));
      glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, ctx.resource("splats").buffer.id());
      glBindTextureUnit(0, ctx.resource("psf_sat").id());
      glProgramUniform1i(program, uniformLocation(program, "u_partShapes"), partShapes_);
      glProgramUniform1i(program, uniformLocation(program, "u_surfaceEnds"), sharpSpread_);
      if (sharpSpread_) glBindTextureUnit(7, ctx.resource("coc").id());
      bindParts(ctx);
      glUseProgram(program);
      draw.draw(GLsizei(*ends ? count.ends : count.all));
    }
    glDisable(GL_BLEND);
  }

  // Forward's parts, where splats of parted pixels are drawn where their parts lie.
  void bindParts(PassContext& ctx) const {
    if (!partShapes_) return;
    glBindTextureUnit(6, ctx.resource("part_index").id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, ctx.resource("parts").buffer.id());
  }

  void bindReceivers(PassContext& ctx, GLuint program, int level) const {
    glProgramUniform1i(program, uniformLocation(program, "u_limitReach"), limitingReach_);
    if (limitingReach_) receivers_.bind(ctx, program, level);
  }

  static SlotDecl accumSlot(const char* name, Format format, const char* doc) {
    return format == Format::Any ? SlotDecl::textureOutChosenAtRun(
                                       name, std::string(doc) + "; format by the largest CoC")
                                 : SlotDecl::textureOut(name, format, doc);
  }

  Format format_;  // Any: chosen from the largest CoC
  Format nearFormat_;
  Format focusFormat_;
  double autoThreshold_;
  bool nearLayer_;
  bool focusLayer_;
  SpritePyramid pyramid_;
  bool flatBackground_;
  FlatBackground flat_;
  bool limitReach_;
  bool limitingReach_ = false;  // this frame
  bool partShapes_;
  bool sharpSpread_;
  SplatReceivers receivers_;
  SurfaceEndsList ends_;
};

PassType makeSplatPassType() {
  return {.name = "splat",
          .doc = "point splatting: a PSF sprite of each splat's CoC, additively blended",
          .params = {{.name = "format",
                      .type = ParamType::Enum,
                      .defaultValue = "rgba32f",
                      .choices = {"rgba32f", "rgba16f", "auto"},
                      .doc = "accumulation target of the splats behind the focus plane, and of "
                             "the near field's unless near_format says (the thesis: 16-bit, with "
                             "32-bit alpha for CoC near 128); auto: rgba16f unless the largest "
                             "CoC passes auto_threshold_px"},
                     {.name = "near_format",
                      .type = ParamType::Enum,
                      .defaultValue = "as_format",
                      .choices = {"as_format", "rgba32f", "rgba16f", "auto"},
                      .doc = "the near field's accumulation target (near_accum): its coverage "
                             "is its summed weight, which half floats round where it is "
                             "composited over the rest (builtin:foreground f/1.4 0.7 dB)"},
                     floatFormatParam("focus_format",
                                      "the in-focus layer's accumulation target (focus_accum): "
                                      "few and small sprites a pixel, which half floats hold"),
                     {.name = "auto_threshold_px",
                      .type = ParamType::Float,
                      .defaultValue = 8.0,
                      .min = 1.0,
                      .max = 16384.0,
                      .doc = "with format auto, a largest CoC above this takes rgba32f"},
                     {.name = "near_field",
                      .type = ParamType::Enum,
                      .defaultValue = "layer",
                      .choices = {"layer", "mixed"},
                      .doc = "layer: splats in front of the focus plane form a layer of their "
                             "own, composited over the rest with its coverage; mixed: one sum "
                             "for all, normalized together (the thesis)"},
                     {.name = "in_focus",
                      .type = ParamType::Enum,
                      .defaultValue = "layer",
                      .choices = {"layer", "mixed"},
                      .doc = "with near_field layer, layer: the in-focus nodes form a layer of "
                             "their own between the near field and the splats behind, so a "
                             "blurred background does not bleed over a sharp surface before it; "
                             "mixed: normalized with the splats behind"},
                     {.name = "spread",
                      .type = ParamType::Enum,
                      .defaultValue = "pyramid",
                      .choices = {"pyramid", "exact"},
                      .doc = "pyramid: a CoC wider than sprite_px splats at the level of an "
                             "image pyramid where it is sprite_px wide at most, merged with "
                             "its block's splats (a cost that does not grow with the CoC); "
                             "exact: every sprite at full resolution (cost ∝ CoC²)"},
                     {.name = "sprite_px",
                      .type = ParamType::Float,
                      .defaultValue = 8.0,
                      .min = 2.0,
                      .max = 1024.0,
                      .doc = "with spread pyramid, the widest CoC splatted unmerged at full "
                             "resolution; wider ones merge on coarser levels"},
                     {.name = "detail",
                      .type = ParamType::Int,
                      .defaultValue = 1,
                      .min = 0.0,
                      .max = 4.0,
                      .doc = "with spread pyramid, how many levels finer than its merge level a "
                             "merged sprite is drawn (sprites up to sprite_px · 2^detail texels)"},
                     {.name = "merge_contrast",
                      .type = ParamType::Float,
                      .defaultValue = 2.0,
                      .min = 0.0,
                      .max = 1e6,
                      .doc = "with spread pyramid, a source brighter than this times its "
                             "block's mean luminance (a highlight among dim neighbours) is not "
                             "merged but drawn on its own, where it is (splat.unmerged); 0: "
                             "every source merges"},
                     {.name = "unmerged_px",
                      .type = ParamType::Float,
                      .defaultValue = 32.0,
                      .min = 2.0,
                      .max = 252.0,
                      .doc = "with spread pyramid, the widest a source that is not merged is "
                             "drawn: at full resolution up to this CoC, on the first coarser "
                             "level where it fits beyond (at most this² fragments a source)"},
                     {.name = "unmerged_budget",
                      .type = ParamType::Float,
                      .defaultValue = 1.0 / 64.0,
                      .min = 0.0,
                      .max = 1.0,
                      .doc = "with spread pyramid, the most sources kept apart by "
                             "merge_contrast, a share of the image's pixels: past it the "
                             "contrast is raised, the brightest kept apart first (the sprites "
                             "kept apart cost at most this × pixels × unmerged_px² fragments)"},
                     {.name = "flat_background",
                      .type = ParamType::Bool,
                      .defaultValue = true,
                      .doc = "true: where the background is one colour, its splats whose every "
                             "pixel reached sums that colour alone are not drawn, and those "
                             "pixels take it once, by 8-px tile (splat.flat_background_tiles); "
                             "false: every splat drawn"},
                     {.name = "behind_reach",
                      .type = ParamType::Enum,
                      .defaultValue = "receiver",
                      .choices = {"receiver", "sprite"},
                      .doc = "receiver: a splat behind the focus plane does not reach a pixel "
                             "whose own nearer surface hides it (the ray from the pixel through "
                             "the lens point that sees the splat meets that surface: "
                             "docs/behind_reach.md); sprite: its whole sprite reaches every pixel "
                             "(the thesis)"},
                     {.name = "part_shapes",
                      .type = ParamType::Bool,
                      .defaultValue = false,
                      .doc = "true: inputs `part_index` and `parts` (forward's): a splat of "
                             "part of a parted pixel (ppll_sort's edge_parts) is drawn where that "
                             "part lies in the pixel, over the box it fills, not from the pixel's "
                             "centre over the whole pixel (the exact sprites of level 0)"},
                     {.name = "sharp_spread",
                      .type = ParamType::Bool,
                      .defaultValue = false,
                      .doc = "true (with part_shapes): the sharper part of a parted pixel, "
                             "resolved in place (ppll_sort's sharp_coc_px), spreads over the "
                             "neighbours by its own CoC (up to 1 px), the PSF integrated over the "
                             "box it fills and theirs; a pixel not parted, or false: it stays in "
                             "its pixel"}},
          .create = [](const ParamValues& p) { return std::make_unique<SplatPass>(p); }};
}

}  // namespace
DOFGRAPH_REGISTER_PASS(makeSplatPassType);
}  // namespace dof
