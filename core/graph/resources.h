#pragma once
// Resources a pass declares by slot (2D textures, buffers, atomic counters) and the GL objects
// that back them. A slot is an input, an output, or internal: scratch the pass alone uses while
// it runs (mip chains, multisampled targets, an atlas), planned, reused and shown by the graph
// like an output that lives for its pass only.
#include <cmath>
#include <cstddef>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

#include "gl/gl.h"

namespace dof {

enum class ResourceKind { Texture2D, Buffer, AtomicCounter };
enum class Format { Any, R16F, R32F, RG16F, RG32F, RGBA16F, RGBA32F, R32UI, Depth32F, RGBA8 };

const char* kindName(ResourceKind kind);
const char* formatName(Format format);
Format parseFormat(const std::string& name);  // Format::Any where the name is unknown
GLenum glInternalFormat(Format format);
size_t bytesPerTexel(Format format);
// Whether a texture of one format can be seen as the other through a view of its storage
// (glTextureView): the same bytes a texel, neither a depth format.
bool viewCompatible(Format a, Format b);

// The side of the tiles an image `pixels` wide is drawn in, `most` or less: as many as it
// takes, save that a last one of an eighth of a tile or less is shared out among the others
// (an overscan of a few pixels past a tile would cost a whole tile's draw).
inline int tileSide(int pixels, int most) {
  if (pixels <= most) return pixels;
  const int tiles = (pixels + most - 1) / most;
  const int last = pixels - (tiles - 1) * most;
  return last > most / 8 ? most : (pixels + tiles - 2) / (tiles - 1);
}

// A texture's size: a scale of the size its pass renders at, absolute pixels, one texel a tile
// of that size (rounded up), or set by the pass while it runs (an atlas of as many levels as
// this frame's blur needs: PassContext::resizeTexture).
struct TextureSize {
  enum class Rule { Relative, Absolute, Tiles, AtRun } rule = Rule::Relative;
  double scale = 1.0;
  int width = 0;  // Absolute
  int height = 0;
  int tilePx = 0;    // Tiles
  int tileOfPx = 0;  // Relative: where > 0, a tile of the output (tileOf), not all of it
  // AtRun: about how many bytes a pixel of the pass' output it takes in a typical frame, what
  // the memory estimate counts before anything is made (GraphExecutor::estimate).
  size_t estimatePerPixel = 0;

  static TextureSize ofOutput(double s = 1.0) { return {Rule::Relative, s}; }
  // The same for a tile of the output no side of which is over `px` pixels (tileSide).
  TextureSize tileOf(int px) const {
    TextureSize t = *this;
    t.tileOfPx = px;
    return t;
  }
  static TextureSize absolute(int w, int h) { return {Rule::Absolute, 1.0, w, h}; }
  static TextureSize tiles(int px) { return {Rule::Tiles, 1.0, 0, 0, px}; }
  static TextureSize atRun(size_t estimatePerPixel) {
    TextureSize t{Rule::AtRun};
    t.estimatePerPixel = estimatePerPixel;
    return t;
  }
  bool relative() const { return rule == Rule::Relative; }

  // {0, 0} for AtRun: the pass gives it a size.
  glm::ivec2 extent(glm::ivec2 output) const {
    if (rule == Rule::Relative && tileOfPx > 0)
      output = {tileSide(output.x, tileOfPx), tileSide(output.y, tileOfPx)};
    return unbounded(output);
  }

 private:
  glm::ivec2 unbounded(glm::ivec2 output) const {
    switch (rule) {
      case Rule::Relative:
        return {static_cast<int>(std::lround(output.x * scale)),
                static_cast<int>(std::lround(output.y * scale))};
      case Rule::Absolute:
        return {width, height};
      case Rule::Tiles:
        return (output + tilePx - 1) / tilePx;
      case Rule::AtRun:
        return {0, 0};
    }
    return {0, 0};
  }
};

// A buffer's size rule: fixed bytes, bytes per output pixel, or set by the pass while it runs
// (a linked-list pool sized from the fragments it counted).
struct BufferSize {
  enum class Rule { Fixed, PerPixel, Dynamic } rule = Rule::Fixed;
  size_t bytes = 0;  // Dynamic: the estimate a pixel, as TextureSize::estimatePerPixel

  static BufferSize fixed(size_t b) { return {Rule::Fixed, b}; }
  static BufferSize perPixel(size_t b) { return {Rule::PerPixel, b}; }
  // Sized by the pass as it runs; about `estimatePerPixel` bytes a pixel of its output in a
  // typical frame.
  static BufferSize dynamic(size_t estimatePerPixel) { return {Rule::Dynamic, estimatePerPixel}; }
  // Dynamic, sized by the pass before each use and holding nothing from one run to the next:
  // it may share an object with another such buffer whose lifetime it does not overlap (the
  // node pool, which the sort is done with, holds the splat pass' merged sources).
  static BufferSize dynamicEachRun(size_t estimatePerPixel) {
    BufferSize b = dynamic(estimatePerPixel);
    b.sizedEachRun = true;
    return b;
  }
  bool sizedEachRun = false;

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

enum class SlotDir { Input, Output, Internal };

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
  // A texture's mip levels (0: the full chain down to 1×1) and multisamples a texel (1: none;
  // more: an internal target to draw into and resolve, read by texelFetch).
  int mipLevels = 1;
  int samples = 1;

