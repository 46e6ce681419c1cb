// splat: every splat as a sprite of its CoC, weighted so each sums to one, added into a float
// target that starts from the in-focus nodes resolved in place. With near_field "layer" the
// splats in front of the focus plane add into a target of their own: its weight is the near
// field's coverage, and normalize composites it over the rest (a blurred foreground spreads
// over what is behind it instead of being averaged away by it).
#include "graph/registry.h"
#include "shared/splat_list.h"

namespace dof {
namespace {

class SplatPass : public Pass {
 public:
  explicit SplatPass(const ParamValues& p)
      : format_(parseFormat(p.getString("format"))),
        autoThreshold_(p.getFloat("auto_threshold_px")),
        nearLayer_(p.getString("near_field") == "layer") {}

  std::vector<SlotDecl> slots() const override {
    return {SlotDecl::bufferIn("splats", "splat list, from ppll_sort or image_splats"),
            SlotDecl::textureIn("sharp", Format::RGBA32F, "in-focus nodes, from the same pass"),
            SlotDecl::textureIn("psf_sat", Format::RGBA32F, "PSF summed-area table, from psf"),
            accumSlot("accum", "Σ colour × weight, Σ weight, behind and in the focus plane"),
            accumSlot("near_accum", nearLayer_
                                        ? "Σ colour × weight, Σ weight in front of the focus plane"
                                        : "zero: near_field mixed keeps every splat in accum")};
  }

  void execute(PassContext& ctx) override {
    const glm::ivec2 size = ctx.outputSize();
    if (format_ == Format::Any) {
      // Half floats hold a sprite's weight Kn/CoC² well while the CoC is small; past the
      // threshold the sums need 32 bits (docs/splat_precision.md measures where).
      const float largest = readSplatStats(ctx.resource("splats").buffer.id()).maxCoc;
      const Format chosen = largest > autoThreshold_ ? Format::RGBA32F : Format::RGBA16F;
      ctx.setTextureFormat("accum", chosen);
      ctx.setTextureFormat("near_accum", chosen);
      ctx.report("format_bits", chosen == Format::RGBA32F ? 32 : 16);
    }
    {
      const RenderTarget sharp({ctx.resource("accum").id()}, 0, size.x, size.y);
      const GLuint copy = ctx.program({"include/fullscreen.vert", "splat/start_from_sharp.frag"});
      glUseProgram(copy);
      glBindTextureUnit(0, ctx.resource("sharp").id());
      drawFullscreenTriangle();
    }
    const float zero[4] = {0, 0, 0, 0};
    glClearTexImage(ctx.resource("near_accum").id(), 0, GL_RGBA, GL_FLOAT, zero);
    // One draw a layer, each into its own target: a fragment writes one texture, and a splat
    // of the other layer is dropped in the vertex shader before it makes any.
    if (nearLayer_) drawSplats(ctx, "near_accum", "#define LAYER_NEAR");
    drawSplats(ctx, "accum", nearLayer_ ? "#define LAYER_FAR" : "");
  }

 private:
  // Adds the splats `layer` selects (every one where it is empty) into the target `slot`.
  static void drawSplats(PassContext& ctx, const char* slot, const std::string& layer) {
    const glm::ivec2 size = ctx.outputSize();
    const RenderTarget target({ctx.resource(slot).id()}, 0, size.x, size.y);
    const GLuint program = ctx.program({"splat/sprite.vert", "splat/sprite.frag"}, layer);
    glProgramUniform2f(program, glGetUniformLocation(program, "u_viewport"), float(size.x),
                       float(size.y));
    const GLuint splats = ctx.resource("splats").buffer.id();
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, splats);
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, splats);
    glBindTextureUnit(0, ctx.resource("psf_sat").id());
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glBlendEquation(GL_FUNC_ADD);
    glUseProgram(program);
    GLuint vao = 0;
    glCreateVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glDrawArraysIndirect(GL_TRIANGLES, nullptr);
    glBindVertexArray(0);
    glDeleteVertexArrays(1, &vao);
    glDisable(GL_BLEND);
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, 0);
  }

  SlotDecl accumSlot(const char* name, const char* doc) const {
    return format_ == Format::Any ? SlotDecl::textureOutChosenAtRun(
                                        name, std::string(doc) + "; format by the largest CoC")
                                  : SlotDecl::textureOut(name, format_, doc);
  }

  Format format_;  // Any: chosen from the largest CoC
  double autoThreshold_;
  bool nearLayer_;
};

PassType makeSplatPassType() {
  return {.name = "splat",
          .doc = "point splatting: a PSF sprite of each splat's CoC, additively blended",
          .params = {{.name = "format",
                      .type = ParamType::Enum,
                      .defaultValue = "rgba32f",
                      .choices = {"rgba32f", "rgba16f", "auto"},
                      .doc = "accumulation target (the thesis: 16-bit, with 32-bit alpha for CoC "
                             "near 128); auto: "
                             "rgba16f unless the largest CoC passes auto_threshold_px"},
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
                             "for all, normalized together (the thesis)"}},
          .create = [](const ParamValues& p) { return std::make_unique<SplatPass>(p); }};
}

}  // namespace
DOFGRAPH_REGISTER_PASS(makeSplatPassType);
}  // namespace dof
