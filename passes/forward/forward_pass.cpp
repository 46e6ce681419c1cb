// forward: the pinhole render of the scene, shaded (glTF PBR: lights and environment, emissive;
// translucent surfaces far to near over the opaque ones),
// multisampled and supersampled where asked, resolved to one sample a pixel; with part_coc_px
// each pixel's samples parted by their CoC as well (a record a parted pixel: the near part's
// colour × coverage, coverage, each part's CoC and shape: shaders/forward/resolve_parts.comp).
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "forward/aa_boxes.h"
#include "forward/edge_refine.h"
#include "forward/forward_params.h"
#include "forward/pixel_box.h"
#include "graph/registry.h"
#include "lens/lens_uniforms.h"
#include "shared/pinhole_render.h"
#include "shared/pixel_parts.h"
#include "shared/visible_coc.h"

namespace dof {
namespace {

// The edge pixels drawn again finer, for ForwardPass::resolveParts: their samples' supersample,
// and whether their parts are resolved too (or their colour alone).
struct FineResolve {
  int supersample = 0;  // 0: not the edge pixels, every pixel of the box
  bool parts = true;
  glm::ivec2 edgesLo{0, 0};  // the pixel the tile's edge mask starts at
};

class ForwardPass : public Pass {
 public:
  explicit ForwardPass(const ParamValues& params)
      : samples_(params.getInt("samples")),
        supersample_(params.getInt("supersample")),
        partCocPx_(static_cast<float>(params.getFloat("part_coc_px"))),
        aaCocPx_(static_cast<float>(params.getFloat("aa_coc_px"))),
        msCocPx_(static_cast<float>(params.getFloat("ms_coc_px"))),
        tilePx_(params.getInt("tile_px")),
        outsideAaDrawn_(params.getString("outside_aa") == "one_sample"),
        edgeSupersample_(params.getInt("edge_supersample")),
        edgeContrast_(float(params.getFloat("edge_contrast"))),
        edgeCocPx_(float(params.getFloat("edge_coc_px"))) {
    // Without multisamples there is no multisampled box to find edge pixels in: nothing is
    // drawn again (the pinhole graph at one sample a pixel, or supersampled alone).
    if (edgeSupersample_ <= 1 || samples_ == 1) {
      edgeSupersample_ = 1;
      return;
    }
    const int ratio = edgeSupersample_ / supersample_;
    if (supersample_ != 2 || ratio * supersample_ != edgeSupersample_ || ratio < 2 || ratio > 4)
      throw InputError("field 'edge_supersample': " + std::to_string(edgeSupersample_) +
                       " must be 4, 6 or 8, with supersample 2 (the edge pixels are found in "
                       "both renders and drawn again into the multisampled targets), or 1; "
                       "supersample is " +
                       std::to_string(supersample_));
  }

  std::vector<SlotDecl> slots() const override {
    std::vector<SlotDecl> slots = {
        SlotDecl::textureOut("color", Format::RGBA16F, "linear HDR radiance of the pinhole render"),
        SlotDecl::textureOut("depth", Format::Depth32F, "reversed-Z depth buffer")};
    if (aaCocPx_ > 0)
      slots.push_back(SlotDecl::textureIn(
          "linear_depth", Format::R32F,
          "planar depth (the depth pass): where its CoC is under aa_coc_px, anti-aliased"));
    if (partCocPx_ > 0) {
      slots.push_back(SlotDecl::textureOut(
          "part_index", Format::R32UI,
          "where a pixel's samples' CoCs span part_coc_px or more: one more than its record in "
          "`parts`; kSampledWhole (2^31) where sampled and not parted, zero where not sampled"));
      slots.push_back(SlotDecl::bufferOut(
          "parts", BufferSize::dynamic(kPixelPartsEstimatePerPixel),
          "a record a parted pixel (a count, then 32 B each): the samples nearer than the span's "
          "middle, their colour × the share of the pixel they cover and that share; the mean "
          "signed CoC of the near part and of the far part; where each's light lies in the pixel "
          "(its samples' luminance-weighted mean position from the centre, the sides of the box "
          "of that variance)"));
    }
    // The render before its resolve, a tile of it at a time: memory bounded by the tile, not
    // the frame; created on the first frame that draws into it.
    const TextureSize big = TextureSize::ofOutput(supersample_).tileOf(tilePx_);
    if (samples_ > 1) {
      slots.push_back(SlotDecl::multisampledInternal("ms_color", Format::RGBA16F, samples_,
                                                     "the multisampled render's colour", big));
      slots.push_back(
          SlotDecl::multisampledInternal("ms_depth", Format::Depth32F, samples_, "its depth", big));
    }
    if (supersample_ > 1) {
      slots.push_back(
          SlotDecl::textureInternal("ss_color", Format::RGBA16F,
                                    "the supersampled render's colour (one sample a texel)", big));
      slots.push_back(SlotDecl::textureInternal("ss_depth", Format::Depth32F, "its depth", big));
    }
    if (edgeSupersample_ > 1) addEdgeRefineSlots(slots, tilePx_);
    if (aaCocPx_ > 0)
      slots.push_back(SlotDecl::bufferInternal(
          "aa_box", BufferSize::fixed(kAaBoxBytes),
          "the boxes of the pixels under aa_coc_px and ms_coc_px (aa_region.comp), read back"));
    return slots;
  }