  // Sized by its pass as it runs (a dynamic buffer, a texture sized at run): it keeps its own
  // object, and the memory estimate counts it by estimatePerPixel.
  bool sizedAtRun() const {
    return bufferSize.rule == BufferSize::Rule::Dynamic ||
           textureSize.rule == TextureSize::Rule::AtRun;
  }
  // A buffer sized before each use that keeps nothing between runs (BufferSize::dynamicEachRun).
  bool sharesAtRun() const {
    return kind != ResourceKind::Texture2D && bufferSize.rule == BufferSize::Rule::Dynamic &&
           bufferSize.sizedEachRun;
  }
  // Its declared bytes a pixel of its pass' output in a typical frame (where sizedAtRun).
  size_t estimatePerPixel() const {
    return kind == ResourceKind::Texture2D ? textureSize.estimatePerPixel : bufferSize.bytes;
  }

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
  static SlotDecl textureInternal(std::string n, Format f, std::string d,
                                  TextureSize size = TextureSize::ofOutput(), int mipLevels = 1) {
    SlotDecl s = textureOut(std::move(n), f, std::move(d), size);
    s.dir = SlotDir::Internal;
    s.mipLevels = mipLevels;
    return s;
  }
  static SlotDecl multisampledInternal(std::string n, Format f, int samples, std::string d,
                                       TextureSize size = TextureSize::ofOutput()) {
    SlotDecl s = textureInternal(std::move(n), f, std::move(d), size);
    s.samples = samples;
    return s;
  }
  static SlotDecl bufferInternal(std::string n, BufferSize size, std::string d) {
    SlotDecl s = bufferOut(std::move(n), size, std::move(d));
    s.dir = SlotDir::Internal;
    return s;
  }
  static SlotDecl counterOut(std::string n, std::string d) {
    return {std::move(n),         SlotDir::Output, ResourceKind::AtomicCounter, Format::Any, {},
            BufferSize::fixed(4), std::move(d)};
  }
};

// A GL object backing one or more slots. Planned first (kind, format, size, bytes), created on
// first use: scratch a frame never touches (the multisampled target of a frame with nothing
// sharp) takes no memory.
struct Resource {
  ResourceKind kind = ResourceKind::Texture2D;
  Format format = Format::Any;
  int width = 0;
  int height = 0;
  int levels = 1;
  int samples = 1;
  size_t bytes = 0;  // what its slot holds
  // The GL object's bytes: `bytes`, or more where buffers sized as they run share the object,
  // which keeps the larger storage (keepsLarger) rather than being made again each frame.
  size_t allocated = 0;
  bool keepsLarger = false;
  // Where set, this texture is a view in its own format of that one's storage (made with it).
  Resource* viewOf = nullptr;
  // This run, where its producer knows it on the CPU: every texel's alpha (a layer nothing
  // reached: 0; an image resolved whole in its own pixels: 1), which a reader may take without
  // reading the texture. Forgotten before each pass that writes it runs.
  std::optional<float> uniformAlpha;
  GlTexture texture;
  GlBuffer buffer;

  bool created() const { return texture.id() != 0 || buffer.id() != 0; }
  GLuint id() const { return kind == ResourceKind::Texture2D ? texture.id() : buffer.id(); }
};

// The index of the slot `name` of direction `dir` in `slots`, -1 where there is none.
int slotIndex(const std::vector<SlotDecl>& slots, const std::string& name, SlotDir dir);
// A texture's bytes: every mip level (`levels` 0: the full chain) and every sample.
size_t textureBytes(Format format, int width, int height, int levels = 1, int samples = 1);
// Planned, not yet created (createPlanned makes the GL object; for a view, its storage's
// object first).
Resource planTextureResource(Format format, int width, int height, int levels = 1, int samples = 1);
Resource planBufferResource(ResourceKind kind, size_t bytes);
void createPlanned(Resource& resource);
// Planned and created.
Resource createTextureResource(Format format, int width, int height, int levels = 1,
                               int samples = 1);
Resource createBufferResource(ResourceKind kind, size_t bytes);
// Replaces a buffer's storage (contents are lost) with one of `bytes`; 0 releases it. Where the
// object keepsLarger and its storage holds `bytes`, the storage stays (its contents too) and
// only `bytes` changes: a shared object is as large as the most any of its slots asked for.
void resizeBufferResource(Resource& resource, size_t bytes);
// Replaces a texture's storage (contents are lost) with one `size` large, where it differs;
// 0×0 releases it.
void resizeTextureResource(Resource& resource, glm::ivec2 size);

}  // namespace dof
