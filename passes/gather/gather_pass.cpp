// gather: depth of field by gathering, as engines ship it (the introduction's gather with a
// near/far split; Jimenez 2014, Filament, Unreal). The sharp image is split by CoC into a far
// field, a focus field and a near field, each of the blurred two with its own coverage; the far
// field is gathered on taps that count as far as their own CoC reaches (no sharp object bleeds
// into a blurred background), the near field on the tile-dilated reach of the foreground (it
// spreads past its silhouette). field_composite puts the three back together. Taps follow the
// aperture's shape, their count is fixed and they read the mip level as coarse as the rings are
// apart, so the cost does not grow with the blur; the fields can be half resolution.
#include <algorithm>
#include <cmath>

#include "gather/gather_taps.h"
#include "graph/registry.h"

namespace dof {
namespace {

constexpr int kTilePx = 16;  // shaders/gather/tile_max.comp's workgroup

int uniform(GLuint program, const char* name) {
  return glGetUniformLocation(program, name);
}

// The pass' own textures: the fields with their mip levels, and the per-tile CoC.
struct GatherScratch {
  glm::ivec2 field{0};
  GlTexture far, near, focus, radius;  // mipmapped, field resolution
  GlTexture tiles, nearReach;          // one texel a tile
  size_t bytes = 0;