  void execute(PassContext& ctx) override {
    render(ctx);
    // The list as long as the pixels parted, where the tiles grew it as they went.
    if (partCocPx_ > 0) fitPartsList(ctx, partsListed_);
  }

 private:
  void render(PassContext& ctx) {
    const glm::ivec2 out = ctx.outputSize();
    // What the view can see, projected once for the parts and the anti-aliasing box.
    const VisibleCoc seen = partCocPx_ > 0 || aaCocPx_ > 0 ? visibleCocOf(ctx) : VisibleCoc{};
    // No pixel is parted where one sample a pixel is all there is, or where no CoC the view can
    // see reaches part_coc_px: both parts of any pixel would be under it, as sharp as each other
    // (with ppll_sort's sharp_coc_px no larger, both resolve in place, as the whole pixel does).
    const bool multisample = samples_ > 1 || supersample_ > 1;
    const bool parts = partCocPx_ > 0;
    const bool partsResolved = parts && multisample && seen.largest >= partCocPx_;
    if (parts) clearParts(ctx, partsResolved);
    auto renderOneSample = [&] {
      renderPinhole(ctx, viewUniformsFor(ctx.camera(), out), ctx.resource("color").id(),
                    ctx.resource("depth").id(), out);
    };
    // Every pixel drawn is opaque (shade.frag's alpha is one, a translucent surface's too).
    if (!multisample) {
      renderOneSample();
      ctx.resource("color").uniformAlpha = 1.0f;
      return;
    }
    // Anti-aliased over the box of the pixels that keep their own sharpness (aa_coc_px), one
    // sample a pixel elsewhere or nothing (outside_aa): a blurred pixel's aliasing is blurred
    // away with it.
    const PixelBox whole{{0, 0}, out};
    const AaBoxes boxes =
        aaCocPx_ > 0 ? findAaBoxes(ctx, seen, aaCocPx_, msCocPx_) : AaBoxes{whole, whole};
    const PixelBox region = boxes.aa;
    ctx.report("aa_pixels", double(region.area()));
    const bool partial = !region.covers(out);
    if (partial) {
      if (outsideAaDrawn_)
        renderOneSample();
      else
        clearOutputs(ctx);
    }
    if (!partial || outsideAaDrawn_) ctx.resource("color").uniformAlpha = 1.0f;
    if (region.area() == 0) return;
    const glm::ivec2 big = out * supersample_;
    prepare(ctx);
    // Multisampled, then resolved to one sample a (supersampled) pixel; supersampled, then
    // halved: a linear blit to half size averages each 2×2 block, a box filter. With
    // ms_coc_px, multisampled only over the box of what is sharper still, supersampled alone
    // over the rest of the box (both into the supersampled targets, halved together), where
    // that spares the multisamples over at least half a box that is not the whole frame (the
    // second draw beside the multisampled one measured no faster otherwise: docs/benchmark.md).
    const bool ms = samples_ > 1, ss = supersample_ > 1;
    const bool splits = ms && ss && msCocPx_ > 0;
    const PixelBox msRegion =
        splits && partial && boxes.ms.area() <= 0.5 * region.area() ? boxes.ms : region;
    if (splits) ctx.report("ms_pixels", msRegion.area());
    int tiles = 0;
    edgePixels_ = 0;
    const glm::ivec2 tileSize(tileSide(out.x, tilePx_), tileSide(out.y, tilePx_));
    for (const PixelBox& tile : region.tiles(tileSize)) {
      renderTile(ctx, tile, region.intersect(tile), msRegion.intersect(tile), big, partsResolved);
      ++tiles;
    }
    ctx.report("aa_tiles", tiles);
    if (edgeSupersample_ > 1) ctx.report("edge_pixels", double(edgePixels_));
  }

