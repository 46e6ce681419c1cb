#include "graph/resources.h"

namespace dof {

const char* kindName(ResourceKind kind) {
  switch (kind) {
    case ResourceKind::Texture2D:
      return "texture2d";
    case ResourceKind::Buffer:
      return "buffer";
    case ResourceKind::AtomicCounter:
      return "atomic_counter";
  }
  return "?";
}

namespace {
struct FormatInfo {
  Format format;
  const char* name;
  GLenum internalFormat;
  size_t bytes;
};
constexpr FormatInfo kFormats[] = {
    {Format::Any, "any", GL_NONE, 0},
    {Format::R32F, "r32f", GL_R32F, 4},
    {Format::RG32F, "rg32f", GL_RG32F, 8},
    {Format::RGBA16F, "rgba16f", GL_RGBA16F, 8},
    {Format::RGBA32F, "rgba32f", GL_RGBA32F, 16},
    {Format::R32UI, "r32ui", GL_R32UI, 4},
    {Format::Depth32F, "depth32f", GL_DEPTH_COMPONENT32F, 4},
    {Format::RGBA8, "rgba8", GL_RGBA8, 4},
};
const FormatInfo& info(Format f) {
  for (const auto& i : kFormats)
    if (i.format == f) return i;
  return kFormats[0];
}
}  // namespace

const char* formatName(Format format) {
  return info(format).name;
}
GLenum glInternalFormat(Format format) {
  return info(format).internalFormat;
}
size_t bytesPerTexel(Format format) {
  return info(format).bytes;
}

Format parseFormat(const std::string& name) {
  for (const auto& i : kFormats)
    if (name == i.name) return i.format;
  return Format::Any;
}

Resource createTextureResource(Format format, int width, int height) {
  Resource r;
  r.kind = ResourceKind::Texture2D;
  r.format = format;
  r.width = width;
  r.height = height;
  r.bytes = bytesPerTexel(format) * static_cast<size_t>(width) * static_cast<size_t>(height);
  r.texture = createTexture2D(glInternalFormat(format), width, height);
  return r;
}

Resource createBufferResource(ResourceKind kind, size_t bytes) {
  Resource r;
  r.kind = kind;
  r.bytes = bytes;
  r.buffer = createBuffer(bytes > 0 ? bytes : 4);
  return r;
}

void resizeBufferResource(Resource& resource, size_t bytes) {
  if (resource.bytes == bytes && resource.buffer.id()) return;
  resource.buffer = createBuffer(bytes > 0 ? bytes : 4);
  resource.bytes = bytes;
}

}  // namespace dof
