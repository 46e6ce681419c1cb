#pragma once
// Splatting at a cost that does not grow with the CoC: a splat wider than the sprite limit goes
// to the coarser level L where CoC / 2^L fits the limit, merged with the splats of its
// 2^L × 2^L block that share its level and kind (behind the focus plane, hidden in front, near
// field) into one sprite with their summed weight and their weighted mean colour, position and
// CoC. The merged sprite is drawn `detail` levels finer than it was merged (at most
// limit · 2^detail texels wide), integrating the PSF over that level's texels so it still
// weighs one, and narrowed by the blur of those texels and of the upsampling so it spreads as
// far as the exact sprite; the levels are added into the image upsampled. A source pixel of level L
// costs at most (limit · 2^detail)² / 4^L fragments: level 0's limit², whatever the CoC.
// A merged sprite stands where its block's light is, and drawn on the image it is as wide as
// the light's CoC and spreads over the box the light fills. A source much brighter than its block's
// mean (a highlight among dim neighbours) is kept apart and drawn unmerged at its own position,
// on the first level where it is at most `unmergedPx` texels wide: at most unmergedPx²
// fragments, whatever the CoC. Its cells, sums and counts are internal slots of the pass that
// splats (slots()), sized by prepare for the levels this frame needs; the cells hold one kind of
// source at a time, merged and drawn before the next.
#include <algorithm>
#include <functional>
#include <glm/glm.hpp>
#include <vector>

#include "gl/gl.h"
#include "graph/pass.h"

namespace dof {

// Which coarse sources stay out of their block's merged sprite (gather_sources.comp).
struct KeepApart {
  // A source brighter than this times its block's mean luminance; 0: none.
  float contrast = 0.0f;
  // The widest a source kept apart is drawn, texels of the level it is drawn on.
  float unmergedPx = 32.0f;
  // The most sources kept apart, a share of the image's pixels: past it the contrast is raised
  // (the brightest kept first).
  float budget = 1.0f / 64.0f;
  bool any() const { return contrast > 0.0f; }
};

class SpritePyramid {
 public:
  // `spriteLimitPx`: the widest CoC splatted unmerged, pixels; 0 splats every sprite exactly (one
  // level). `detail`: how many levels finer than its merge level a merged sprite is drawn.
  // `farSums`, `nearSums`: the formats of the far rows' atlas and the near row's (those of the
  // image's sums they are added into).
  SpritePyramid(float spriteLimitPx, int detail, KeepApart apart = {},
                Format farSums = Format::RGBA32F, Format nearSums = Format::RGBA32F)
      : limit_(spriteLimitPx),
        detail_(detail),
        apart_(apart),
        farSums_(farSums),
        nearSums_(nearSums) {}

  // The internal slots a pyramid of these settings needs (none where it splats exactly).
  std::vector<SlotDecl> slots() const;
  // Levels (level 0, the image, included) that splats up to `largestCoc` need on `image`.
  int levelsFor(float largestCoc, glm::ivec2 image) const;
  // Sizes the atlases for `levels` levels on the pass' image (releases them for one level).
  // With `splitBehind` the far sums behind the focus plane are kept apart from the hidden
  // front's, so that addInto can leave them out where a pixel's own surface hides them; with
  // `nearLayer` the near field's have an atlas of their own.
  void prepare(PassContext& ctx, int levels, bool splitBehind, bool nearLayer);
  // Sets the layout uniforms of shaders/splat/pyramid.glsl on `program`.
  void setLayout(GLuint program) const;
  // Merges the coarse splats of the list (`splatCount` long) into their cells (keeping apart
  // those their block does not stand for), a kind at a time, splatting each kind's cells level
  // by level before the next, then the sources kept apart, into the sums (far row, its splats
  // behind the focus plane in a row of their own where split; near row where prepare's
  // `nearLayer`, else all in the far rows). `setUpGather` sets what else the gather's program reads
  // (which splats it leaves out). `largestCoc`: the list's, which bounds the merged sprites' sizes.
  // `setUpDraw` sets what else a level's sprite program reads, given the level it draws on.
  void splat(PassContext& ctx, uint32_t splatCount, float largestCoc,
             const std::function<void(GLuint)>& setUpGather,
             const std::function<void(GLuint, int)>& setUpDraw);
  // Adds the far or near sums of every coarse level into `target`. Where the far sums behind
  // the focus plane are apart, `receivers` (each pixel's nearest surface, SplatReceivers) keeps
  // them from the pixels whose surface hides them (shaders/splat/add_levels.frag).
  void addInto(PassContext& ctx, GLuint target, bool nearRow, GLuint receivers = 0) const;