  // The anti-aliased render of `region` and the multisampled one of `msRegion` within `tile`
  // (output pixels), drawn into the tile-sized targets and resolved into the outputs, and the
  // parts of their pixels where `parts`.
  void renderTile(PassContext& ctx, PixelBox tile, PixelBox region, PixelBox msRegion,
                  glm::ivec2 big, bool parts) {
    if (region.area() == 0) return;
    const bool ms = samples_ > 1, ss = supersample_ > 1;
    const glm::ivec2 origin = tile.lo * supersample_;  // where the targets start, big texels
    if (msRegion.area() < region.area()) draw(ctx, region, big, origin, false);
    if (msRegion.area() > 0) draw(ctx, msRegion, big, origin, ms);
    if (ss)
      blit(ctx.resource("ss_color"), ctx.resource("ss_depth"), ctx.resource("color"),
           ctx.resource("depth"), region.scaled(supersample_).shifted(-origin), region);
    // From the samples before their resolve: the supersampled ones over the box the
    // multisampled ones leave, the multisampled ones over theirs.
    if (parts && ss && msRegion.area() < region.area())
      resolveParts(ctx, region, origin, ctx.resource("ss_color").id(),
                   ctx.resource("ss_depth").id(), false);
    if (parts && ms && msRegion.area() > 0)
      resolveParts(ctx, msRegion, origin, ctx.resource("ms_color").id(),
                   ctx.resource("ms_depth").id(), true);
    if (edgeSupersample_ > 1 && ms && msRegion.area() > 0) {
      // Without a depth (no aa_coc_px), every edge is sharp.
      const EdgeRefineSettings edges{supersample_, edgeSupersample_, edgeContrast_, edgeCocPx_,
                                     aaCocPx_ > 0};
      edgePixels_ += refineEdges(
          ctx, edges, tile, region, msRegion, [&](PixelBox box, glm::ivec2 at, glm::ivec2 lo) {
            resolveParts(ctx, box, at, ctx.resource("ms_color").id(), ctx.resource("ms_depth").id(),
                         true, {edgeSupersample_, parts, lo});
          });
    }
  }

  // outside_aa "none": what the box leaves is not drawn, colour, alpha and depth zero (the far
  // plane), so a reader can tell it from a drawn pixel (whose alpha is one).
  static void clearOutputs(PassContext& ctx) {
    const float zero[4] = {0, 0, 0, 0};
    glClearTexImage(ctx.resource("color").id(), 0, GL_RGBA, GL_FLOAT, zero);
    glClearTexImage(ctx.resource("depth").id(), 0, GL_DEPTH_COMPONENT, GL_FLOAT, zero);
  }

  // An empty list, and where this frame parts pixels (`resolving`) the index zero: no pixel
  // sampled until resolveParts marks it, whole or parted. A frame that parts none leaves the
  // index as it was: its readers see the empty list, unmarked, and take no index past its
  // count (include/pixel_parts.glsl's pixelPartsAt, sampledWhole).
  void clearParts(PassContext& ctx, bool resolving) {
    const uint32_t zero[4] = {0, 0, 0, 0};
    if (resolving)
      glClearTexImage(ctx.resource("part_index").id(), 0, GL_RED_INTEGER, GL_UNSIGNED_INT, zero);
    partsListed_ = 0;
    if (ctx.resource("parts").bytes < kPixelPartsHeaderBytes)
      ctx.resizeBuffer("parts", kPixelPartsHeaderBytes);
    const uint32_t header[4] = {0, resolving ? 1u : 0u, 0, 0};
    glNamedBufferSubData(ctx.resource("parts").buffer.id(), 0, sizeof(header), header);
  }