  void prepare(glm::ivec2 fieldSize, glm::ivec2 tileCount) {
    if (fieldSize == field && tiles.id()) return;
    field = fieldSize;
    const int levels = 1 + int(std::floor(std::log2(double(std::max(field.x, field.y)))));
    far = createTexture2D(GL_RGBA16F, field.x, field.y, levels);
    near = createTexture2D(GL_RGBA16F, field.x, field.y, levels);
    focus = createTexture2D(GL_RGBA16F, field.x, field.y, levels);
    radius = createTexture2D(GL_RG16F, field.x, field.y, levels);
    tiles = createTexture2D(GL_RG32F, tileCount.x, tileCount.y);
    nearReach = createTexture2D(GL_R32F, tileCount.x, tileCount.y);
    glTextureParameteri(nearReach.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(nearReach.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    const size_t texels = size_t(field.x) * field.y;
    bytes = texels * (8 + 8 + 8 + 4) * 4 / 3 + size_t(tileCount.x) * tileCount.y * 12;
  }
};

class GatherPass : public Pass {
 public:
  explicit GatherPass(const ParamValues& p)
      : block_(p.getString("resolution") == "half" ? 2 : 1), rings_(p.getInt("rings")) {}

  std::vector<SlotDecl> slots() const override {
    const TextureSize field = TextureSize::ofOutput(1.0 / block_);
    return {SlotDecl::textureIn("color", Format::Any, "the sharp image (a pinhole render)"),
            SlotDecl::textureIn("coc", Format::R32F, "signed CoC, from coc"),
            SlotDecl::textureOut("far", Format::RGBA16F,
                                 "the far field gathered: colour, the share of it found", field),
            SlotDecl::textureOut("near", Format::RGBA16F,
                                 "the near field gathered: premultiplied colour, coverage", field),
            SlotDecl::textureOut("hidden", Format::RGBA16F,
                                 "behind near texels, guessed from the nearest others: colour, "
                                 "1 where found",
                                 field)};
  }

  void execute(PassContext& ctx) override {
    const glm::ivec2 size = ctx.outputSize();
    const glm::ivec2 field(ctx.resource("far").width, ctx.resource("far").height);
    const glm::ivec2 tileCount = (size + kTilePx - 1) / kTilePx;
    scratch_.prepare(field, tileCount);
    ctx.report(kScratchBytesReport, double(scratch_.bytes));
    uploadTaps(ctx);
    ctx.report("taps", tapCount_);
    splitFields(ctx);
    const float largestNear = classifyTiles(ctx, tileCount);
    dilateNear(ctx, tileCount, largestNear);
    gatherFields(ctx);
  }

 private:
  void uploadTaps(const PassContext& ctx) {
    const Camera& camera = ctx.camera();
    if (taps_.id() && tapBlades_ == camera.apertureBlades &&
        tapRotation_ == camera.apertureRotationDeg)
      return;
    tapBlades_ = camera.apertureBlades;
    tapRotation_ = camera.apertureRotationDeg;
    std::vector<glm::vec4> packed;
    for (const GatherTap& t : gatherTaps(rings_, tapBlades_, tapRotation_))
      packed.emplace_back(t.offset, t.gauge, 0.0f);
    tapCount_ = int(packed.size());
    taps_ = createBuffer(packed.size() * sizeof(glm::vec4), packed.data());
  }

  void splitFields(PassContext& ctx) {
    {
      const RenderTarget target(
          {scratch_.far.id(), scratch_.near.id(), scratch_.focus.id(), scratch_.radius.id()}, 0,
          scratch_.field.x, scratch_.field.y);
      const GLuint program = ctx.program({"include/fullscreen.vert", "gather/split_fields.frag"});
      glProgramUniform1i(program, uniform(program, "u_block"), block_);
      glUseProgram(program);
      glBindTextureUnit(0, ctx.resource("color").id());
      glBindTextureUnit(1, ctx.resource("coc").id());
      drawFullscreenTriangle();
    }
    glGenerateTextureMipmap(scratch_.far.id());
    glGenerateTextureMipmap(scratch_.near.id());
    glGenerateTextureMipmap(scratch_.focus.id());
    glGenerateTextureMipmap(scratch_.radius.id());
  }

  // Each tile's largest far and near radius; says how many tiles have a blur, and returns the
  // largest near radius (how far the dilation must look).
  float classifyTiles(PassContext& ctx, glm::ivec2 tileCount) {
    const GLuint program = ctx.program({"gather/tile_max.comp"});
    glUseProgram(program);
    glBindTextureUnit(0, ctx.resource("coc").id());
    glBindImageTexture(0, scratch_.tiles.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RG32F);
    glDispatchCompute(GLuint(tileCount.x), GLuint(tileCount.y), 1);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
    std::vector<glm::vec2> tiles(size_t(tileCount.x) * tileCount.y);
    glGetTextureImage(scratch_.tiles.id(), 0, GL_RG, GL_FLOAT, GLsizei(tiles.size() * 8),
                      tiles.data());
    // A radius under half a field texel is the focus field (shaders/gather/fields.glsl).
    const float blurred = 0.25f * float(block_);
    int far = 0, near = 0;
    float largestNear = 0.0f;
    for (const glm::vec2& t : tiles) {
      far += t.x >= blurred ? 1 : 0;
      near += t.y >= blurred ? 1 : 0;
      largestNear = std::max(largestNear, t.y);
    }
    ctx.report("tiles", double(tiles.size()));
    ctx.report("tiles_far_blurred", far);
    ctx.report("tiles_near_blurred", near);
    return largestNear;
  }

  void dilateNear(PassContext& ctx, glm::ivec2 tileCount, float largestNear) {
    const GLuint program = ctx.program({"gather/dilate_near.comp"});
    glProgramUniform1i(program, uniform(program, "u_tilePx"), kTilePx);
    glProgramUniform1i(program, uniform(program, "u_range"),
                       int(std::ceil(largestNear / kTilePx)) + 1);
    glUseProgram(program);
    glBindTextureUnit(0, scratch_.tiles.id());
    glBindImageTexture(0, scratch_.nearReach.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
    glDispatchCompute(GLuint((tileCount.x + 7) / 8), GLuint((tileCount.y + 7) / 8), 1);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
  }

  void gatherFields(PassContext& ctx) {
    const RenderTarget target(
        {ctx.resource("far").id(), ctx.resource("near").id(), ctx.resource("hidden").id()}, 0,
        scratch_.field.x, scratch_.field.y);
    const GLuint program = ctx.program({"include/fullscreen.vert", "gather/gather_fields.frag"});
    glProgramUniform1i(program, uniform(program, "u_tapCount"), tapCount_);
    glProgramUniform1f(program, uniform(program, "u_ringSpacing"), ringSpacing(rings_));
    glProgramUniform1i(program, uniform(program, "u_block"), block_);
    glProgramUniform1i(program, uniform(program, "u_tilePx"), kTilePx);
    glUseProgram(program);
    glBindTextureUnit(0, scratch_.far.id());
    glBindTextureUnit(1, scratch_.near.id());
    glBindTextureUnit(2, scratch_.focus.id());
    glBindTextureUnit(3, scratch_.radius.id());
    glBindTextureUnit(4, scratch_.nearReach.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, taps_.id());
    drawFullscreenTriangle();
  }

  int block_;
  int rings_;
  GatherScratch scratch_;
  GlBuffer taps_;
  int tapCount_ = 0;
  int tapBlades_ = -1;
  double tapRotation_ = 0.0;
};

PassType makeGatherPassType() {
  return {.name = "gather",
          .doc =
              "far and near fields gathered on aperture-shaped taps (mip levels: a cost "
              "independent of the CoC); field_composite puts them over the sharp image",
          .params = {{.name = "resolution",
                      .type = ParamType::Enum,
                      .defaultValue = "full",
                      .choices = {"full", "half"},
                      .doc = "the fields' resolution: full, or half each way (a quarter of "
                             "the taps' cost)"},
                     {.name = "rings",
                      .type = ParamType::Int,
                      .defaultValue = 3,
                      .min = 1.0,
                      .max = 8.0,
                      .doc = "rings of taps: 1 + 4·rings·(rings + 1) taps (3: 49, 4: 81)"}},
          .create = [](const ParamValues& p) { return std::make_unique<GatherPass>(p); }};
}

}  // namespace
DOFGRAPH_REGISTER_PASS(makeGatherPassType);
}  // namespace dof
