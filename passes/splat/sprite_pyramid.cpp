#include "splat/sprite_pyramid.h"

#include <algorithm>
#include <cmath>

#include "shared/splat_list.h"
#include "splat/pyramid_layout.h"
#include "splat/sprite_draw.h"

namespace dof {
namespace {

using namespace pyramid;

constexpr int kMaxLevels = 16;                        // shaders/splat/pyramid.glsl
constexpr int kKindBehind = 0, kKindHiddenFront = 1;  // shaders/splat/pyramid.glsl
constexpr int kKindNear = 2;
// Rows of sums: the far atlas' two (far, behind the focus plane) and the near atlas' one.
constexpr int kRowFar = 0, kRowBehind = 1, kRowNear = 2;
constexpr size_t kPsfSpreadBytes = 4;         // shaders/splat/psf_spread.comp
constexpr size_t kApartHistogramBytes = 132;  // 32 buckets and the first kept (coarse_source.glsl)
// For the memory estimate, a pixel of the frame: a cell of one kind at a time over levels of
// a quarter, a sixteenth... of the pixels (at most a third of a cell a pixel) and the coarse
// sources' list after them, a byte a splat for the contrast buckets (about one splat a pixel,
// and a margin) and a row of its sums atlases (5/12 of a texel a pixel: level 1's height,
// levels 1, 2... side by side).
constexpr size_t kCellsEstimatePerPixel = 14 + kCoarseListEstimatePerPixel;
constexpr size_t kApartBucketsEstimatePerPixel = 2;
size_t sumsEstimatePerPixel(Format format, int rows) {
  return bytesPerTexel(format) * size_t(rows) * 5 / 12;
}

// The atlas a row of sums lies in (the near row's is its own), and where in it.
const char* atlasOf(int row) {
  return row == kRowNear ? "pyramid_near_sums" : "pyramid_sums";
}
int rowInAtlas(int row) {
  return row == kRowNear ? 0 : row;
}

}  // namespace

std::vector<SlotDecl> SpritePyramid::slots() const {
  if (limit_ <= 0.0f) return {};
  std::vector<SlotDecl> slots = {
      SlotDecl::bufferInternal("pyramid_cells", BufferSize::dynamicEachRun(kCellsEstimatePerPixel),
                               "the merged sources of one kind at a time (behind, hidden front, "
                               "near): 10 floats a cell of each coarse level; then the coarse "
                               "sources' list, as long as they are many"),
      SlotDecl::textureInternal(
          "pyramid_sums", farSums_,
          "the coarse levels' far sums, an atlas: a row of far and (where apart) one behind the "
          "focus plane",
          TextureSize::atRun(sumsEstimatePerPixel(farSums_, 2))),
      SlotDecl::textureInternal("pyramid_near_sums", nearSums_,
                                "the coarse levels' near field sums, an atlas of one row",
                                TextureSize::atRun(sumsEstimatePerPixel(nearSums_, 1))),
      SlotDecl::bufferInternal("psf_spread", BufferSize::fixed(kPsfSpreadBytes),
                               "the PSF's variance, which merged sprites are narrowed by")};
  if (apart_.any()) {
    slots.push_back(SlotDecl::bufferInternal(
        "apart_buckets", BufferSize::dynamicEachRun(kApartBucketsEstimatePerPixel),
        "a byte a splat: how far past the contrast it lies against its block (0: not past), "
        "from the block stats that its kind's cells hold before they gather"));
    slots.push_back(SlotDecl::bufferInternal("apart_histogram",
                                             BufferSize::fixed(kApartHistogramBytes),
                                             "sources by contrast, for unmerged_budget"));
    slots.push_back(SlotDecl::bufferInternal("unmerged", BufferSize::dynamic(1),
                                             "the sources kept apart: a count, then indices"));
  }
  return slots;
}

int SpritePyramid::levelsFor(float largestCoc, glm::ivec2 image) const {
  if (limit_ <= 0.0f || largestCoc <= limit_) return 1;
  // The coarsest level is the first one texel wide or high: nothing coarser has room.
  const int coarsest = std::max(1, int(std::ceil(std::log2(double(std::min(image.x, image.y))))));
  const int wanted = int(std::ceil(std::log2(double(largestCoc) / limit_)));
  return std::min({wanted, coarsest, kMaxLevels - 1}) + 1;
}

void SpritePyramid::prepare(PassContext& ctx, int levels, bool splitBehind, bool nearLayer) {
  const glm::ivec2 image = ctx.outputSize();
  image_ = image;
  levels_ = levels;
  behindApart_ = splitBehind;
  nearLayer_ = nearLayer;
  levelX_.assign(kMaxLevels, 0);
  cellBase_.assign(kMaxLevels, 0);
  levelSize_.assign(kMaxLevels, image);
  int x = 0;
  int cells = 0;
  for (int level = 1; level < levels; ++level) {
    const int texel = 1 << level;
    levelSize_[level] = {(image.x + texel - 1) / texel, (image.y + texel - 1) / texel};
    levelX_[level] = x;
    x += levelSize_[level].x;
    cellBase_[level] = cells;
    cells += levelSize_[level].x * levelSize_[level].y;
  }
  cellsPerKind_ = cells;
  rowHeight_ = levels > 1 ? levelSize_[1].y : 0;
  // Sums only for the levels drawn on: the coarser ones merge sources, drawn finer.
  const int lastDrawn = drawnLevels() - 1;
  const int atlasWidth = levelX_[lastDrawn] + levelSize_[lastDrawn].x;
  farAtlas_ = {atlasWidth, farRows() * rowHeight_};
  nearAtlas_ = nearLayer_ ? glm::ivec2(atlasWidth, rowHeight_) : glm::ivec2(0);
  if (limit_ <= 0.0f) return;
  // One level needs none of it: a frame without wide CoCs holds nothing. The cells hold one
  // kind at a time, gathered and drawn before the next (a third of the memory of holding all).
  ctx.resizeBuffer("pyramid_cells", levels > 1 ? coarseListOffset() + kCoarseListHeaderBytes : 0);
  if (apart_.any()) {
    if (levels == 1) {
      ctx.resizeBuffer("apart_buckets", 0);
      ctx.resizeBuffer("unmerged", 0);
      unmergedCapacity_ = 0;
    }
  }
  // Sprites merged on level 1 and drawn a level finer go straight into the image.
  ctx.resizeTexture("pyramid_sums", lastDrawn > 0 ? farAtlas_ : glm::ivec2(0));
  ctx.resizeTexture("pyramid_near_sums", lastDrawn > 0 ? nearAtlas_ : glm::ivec2(0));
}

float SpritePyramid::widestTexels(int level, float largestCoc) const {
  const bool coarsest = level == levels_ - 1;
  const float widest = coarsest ? largestCoc : std::min(largestCoc, limit_ * float(1 << level));
  return widest / float(1 << std::max(level - detail_, 0));
}

void SpritePyramid::setLayout(GLuint program) const {
  glProgramUniform1f(program, uniformLocation(program, "u_spriteLimitPx"),
                     limit_ > 0 ? limit_ : 1e30f);
  glProgramUniform1i(program, uniformLocation(program, "u_pyramidLevels"), levels_);
  glProgramUniform1iv(program, uniformLocation(program, "u_levelX"), kMaxLevels, levelX_.data());
  glProgramUniform2iv(program, uniformLocation(program, "u_levelSize"), kMaxLevels,
                      &levelSize_[0].x);
  glProgramUniform1i(program, uniformLocation(program, "u_rowHeight"), rowHeight_);
  glProgramUniform1iv(program, uniformLocation(program, "u_cellBase"), kMaxLevels,
                      cellBase_.data());
  glProgramUniform1i(program, uniformLocation(program, "u_detail"), detail_);
  glProgramUniform1f(program, uniformLocation(program, "u_unmergedPx"), apart_.unmergedPx);
}

void SpritePyramid::splat(PassContext& ctx, uint32_t splatCount, float largestCoc,
                          const std::function<void(GLuint)>& setUpGather,
                          const std::function<void(GLuint, int)>& setUpDraw) {
  unmergedCount_ = 0;
  if (levels_ == 1) return;
  const float zero[4] = {0, 0, 0, 0};
  if (drawnLevels() > 1) {
    glClearTexImage(ctx.resource("pyramid_sums").id(), 0, GL_RGBA, GL_FLOAT, zero);
    if (nearLayer_)
      glClearTexImage(ctx.resource("pyramid_near_sums").id(), 0, GL_RGBA, GL_FLOAT, zero);
  }
  glBindTextureUnit(0, ctx.resource("psf_sat").id());
  measurePsfSpread(ctx);
  const uint32_t sources = listCoarseSources(ctx, splatCount, setUpGather);
  bindSources(ctx);
  ctx.report("coarse_sources", sources);
  if (apart_.any()) keepApart(ctx, splatCount, sources, setUpGather);
  enableAdditiveBlending();
  glEnable(GL_SCISSOR_TEST);
  for (int kind = 0; kind < kSourceKinds; ++kind) {
    gatherKind(ctx, kind, sources, setUpGather);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    for (int level = 1; level < levels_; ++level)
      splatLevel(ctx, level, largestCoc, rowOf(kind, std::max(level - detail_, 0)), kind,
                 setUpDraw);
    // The next kind's gather overwrites the cells these draws read.
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
  }
  if (apart_.any())
    glGetNamedBufferSubData(ctx.resource("unmerged").buffer.id(), 0, 4, &unmergedCount_);
  if (unmergedCount_ > 0)
    for (int drawn = 0; drawn < drawnLevels(); ++drawn)
      forEachRow(drawn, [&](int row, int firstKind, int kinds) {
        splatUnmerged(ctx, drawn, largestCoc, row, firstKind, kinds, setUpDraw);
      });
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_BLEND);
}

