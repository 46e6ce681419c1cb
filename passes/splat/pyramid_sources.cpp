// The sprite pyramid's sources (passes/splat/sprite_pyramid.h): the coarse splats listed, their
// blocks' stats and the sources kept apart, and the gather of each kind into its cells.
#include <algorithm>

#include "shared/splat_list.h"
#include "splat/pyramid_layout.h"
#include "splat/sprite_pyramid.h"

namespace dof {

using namespace pyramid;

void SpritePyramid::bindSources(PassContext& ctx) const {
  // Bound for the level sprites too (the splats, the cells and the sources kept apart).
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, ctx.resource("splats").buffer.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, ctx.resource("pyramid_cells").buffer.id());
  if (!apart_.any()) return;
  // A kind's block stats are summed in the cells before they gather it (keepApart).
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, ctx.resource("pyramid_cells").buffer.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 6, ctx.resource("unmerged").buffer.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 7, ctx.resource("apart_histogram").buffer.id());
}

size_t SpritePyramid::coarseListOffset() const {
  const size_t cells = size_t(cellsPerKind_) * kCellBytes;
  return (cells + kCoarseListAlignment - 1) / kCoarseListAlignment * kCoarseListAlignment;
}

uint32_t SpritePyramid::listCoarseSources(PassContext& ctx, uint32_t splatCount,
                                          const std::function<void(GLuint)>& setUp) const {
  // Counted first, then listed: the list as long as the sources, not the splats. Where the
  // buffer grows for the list, what it held is lost, the count too: the listing counts again.
  auto run = [&](const char* defines, uint32_t listed) {
    const GLuint buffer = ctx.resource("pyramid_cells").buffer.id(), zero = 0;
    glClearNamedBufferSubData(buffer, GL_R32UI, coarseListOffset(), 4, GL_RED_INTEGER,
                              GL_UNSIGNED_INT, &zero);
    glBindBufferRange(GL_SHADER_STORAGE_BUFFER, kCoarseListBinding, buffer,
                      GLintptr(coarseListOffset()),
                      GLsizeiptr(kCoarseListHeaderBytes + 4 * size_t(listed)));
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, ctx.resource("splats").buffer.id());
    const GLuint program = ctx.program({"splat/coarse_sources.comp"}, defines);
    setLayout(program);
    setUp(program);
    glProgramUniform1ui(program, uniformLocation(program, "u_splatCount"), splatCount);
    glUseProgram(program);
    dispatchOverSplats(splatCount);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
  };
  run("", 0);
  uint32_t count = 0;
  glGetNamedBufferSubData(ctx.resource("pyramid_cells").buffer.id(), GLintptr(coarseListOffset()),
                          4, &count);
  if (count == 0) return 0;  // the count, zero, is all the list holds
  ctx.resizeBuffer("pyramid_cells",
                   coarseListOffset() + kCoarseListHeaderBytes + 4 * size_t(count));
  run("#define LIST\n", count);
  return count;
}

void SpritePyramid::dispatchOverSources(GLuint program, uint32_t sources,
                                        const std::function<void(GLuint)>& setUp) const {
  setLayout(program);
  setUp(program);
  glUseProgram(program);
  dispatchOverSplats(sources);
}

void SpritePyramid::keepApart(PassContext& ctx, uint32_t splatCount, uint32_t sources,
                              const std::function<void(GLuint)>& setUp) {
  const float zero = 0.0f;
  // The count, then room for as many indices as the budget keeps apart (apart_threshold.comp
  // keeps no more; gather_sources.comp classifies from the same sums) or the list holds.
  const GLuint budget = GLuint(double(apart_.budget) * image_.x * image_.y);
  const size_t needed = 16 + 4 * size_t(std::min(sources, budget));
  if (needed > unmergedCapacity_) {
    ctx.resizeBuffer("unmerged", needed);
    unmergedCapacity_ = needed;
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 6, ctx.resource("unmerged").buffer.id());
  }
  glClearNamedBufferSubData(ctx.resource("unmerged").buffer.id(), GL_R32F, 0, 16, GL_RED, GL_FLOAT,
                            &zero);
  glClearNamedBufferData(ctx.resource("apart_histogram").buffer.id(), GL_R32F, GL_RED, GL_FLOAT,
                         &zero);
  // Each splat's bucket is decided once, from one sum of its block: the gather reads it, and
  // a second sum (float atomics in another order) could decide a splat at a bucket's edge
  // otherwise than the histogram counted it.
  ctx.resizeBuffer("apart_buckets", (size_t(splatCount) + 3) / 4 * 4);
  glClearNamedBufferData(ctx.resource("apart_buckets").buffer.id(), GL_R32F, GL_RED, GL_FLOAT,
                         &zero);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 8, ctx.resource("apart_buckets").buffer.id());
  const GLuint summed = ctx.program({"splat/block_stats.comp"});
  const GLuint bucketed = ctx.program({"splat/apart_histogram.comp"});
  glProgramUniform1f(bucketed, uniformLocation(bucketed, "u_mergeContrast"), apart_.contrast);
  for (int kind = 0; kind < kSourceKinds; ++kind) {
    glClearNamedBufferSubData(ctx.resource("pyramid_cells").buffer.id(), GL_R32F, 0,
                              size_t(cellsPerKind_) * kBlockStatsBytes, GL_RED, GL_FLOAT, &zero);
    for (const GLuint program : {summed, bucketed}) {
      glProgramUniform1i(program, uniformLocation(program, "u_sourceKind"), kind);
      dispatchOverSources(program, sources, setUp);
      glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    }
  }
  const GLuint threshold = ctx.program({"splat/apart_threshold.comp"});
  glProgramUniform1ui(threshold, uniformLocation(threshold, "u_apartBudget"), budget);
  glUseProgram(threshold);
  glDispatchCompute(1, 1, 1);
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
}

void SpritePyramid::gatherKind(PassContext& ctx, int kind, uint32_t sources,
                               const std::function<void(GLuint)>& setUp) const {
  const float zero = 0.0f;
  glClearNamedBufferSubData(ctx.resource("pyramid_cells").buffer.id(), GL_R32F, 0,
                            size_t(cellsPerKind_) * kCellBytes, GL_RED, GL_FLOAT, &zero);
  const GLuint program =
      ctx.program({"splat/gather_sources.comp"}, apart_.any() ? "#define KEEP_APART\n" : "");
  glProgramUniform1i(program, uniformLocation(program, "u_sourceKind"), kind);
  dispatchOverSources(program, sources, setUp);
}

}  // namespace dof
