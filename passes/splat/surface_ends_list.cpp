#include "splat/surface_ends_list.h"

#include "shared/splat_list.h"

namespace dof {

SlotDecl SurfaceEndsList::slot() {
  return SlotDecl::bufferInternal(
      "ends_splats", BufferSize::dynamicEachRun(1),
      "the splats whose whole pixel's surface ends at a side of it (a count, then 4 B each), "
      "the only ones the draw of the light crossing there takes");
}

uint32_t SurfaceEndsList::list(PassContext& ctx, uint32_t splatCount) {
  const GLuint program = ctx.program({"splat/ends_list.comp"});
  const glm::vec2 size(ctx.outputSize());
  glProgramUniform2f(program, uniformLocation(program, "u_viewport"), size.x, size.y);
  glProgramUniform1ui(program, uniformLocation(program, "u_splatCount"), splatCount);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, ctx.resource("splats").buffer.id());
  for (;;) {
    const size_t bytes = sizeof(uint32_t) * (1 + size_t(capacity_));
    if (ctx.resource("ends_splats").bytes != bytes) ctx.resizeBuffer("ends_splats", bytes);
    const GLuint ends = ctx.resource("ends_splats").buffer.id();
    const uint32_t zero = 0;
    glNamedBufferSubData(ends, 0, sizeof(zero), &zero);
    glProgramUniform1ui(program, uniformLocation(program, "u_endsCapacity"), capacity_);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kBinding, ends);
    glUseProgram(program);
    dispatchOverSplats(splatCount);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
    uint32_t count = 0;
    glGetNamedBufferSubData(ends, 0, sizeof(count), &count);
    const bool fits = count <= capacity_;
    // A quarter more than this frame's, for the next (or for this one again, where short).
    capacity_ = count + count / 4;
    ctx.report("ends_splats", count);
    if (fits) return count;
  }
}

}  // namespace dof
