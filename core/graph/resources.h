#pragma once
// Resources a pass declares by slot (2D textures, buffers, atomic counters) and the GL objects
// that back them.
#include <cmath>
#include <cstddef>
#include <glm/glm.hpp>
#include <string>

#include "gl/gl.h"

namespace dof {

enum class ResourceKind { Texture2D, Buffer, AtomicCounter };
enum class Format { Any, R32F, RG32F, RGBA16F, RGBA32F, R32UI, Depth32F, RGBA8 };

const char* kindName(ResourceKind kind);
const char* formatName(Format format);
Format parseFormat(const std::string& name);  // Format::Any where the name is unknown
GLenum glInternalFormat(Format format);
size_t bytesPerTexel(Format format);

// A texture's size: a scale of the graph's output size, or absolute pixels.
struct TextureSize {
  bool relative = true;
  double scale = 1.0;
  int width = 0;
  int height = 0;

  static TextureSize ofOutput(double s = 1.0) { return {true, s, 0, 0}; }
  static TextureSize absolute(int w, int h) { return {false, 1.0, w, h}; }

  glm::ivec2 extent(glm::ivec2 output) const {
    if (!relative) return {width, height};
    return {static_cast<int>(std::lround(output.x * scale)),
            static_cast<int>(std::lround(output.y * scale))};
  }
};

// A buffer's size rule: fixed bytes, bytes per output pixel, or set by the pass while it runs
// (a linked-list pool sized from the fragments it counted).
struct BufferSize {
  enum class Rule { Fixed, PerPixel, Dynamic } rule = Rule::Fixed;
  size_t bytes = 0;

  static BufferSize fixed(size_t b) { return {Rule::Fixed, b}; }
  static BufferSize perPixel(size_t b) { return {Rule::PerPixel, b}; }
  static BufferSize dynamic() { return {Rule::Dynamic, 0}; }

  // Bytes for a graph output of `output` pixels; 0 for Dynamic (the pass sizes it).
  size_t bytesFor(glm::ivec2 output) const {
    switch (rule) {
      case Rule::Fixed:
        return bytes;
      case Rule::PerPixel:
        return bytes * static_cast<size_t>(output.x) * static_cast<size_t>(output.y);
      case Rule::Dynamic:
        return 0;
    }
    return 0;
  }
};

enum class SlotDir { Input, Output };

struct SlotDecl {
  std::string name;
  SlotDir dir = SlotDir::Input;
  ResourceKind kind = ResourceKind::Texture2D;
  Format format = Format::Any;  // an input of Any accepts every format of its kind
  TextureSize textureSize;
  BufferSize bufferSize;
  std::string doc;
  // An output texture whose format the pass picks while it runs (PassContext::
  // setTextureFormat); planned at the largest format, never shared with another resource.
  bool formatChosenAtRun = false;
  // An input texture of any size (else it must be the size its pass renders at).
  bool anySize = false;

  // The format an output texture is allocated with: a format chosen while running starts at
  // the largest it may take.
  Format allocationFormat() const { return formatChosenAtRun ? Format::RGBA32F : format; }

  static SlotDecl textureIn(std::string n, Format f, std::string d) {
    return {std::move(n), SlotDir::Input, ResourceKind::Texture2D, f, {}, {}, std::move(d)};
  }
  static SlotDecl textureInAnySize(std::string n, Format f, std::string d) {
    SlotDecl s = textureIn(std::move(n), f, std::move(d));
    s.anySize = true;
    return s;
  }
  static SlotDecl textureOut(std::string n, Format f, std::string d,
                             TextureSize size = TextureSize::ofOutput()) {
    return {std::move(n), SlotDir::Output, ResourceKind::Texture2D, f, size, {}, std::move(d)};
  }
  static SlotDecl textureOutChosenAtRun(std::string n, std::string d) {
    SlotDecl s = textureOut(std::move(n), Format::Any, std::move(d));
    s.formatChosenAtRun = true;
    return s;
  }
  static SlotDecl bufferIn(std::string n, std::string d) {
    return {std::move(n), SlotDir::Input, ResourceKind::Buffer, Format::Any, {}, {}, std::move(d)};
  }
  static SlotDecl bufferOut(std::string n, BufferSize size, std::string d) {
    return {std::move(n), SlotDir::Output, ResourceKind::Buffer, Format::Any, {},
            size,         std::move(d)};
  }
  static SlotDecl counterIn(std::string n, std::string d) {
    return {std::move(n), SlotDir::Input, ResourceKind::AtomicCounter, Format::Any, {},
            {},           std::move(d)};
  }
  static SlotDecl counterOut(std::string n, std::string d) {
    return {std::move(n),         SlotDir::Output, ResourceKind::AtomicCounter, Format::Any, {},
            BufferSize::fixed(4), std::move(d)};
  }
};

// A GL object backing one or more slots.
struct Resource {
  ResourceKind kind = ResourceKind::Texture2D;
  Format format = Format::Any;
  int width = 0;
  int height = 0;
  size_t bytes = 0;
  GlTexture texture;
  GlBuffer buffer;

  GLuint id() const { return kind == ResourceKind::Texture2D ? texture.id() : buffer.id(); }
};

Resource createTextureResource(Format format, int width, int height);
Resource createBufferResource(ResourceKind kind, size_t bytes);
// Replaces a buffer's storage (contents are lost) with one of `bytes`.
void resizeBufferResource(Resource& resource, size_t bytes);

}  // namespace dof
