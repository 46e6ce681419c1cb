#pragma once
// The splat list that ppll_sort and image_splats write and splat draws
// (shaders/include/splat_list.glsl): a 32-byte header laid out as a DrawArraysIndirectCommand
// {6, count, 0, 0} (splat reads the count back and draws six vertices a splat), then 16 bytes a
// splat: pixel (x | y << 15 | part << 29 | behind << 31), half-float rgb and weight, signed CoC.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>

#include "graph/pass.h"

namespace dof {

constexpr size_t kSplatHeaderBytes = 32;  // the indirect draw command, the largest |CoC|, ...
constexpr size_t kSplatBytes = 16;
// For the memory estimate: about one splat a pixel (builtin:cubes at 1920x1080, f/1: 1.04), and
// a margin.
constexpr size_t kSplatEstimatePerPixel = 20;
constexpr int kSplatListRows = 1 << 14;  // a splat's row has 14 bits, its column 15

// The parameters every producer of a splat list takes.
inline ParamDecl sharpCocParam() {
  return {.name = "sharp_coc_px",
          .type = ParamType::Float,
          .defaultValue = 1.0,
          .min = 0.0,
          .max = 64.0,
          .doc = "a CoC under this resolves in its own pixel, unsplatted"};
}
inline ParamDecl maxCocParam() {
  return {.name = "max_coc_px",
          .type = ParamType::Float,
          .defaultValue = 1024.0,
          .min = 1.0,
          .max = 16384.0,
          .doc = "the CoC is clamped to this"};
}

inline SlotDecl splatListSlot() {
  return SlotDecl::bufferOut("splats", BufferSize::dynamic(kSplatEstimatePerPixel),
                             "splat list: a header with the count, then 16 B a blurred node");
}
// The in-focus image's format. Half floats hold it: a pixel is stored once, its weight at most
// one, its colour rounded to 2^-11 of itself (docs/splat_precision.md).
inline ParamDecl sharpFormatParam() {
  return floatFormatParam("sharp_format",
                          "the format of `sharp`, the in-focus nodes resolved in place");
}
inline SlotDecl sharpSlot(Format format) {
  return SlotDecl::textureOut("sharp", format,
                              "in-focus nodes resolved in place: rgb × weight, weight");
}
// Binds `sharp` at image unit 1, as the producer's shader declares it (SHARP_FORMAT, from
// sharpDefine).
inline void bindSharpImage(PassContext& ctx, Format format) {
  glBindImageTexture(1, ctx.resource("sharp").texture.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY,
                     glInternalFormat(format));
}
inline std::string sharpDefine(Format format) {
  return std::string("#define SHARP_FORMAT ") + formatName(format) + "\n";
}

// Sizes the list for `capacity` splats and empties it (`resolvedInPlace` pixels counted in its
// header: what a producer that walks no pixel knows beforehand), bound at binding 1; `program`,
// where given, is told the capacity.
inline void resetSplatList(PassContext& ctx, uint64_t capacity, GLuint program,
                           uint32_t resolvedInPlace = 0) {
  if (ctx.outputSize().y > kSplatListRows)
    throw InputError("an image " + std::to_string(ctx.outputSize().y) +
                     " pixels tall: a splat list holds at most " + std::to_string(kSplatListRows) +
                     " rows");
  ctx.resizeBuffer("splats", kSplatHeaderBytes + capacity * kSplatBytes);
  const GLuint buffer = ctx.resource("splats").buffer.id();
  // Six vertices a quad, no splats yet.
  const uint32_t header[8] = {6, 0, 0, 0, 0, resolvedInPlace, 0, 0};
  glNamedBufferSubData(buffer, 0, sizeof(header), header);
  if (program)
    glProgramUniform1ui(program, glGetUniformLocation(program, "u_splatCapacity"),
                        static_cast<GLuint>(capacity));
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, buffer);
}

struct SplatListStats {
  uint32_t count = 0;
  float maxCoc = 0.0f;
  uint32_t resolvedInPlace = 0;  // pixels with no list (ppll_sort; 0 from image_splats)
};

// Reads a splat list's header back (waits for its producer).
inline SplatListStats readSplatStats(GLuint buffer) {
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  uint32_t header[8] = {};
  glGetNamedBufferSubData(buffer, 0, sizeof(header), header);
  SplatListStats s;
  s.count = header[1];
  std::memcpy(&s.maxCoc, &header[4], 4);
  s.resolvedInPlace = header[5];
  return s;
}

// Waits for the producer, reports how many splats it wrote and their largest CoC, and returns
// the header read.
inline SplatListStats reportSplatList(PassContext& ctx) {
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_COMMAND_BARRIER_BIT |
                  GL_BUFFER_UPDATE_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
                  GL_TEXTURE_FETCH_BARRIER_BIT);
  const SplatListStats s = readSplatStats(ctx.resource("splats").buffer.id());
  ctx.report("splats", s.count);
  ctx.report("max_coc_px", s.maxCoc);
  ctx.report("splat_bytes", double(ctx.resource("splats").bytes));
  return s;
}

inline void dispatchPerPixel(glm::ivec2 size) {
  glDispatchCompute((size.x + 7) / 8, (size.y + 7) / 8, 1);  // shaders use 8×8 groups
}

// A thread a splat in groups of 64 (shaders/include/splat_dispatch.glsl): as many groups along
// x as GL promises an axis (65535), the rest in rows along y, the last row's spare threads
// idle (each shader stops past the count).
inline void dispatchOverSplats(GLuint splats) {
  constexpr GLuint kMostGroups = 65535;
  const GLuint groups = (splats + 63) / 64;
  const GLuint x = std::min(std::max(groups, 1u), kMostGroups);
  glDispatchCompute(x, (groups + x - 1) / x, 1);
}

}  // namespace dof