int SpritePyramid::rowOf(int kind, int drawn) const {
  if (kind == kKindNear && nearLayer_) return kRowNear;
  // Drawn on the image itself, both far rows are the same target.
  if (kind == kKindBehind && behindApart_ && drawn > 0) return kRowBehind;
  return kRowFar;
}

void SpritePyramid::forEachRow(int drawn, const std::function<void(int, int, int)>& draw) const {
  const int farKinds = nearLayer_ ? kKindNear : kSourceKinds;
  if (rowOf(kKindBehind, drawn) == kRowBehind) {
    draw(kRowBehind, 0, 1);
    draw(kRowFar, kKindHiddenFront, farKinds - kKindHiddenFront);
  } else {
    draw(kRowFar, 0, farKinds);
  }
  if (nearLayer_) draw(kRowNear, kKindNear, 1);
}

void SpritePyramid::measurePsfSpread(PassContext& ctx) const {
  // Every frame: the PSF's table may change with the camera's aperture, and reading it is 2n
  // texels. The buffer stays bound for the level sprites that read it.
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, ctx.resource("psf_spread").buffer.id());
  glUseProgram(ctx.program({"splat/psf_spread.comp"}));
  glDispatchCompute(1, 1, 1);
}

void SpritePyramid::splatLevel(PassContext& ctx, int level, float largestCoc, int row, int kind,
                               const std::function<void(GLuint, int)>& setUpDraw) const {
  const glm::ivec2 cells = levelSize_[level];
  drawSprites(
      ctx, std::max(level - detail_, 0), row, widestTexels(level, largestCoc), cells.x * cells.y,
      "",
      [&](GLuint program) {
        glProgramUniform1i(program, uniformLocation(program, "u_level"), level);
        glProgramUniform1i(program, uniformLocation(program, "u_firstKind"), kind);
      },
      setUpDraw);
}

