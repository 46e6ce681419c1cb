#include "graph/resources.h"

#include <algorithm>
#include <stdexcept>

#include "base/error.h"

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
    {Format::R16F, "r16f", GL_R16F, 2},
    {Format::R32F, "r32f", GL_R32F, 4},
    {Format::RG16F, "rg16f", GL_RG16F, 4},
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

int slotIndex(const std::vector<SlotDecl>& slots, const std::string& name, SlotDir dir) {
  for (size_t i = 0; i < slots.size(); ++i)
    if (slots[i].name == name && slots[i].dir == dir) return static_cast<int>(i);
  return -1;
}

size_t textureBytes(Format format, int width, int height, int levels, int samples) {
  if (levels == 0) levels = mipLevelCount(width, height);
  size_t texels = 0;
  for (int level = 0; level < levels; ++level)
    texels += static_cast<size_t>(std::max(width >> level, 1)) *
              static_cast<size_t>(std::max(height >> level, 1));
  return bytesPerTexel(format) * texels * static_cast<size_t>(samples);
}

Resource planTextureResource(Format format, int width, int height, int levels, int samples) {
  Resource r;
  r.kind = ResourceKind::Texture2D;
  r.format = format;
  r.width = width;
  r.height = height;
  r.levels = levels == 0 ? mipLevelCount(width, height) : levels;
  r.samples = samples;
  r.bytes = width > 0 && height > 0 ? textureBytes(format, width, height, r.levels, samples) : 0;
  return r;
}

Resource planBufferResource(ResourceKind kind, size_t bytes) {
  Resource r;
  r.kind = kind;
  r.bytes = bytes;
  return r;
}

bool viewCompatible(Format a, Format b) {
  if (a == b) return true;
  const auto color = [](Format f) { return f != Format::Any && f != Format::Depth32F; };
  return color(a) && color(b) && bytesPerTexel(a) == bytesPerTexel(b);
}

namespace {

GlTexture createTextureView(const Resource& of, Format format) {
  GLuint id = 0;
  // A view's name must be new and never bound: glGenTextures, not glCreateTextures.
  glGenTextures(1, &id);
  glTextureView(id, of.samples > 1 ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D, of.id(),
                glInternalFormat(format), 0, GLuint(of.levels), 0, 1);
  if (of.samples == 1) {
    glTextureParameteri(id, GL_TEXTURE_MIN_FILTER,
                        of.levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST);
    glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, of.levels > 1 ? GL_LINEAR : GL_NEAREST);
    glTextureParameteri(id, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(id, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }
  return GlTexture(id);
}

}  // namespace

void createPlanned(Resource& r) {
  if (r.created()) return;
  if (r.viewOf) {
    createPlanned(*r.viewOf);
    r.texture = createTextureView(*r.viewOf, r.format);
    return;
  }
  r.allocated = r.bytes;
  if (r.kind != ResourceKind::Texture2D) {
    r.allocated = std::max<size_t>(r.bytes, 4);
    r.buffer = createBuffer(r.allocated);
    return;
  }
  if (r.width < 1 || r.height < 1)
    throw std::logic_error("a texture sized while running was used before the pass sized it");
  if (r.samples > 1) {
    GLint most = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &most);
    if (r.samples > most)
      throw InputError(std::to_string(r.samples) + " samples a pixel, but this GL allows at most " +
                       std::to_string(most));
    GLuint id = 0;
    glCreateTextures(GL_TEXTURE_2D_MULTISAMPLE, 1, &id);
    glTextureStorage2DMultisample(id, r.samples, glInternalFormat(r.format), r.width, r.height,
                                  GL_TRUE);
    r.texture = GlTexture(id);
    return;
  }
  r.texture = createTexture2D(glInternalFormat(r.format), r.width, r.height, r.levels);
}

Resource createTextureResource(Format format, int width, int height, int levels, int samples) {
  Resource r = planTextureResource(format, width, height, levels, samples);
  createPlanned(r);
  return r;
}

Resource createBufferResource(ResourceKind kind, size_t bytes) {
  Resource r = planBufferResource(kind, bytes);
  createPlanned(r);
  return r;
}

void resizeBufferResource(Resource& resource, size_t bytes) {
  const bool kept = resource.keepsLarger && bytes > 0 && resource.allocated >= bytes;
  if ((resource.bytes == bytes || kept) && resource.buffer.id()) {
    resource.bytes = bytes;
    return;
  }
  resource.buffer = bytes > 0 ? createBuffer(bytes) : GlBuffer();
  resource.bytes = bytes;
  resource.allocated = bytes;
}

void resizeTextureResource(Resource& resource, glm::ivec2 size) {
  const bool empty = size.x == 0 || size.y == 0;
  if (resource.width == size.x && resource.height == size.y && (resource.created() || empty))
    return;
  Resource sized = planTextureResource(resource.format, size.x, size.y,
                                       resource.levels == 1 ? 1 : 0, resource.samples);
  if (!empty) createPlanned(sized);
  resource = std::move(sized);
}

}  // namespace dof