  // The parts list resized to `records` records, keeping the first partsListed_ (a GL buffer
  // keeps nothing when it is made again: they are copied out and back).
  void fitPartsList(PassContext& ctx, size_t records) const {
    const size_t bytes = kPixelPartsHeaderBytes + records * kPixelPartsRecordBytes;
    const size_t kept = kPixelPartsHeaderBytes + partsListed_ * kPixelPartsRecordBytes;
    if (ctx.resource("parts").bytes == bytes) return;
    const GlBuffer copy = createBuffer(kept);
    glCopyNamedBufferSubData(ctx.resource("parts").buffer.id(), copy.id(), 0, 0, GLsizeiptr(kept));
    ctx.resizeBuffer("parts", bytes);
    glCopyNamedBufferSubData(copy.id(), ctx.resource("parts").buffer.id(), 0, 0, GLsizeiptr(kept));
  }

  // The parts of the pixels of `box` (records and their index), from the samples of the render
  // before its resolve: `color` and `depth` a tile of the supersampled image from `origin`,
  // multisampled where `multisampled`. The list first grows to hold every pixel of the box.
  // With `fine`, the edge pixels' alone, from their finer samples, and their colour as well.
  void resolveParts(PassContext& ctx, PixelBox box, glm::ivec2 origin, GLuint color, GLuint depth,
                    bool multisampled, FineResolve fine = {}) {
    if (fine.parts) {
      const size_t room =
          (ctx.resource("parts").bytes - kPixelPartsHeaderBytes) / kPixelPartsRecordBytes;
      const size_t wanted = partsListed_ + size_t(box.area());
      if (wanted > room) fitPartsList(ctx, std::max(wanted, 2 * room));
    }
    const bool refined = fine.supersample > 0;
    // A whole pixel's light placed from the supersampled texels the multisamples were resolved
    // into, not from its 16 samples (on builtin:cubes at f/1 most pixels are whole and blurred).
    const bool resolvedLight = multisampled && !refined && supersample_ > 1;
    const GLuint program = ctx.program({"forward/resolve_parts.comp"},
                                       std::string(multisampled ? "#define MULTISAMPLED\n" : "") +
                                           (refined ? "#define FINE\n" : "") +
                                           (fine.parts ? "" : "#define NO_PARTS\n") +
                                           (resolvedLight ? "#define RESOLVED_LIGHT\n" : ""));
    if (resolvedLight) glBindTextureUnit(3, ctx.resource("ss_color").id());
    setLensUniforms(program, ctx.lens(), 1e30);
    glProgramUniform4i(program, uniformLocation(program, "u_box"), box.lo.x, box.lo.y, box.hi.x,
                       box.hi.y);
    glProgramUniform1i(program, uniformLocation(program, "u_samples"), multisampled ? samples_ : 1);
    glProgramUniform1i(program, uniformLocation(program, "u_supersample"),
                       refined ? fine.supersample : supersample_);
    glProgramUniform2i(program, uniformLocation(program, "u_sampleOrigin"), origin.x, origin.y);
    if (refined) {
      glBindImageTexture(1, ctx.resource("color").id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
      glBindTextureUnit(2, ctx.resource("edges").id());
      glProgramUniform2i(program, uniformLocation(program, "u_edgesLo"), fine.edgesLo.x,
                         fine.edgesLo.y);
    }
    const glm::vec2 windowToDepth(windowDepthTerms(ctx.camera()));
    glProgramUniform2f(program, uniformLocation(program, "u_windowToDepth"), windowToDepth.x,
                       windowToDepth.y);
    glProgramUniform1f(program, uniformLocation(program, "u_partCocPx"), partCocPx_);
    const GLfloat centre[2] = {0.5f, 0.5f};
    glProgramUniform2fv(program, uniformLocation(program, "u_samplePositions"),
                        multisampled ? samples_ : 1,
                        multisampled ? samplePositions_.data() : centre);
    glBindTextureUnit(0, color);
    glBindTextureUnit(1, depth);
    const GLuint list = fine.parts ? ctx.resource("parts").buffer.id() : 0;
    if (fine.parts) {
      glBindImageTexture(0, ctx.resource("part_index").id(), 0, GL_FALSE, 0,
                         refined ? GL_READ_WRITE : GL_WRITE_ONLY, GL_R32UI);
      glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, list);
    }
    glUseProgram(program);
    glDispatchCompute((box.size().x + 7) / 8, (box.size().y + 7) / 8, 1);
    glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT |
                    GL_BUFFER_UPDATE_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
    if (!fine.parts) return;
    uint32_t listed = 0;
    glGetNamedBufferSubData(list, 0, 4, &listed);
    partsListed_ = listed;
  }

