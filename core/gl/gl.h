#pragma once
// OpenGL through libepoxy, and owning handles for the objects the project creates.
#include <epoxy/gl.h>

#include <algorithm>
#include <initializer_list>
#include <utility>

namespace dof {

template <void (*Delete)(GLuint)>
class GlHandle {
 public:
  GlHandle() = default;
  explicit GlHandle(GLuint id) : id_(id) {}
  GlHandle(GlHandle&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
  GlHandle& operator=(GlHandle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, 0);
    }
    return *this;
  }
  GlHandle(const GlHandle&) = delete;
  GlHandle& operator=(const GlHandle&) = delete;
  ~GlHandle() { reset(); }

  GLuint id() const { return id_; }
  void reset() {
    if (id_) Delete(id_);
    id_ = 0;
  }

 private:
  GLuint id_ = 0;
};

namespace gldelete {
inline void texture(GLuint id) {
  glDeleteTextures(1, &id);
}
inline void buffer(GLuint id) {
  glDeleteBuffers(1, &id);
}
inline void framebuffer(GLuint id) {
  glDeleteFramebuffers(1, &id);
}
inline void vertexArray(GLuint id) {
  glDeleteVertexArrays(1, &id);
}
inline void program(GLuint id) {
  glDeleteProgram(id);
}
inline void query(GLuint id) {
  glDeleteQueries(1, &id);
}
inline void sampler(GLuint id) {
  glDeleteSamplers(1, &id);
}
}  // namespace gldelete

using GlTexture = GlHandle<gldelete::texture>;
using GlBuffer = GlHandle<gldelete::buffer>;
using GlFramebuffer = GlHandle<gldelete::framebuffer>;
using GlVertexArray = GlHandle<gldelete::vertexArray>;
using GlProgram = GlHandle<gldelete::program>;
using GlQuery = GlHandle<gldelete::query>;
using GlSampler = GlHandle<gldelete::sampler>;

// Levels of a full mip chain down to 1×1.
inline int mipLevelCount(int width, int height) {
  int levels = 1;
  while ((std::max(width, height) >> levels) > 0) ++levels;
  return levels;
}

inline GlTexture createTexture2D(GLenum internalFormat, int width, int height, int levels = 1) {
  GLuint id = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &id);
  glTextureStorage2D(id, levels, internalFormat, width, height);
  glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST);
  glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, levels > 1 ? GL_LINEAR : GL_NEAREST);
  glTextureParameteri(id, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(id, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return GlTexture(id);
}

// A uniform's location in a program (−1 where the program has none of that name).
inline GLint uniformLocation(GLuint program, const char* name) {
  return glGetUniformLocation(program, name);
}

// Bilinear, clamped to the edge: reads a texture of another size without changing its own
// filtering (graph textures are shared between passes).
inline GlSampler createBilinearSampler() {
  GLuint id = 0;
  glCreateSamplers(1, &id);
  glSamplerParameteri(id, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glSamplerParameteri(id, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glSamplerParameteri(id, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glSamplerParameteri(id, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return GlSampler(id);
}
inline GlBuffer createBuffer(size_t bytes, const void* data = nullptr) {
  GLuint id = 0;
  glCreateBuffers(1, &id);
  glNamedBufferData(id, static_cast<GLsizeiptr>(bytes), data, GL_DYNAMIC_DRAW);
  return GlBuffer(id);
}

inline GlFramebuffer createFramebuffer() {
  GLuint id = 0;
  glCreateFramebuffers(1, &id);
  return GlFramebuffer(id);
}

// The core profile draws only with a vertex array bound, even one without attributes.
inline GlVertexArray createVertexArray() {
  GLuint id = 0;
  glCreateVertexArrays(1, &id);
  return GlVertexArray(id);
}

// Sums what is drawn into the target: dst + src (sprites, accumulated splats).
inline void enableAdditiveBlending() {
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  glBlendEquation(GL_FUNC_ADD);
}

// A framebuffer of the given colour textures (and depth texture, or 0) bound with a
// width × height viewport for the object's lifetime. With no attachments at all it is an
// empty framebuffer of that size (for passes that only write images and buffers).
class RenderTarget {
 public:
  RenderTarget(std::initializer_list<GLuint> colors, GLuint depth, int width, int height)
      : fbo_(createFramebuffer()) {
    GLenum buffers[8];
    GLsizei n = 0;
    for (GLuint c : colors) {
      glNamedFramebufferTexture(fbo_.id(), GL_COLOR_ATTACHMENT0 + n, c, 0);
      buffers[n] = GL_COLOR_ATTACHMENT0 + n;
      ++n;
    }
    glNamedFramebufferDrawBuffers(fbo_.id(), n, buffers);
    if (depth) glNamedFramebufferTexture(fbo_.id(), GL_DEPTH_ATTACHMENT, depth, 0);
    if (n == 0 && !depth) {
      glNamedFramebufferParameteri(fbo_.id(), GL_FRAMEBUFFER_DEFAULT_WIDTH, width);
      glNamedFramebufferParameteri(fbo_.id(), GL_FRAMEBUFFER_DEFAULT_HEIGHT, height);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
    glViewport(0, 0, width, height);
  }
  ~RenderTarget() { glBindFramebuffer(GL_FRAMEBUFFER, 0); }
  RenderTarget(const RenderTarget&) = delete;
  RenderTarget& operator=(const RenderTarget&) = delete;
  GLuint id() const { return fbo_.id(); }

 private:
  GlFramebuffer fbo_;
};

// Copies texture `from`'s colour into texture `to`, texel for texel over width × height, each
// in its own format (a blit, no shader); binds no framebuffer.
inline void copyColor(GLuint from, GLuint to, int width, int height) {
  const GlFramebuffer source = createFramebuffer(), target = createFramebuffer();
  glNamedFramebufferTexture(source.id(), GL_COLOR_ATTACHMENT0, from, 0);
  glNamedFramebufferTexture(target.id(), GL_COLOR_ATTACHMENT0, to, 0);
  glBlitNamedFramebuffer(source.id(), target.id(), 0, 0, width, height, 0, 0, width, height,
                         GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

// Runs a fragment shader once per pixel of the bound framebuffer: a single triangle covering
// the viewport, its vertices made in the vertex shader (shaders/include/fullscreen.vert). Inline so
// plugins use it without linking the core.
inline void drawFullscreenTriangle() {
  const GlVertexArray vao = createVertexArray();
  glBindVertexArray(vao.id());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
}

}  // namespace dof