  // The widest sprite square of `level`, in the texels of the level it is drawn on, for splats
  // up to `largestCoc`: each level holds CoCs up to the limit · 2^level, the coarsest any.
  float widestTexels(int level, float largestCoc) const;
  int levels() const { return levels_; }
  // The sources the last splat kept apart from their blocks.
  uint32_t unmerged() const { return unmergedCount_; }
  // Levels that sprites are drawn on (level 0 included), and the size of one in texels.
  int drawnLevels() const { return std::max(levels_ - detail_, 1); }
  glm::ivec2 levelSize(int level) const { return levelSize_[size_t(level)]; }
  // Where a coarse level starts in the atlas, texels from its left.
  int levelX(int level) const { return levelX_[size_t(level)]; }

 private:
  // Rows of the far sums' atlas: far, and the far sums behind the focus plane where apart.
  int farRows() const { return behindApart_ ? 2 : 1; }
  // Binds the splats, the cells and what keeps sources apart for the sources' shaders.
  void bindSources(PassContext& ctx) const;
  // Where the coarse sources' list starts in the cells' buffer.
  size_t coarseListOffset() const;
  // Lists the coarse sources of the splat list (`splatCount` long) after the cells, bound for
  // the shaders over them (shaders/splat/coarse_dispatch.glsl); returns how many. `setUp` as
  // the gather's.
  uint32_t listCoarseSources(PassContext& ctx, uint32_t splatCount,
                             const std::function<void(GLuint)>& setUp) const;
  // Runs a shader of a thread a coarse source over the list of `sources` (setLayout, `setUp`).
  void dispatchOverSources(GLuint program, uint32_t sources,
                           const std::function<void(GLuint)>& setUp) const;
  // Sums each block's sources a kind at a time (in the cells, before they gather), buckets each
  // source by how far past the contrast it lies (apart_buckets) and picks the bucket from which
  // the budget keeps sources apart (block_stats, apart_histogram, apart_threshold).
  // `splatCount` numbers the splats (their buckets), `sources` the coarse ones listed.
  void keepApart(PassContext& ctx, uint32_t splatCount, uint32_t sources,
                 const std::function<void(GLuint)>& setUp);
  // Merges the `sources` coarse sources listed of `kind` into the cells (listing those kept apart).
  void gatherKind(PassContext& ctx, int kind, uint32_t sources,
                  const std::function<void(GLuint)>& setUp) const;
  // The row of sums a source of `kind` drawn on level `drawn` adds into.
  int rowOf(int kind, int drawn) const;
  // The PSF's variance (psf_sat bound on unit 0) into psfSpread_, which the merged sprites are
  // drawn narrower by.
  void measurePsfSpread(PassContext& ctx) const;
  // The cells of `kind` merged on `level`, drawn into `row`.
  void splatLevel(PassContext& ctx, int level, float largestCoc, int row, int kind,
                  const std::function<void(GLuint, int)>& setUpDraw) const;
  // The sources kept apart that are drawn on level `drawn`, of `kinds` kinds from `firstKind`.
  void splatUnmerged(PassContext& ctx, int drawn, float largestCoc, int row, int firstKind,
                     int kinds, const std::function<void(GLuint, int)>& setUpDraw) const;
  // Draws `sprites` sprites of up to `widestTexels` with level_sprite.vert (and `defines`) into
  // `row`'s region of level `drawn` (the image where 0), viewport and scissor on it; `setUp`
  // sets the program's own uniforms.
  void drawSprites(PassContext& ctx, int drawn, int row, float widestTexels, GLsizei sprites,
                   const std::string& defines, const std::function<void(GLuint)>& setUp,
                   const std::function<void(GLuint, int)>& setUpDraw) const;
  // Calls `draw(row, firstKind, kinds)` for each row of sums drawn on level `drawn` takes.
  void forEachRow(int drawn, const std::function<void(int, int, int)>& draw) const;

  float limit_;
  int detail_;
  KeepApart apart_;
  int levels_ = 1;
  glm::ivec2 image_{0, 0};
  Format farSums_;
  Format nearSums_;
  glm::ivec2 farAtlas_{0, 0};
  glm::ivec2 nearAtlas_{0, 0};
  int rowHeight_ = 0;
  // The far sums behind the focus plane in a row of their own (prepare's splitBehind).
  bool behindApart_ = false;
  // The near field's sums in an atlas of their own (prepare's nearLayer).
  bool nearLayer_ = false;
  std::vector<int> levelX_;
  // Where each coarse level's cells start, and the cells of one kind over the levels.
  std::vector<int> cellBase_;
  int cellsPerKind_ = 0;
  std::vector<glm::ivec2> levelSize_;
  size_t unmergedCapacity_ = 0;
  uint32_t unmergedCount_ = 0;
};

}  // namespace dof