void SpritePyramid::splatUnmerged(PassContext& ctx, int drawn, float largestCoc, int row,
                                  int firstKind, int kinds,
                                  const std::function<void(GLuint, int)>& setUpDraw) const {
  // A level holds sources up to unmergedPx texels wide, the coarsest drawn any.
  const float scale = float(1 << drawn);
  const float widest = drawn == drawnLevels() - 1 ? largestCoc / scale
                                                  : std::min(largestCoc / scale, apart_.unmergedPx);
  drawSprites(
      ctx, drawn, row, widest, GLsizei(unmergedCount_), "#define UNMERGED\n",
      [&](GLuint program) {
        glProgramUniform1i(program, uniformLocation(program, "u_drawnLevel"), drawn);
        glProgramUniform1i(program, uniformLocation(program, "u_firstKind"), firstKind);
        glProgramUniform1i(program, uniformLocation(program, "u_kinds"), kinds);
      },
      setUpDraw);
}

void SpritePyramid::drawSprites(PassContext& ctx, int drawn, int row, float widestTexels,
                                GLsizei sprites, const std::string& defines,
                                const std::function<void(GLuint)>& setUp,
                                const std::function<void(GLuint, int)>& setUpDraw) const {
  // Drawn on level 0 the sprites go straight into the image's sums.
  const glm::ivec2 size = levelSize_[drawn];
  const glm::ivec2 origin =
      drawn == 0 ? glm::ivec2(0) : glm::ivec2(levelX_[drawn], rowInAtlas(row) * rowHeight_);
  const GLuint texture = ctx.resource(drawn > 0         ? atlasOf(row)
                                      : row == kRowNear ? "near_accum"
                                                        : "accum")
                             .id();
  const glm::ivec2 extent = drawn > 0 ? (row == kRowNear ? nearAtlas_ : farAtlas_) : image_;
  const RenderTarget target({texture}, 0, extent.x, extent.y);
  glViewport(origin.x, origin.y, size.x, size.y);
  glScissor(origin.x, origin.y, size.x, size.y);
  const SpriteDraw draw = spriteDrawFor(widestTexels);
  const GLuint program = ctx.program(
      {"splat/level_sprite.vert", "splat/sprite.frag"},
      (row == kRowNear ? "#define LAYER_NEAR\n" : "#define LAYER_FAR\n") + defines + draw.define());
  setLayout(program);
  setUp(program);
  glProgramUniform2f(program, uniformLocation(program, "u_viewport"), float(size.x), float(size.y));
  glProgramUniform2f(program, uniformLocation(program, "u_regionOrigin"), float(origin.x),
                     float(origin.y));
  setUpDraw(program, drawn);
  glUseProgram(program);
  draw.draw(sprites);
}

void SpritePyramid::addInto(PassContext& ctx, GLuint target, bool nearRow, GLuint receivers) const {
  if (drawnLevels() == 1) return;
  const RenderTarget framebuffer({target}, 0, image_.x, image_.y);
  const bool behindApart = !nearRow && behindApart_;
  const GLuint program = ctx.program({"include/fullscreen.vert", "splat/add_levels.frag"},
                                     behindApart ? "#define BEHIND_APART\n" : "");
  setLayout(program);
  glProgramUniform1i(program, uniformLocation(program, "u_row"),
                     rowInAtlas(nearRow ? kRowNear : kRowFar));
  if (behindApart) {
    glProgramUniform1i(program, uniformLocation(program, "u_behindRow"), rowInAtlas(kRowBehind));
    glBindTextureUnit(1, receivers);
  }
  glUseProgram(program);
  glBindTextureUnit(0, ctx.resource(atlasOf(nearRow ? kRowNear : kRowFar)).id());
  enableAdditiveBlending();
  drawFullscreenTriangle();
  glDisable(GL_BLEND);
}

}  // namespace dof