  // The render over `box` (output pixels, scissored to it) at `big`'s size, multisampled and
  // resolved where `multisampled`, into the supersampled tile from `origin` where there is one,
  // else the outputs.
  void draw(PassContext& ctx, PixelBox box, glm::ivec2 big, glm::ivec2 origin, bool multisampled) {
    const bool ss = supersample_ > 1;
    const PixelBox bigBox = box.scaled(supersample_);
    // The tile-sized targets start at `origin`; the outputs are the whole image.
    const bool tiled = multisampled || ss;
    const Resource& color = ctx.resource(multisampled ? "ms_color" : ss ? "ss_color" : "color");
    const Resource& depth = ctx.resource(multisampled ? "ms_depth" : ss ? "ss_depth" : "depth");
    const glm::ivec2 at = tiled ? origin : glm::ivec2(0);
    const PixelBox local = bigBox.shifted(-at);
    glEnable(GL_SCISSOR_TEST);  // the clears too
    glScissor(local.lo.x, local.lo.y, local.size().x, local.size().y);
    renderPinhole(ctx, viewUniformsFor(ctx.camera(), big), color.id(), depth.id(), big,
                  {at, {color.width, color.height}});
    glDisable(GL_SCISSOR_TEST);
    if (!multisampled) return;
    if (ss)
      blit(color, depth, ctx.resource("ss_color"), ctx.resource("ss_depth"), local, local);
    else
      blit(color, depth, ctx.resource("color"), ctx.resource("depth"), local, bigBox);
  }

  // Colour filtered linearly, depth taken from one sample (depth does not blend): the box
  // `fromBox` of `from` to `toBox` of `to`.
  static void blit(const Resource& fromColor, const Resource& fromDepth, const Resource& toColor,
                   const Resource& toDepth, PixelBox fromBox, PixelBox toBox) {
    const RenderTarget source({fromColor.id()}, fromDepth.id(), fromColor.width, fromColor.height);
    const RenderTarget target({toColor.id()}, toDepth.id(), toColor.width, toColor.height);
    auto copy = [&](GLbitfield what, GLenum filter) {
      glBlitNamedFramebuffer(source.id(), target.id(), fromBox.lo.x, fromBox.lo.y, fromBox.hi.x,
                             fromBox.hi.y, toBox.lo.x, toBox.lo.y, toBox.hi.x, toBox.hi.y, what,
                             filter);
    };
    copy(GL_COLOR_BUFFER_BIT, GL_LINEAR);
    copy(GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  }

  // Where this GL places the multisamples in a texel (those of the framebuffer bound), once;
  // and the multisample count checked against what it allows.
  void prepare(PassContext& ctx) {
    if (samples_ <= 1 || samplesPlaced_) return;
    GLint most = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &most);
    if (samples_ > most)
      throw InputError("field 'samples': " + std::to_string(samples_) +
                       " samples a pixel, but this GL allows at most " + std::to_string(most));
    const Resource& color = ctx.resource("ms_color");
    const RenderTarget target({color.id()}, ctx.resource("ms_depth").id(), color.width,
                              color.height);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target.id());
    for (int s = 0; s < samples_; ++s)
      glGetMultisamplefv(GL_SAMPLE_POSITION, GLuint(s), &samplePositions_[2 * size_t(s)]);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    samplesPlaced_ = true;
  }

  int samples_;
  int supersample_;
  float partCocPx_;
  size_t partsListed_ = 0;  // records in the parts list so far this frame
  float aaCocPx_;
  float msCocPx_;
  int tilePx_;
  bool outsideAaDrawn_;  // outside_aa "one_sample"
  int edgeSupersample_;  // 1: no edge pixel drawn again
  float edgeContrast_;
  float edgeCocPx_;
  double edgePixels_ = 0;  // drawn again this frame
  bool samplesPlaced_ = false;
  std::array<GLfloat, 32> samplePositions_{};  // the multisamples' in a texel, x and y each
};

PassType makeForwardPassType() {
  return {.name = "forward",
          .doc =
              "pinhole render of the scene: glTF PBR with its lights and the environment (or a "
              "uniform sky of the background's `ambient`), emissive, translucent surfaces "
              "composited far to near",
          .params = forwardParams(),
          .create = [](const ParamValues& p) { return std::make_unique<ForwardPass>(p); }};
}

}  // namespace
DOFGRAPH_REGISTER_PASS(makeForwardPassType);
}  // namespace dof
