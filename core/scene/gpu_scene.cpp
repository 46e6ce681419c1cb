#include "scene/gpu_scene.h"

#include <cmath>
#include <glm/gtc/type_ptr.hpp>

#include "image/image_io.h"

namespace dof {
namespace {

constexpr int kMaxLights = 8;

GlTexture uploadRGBA8(int w, int h, const uint8_t* pixels, bool mipmaps, bool srgb = false) {
  const int levels = mipmaps ? 1 + static_cast<int>(std::floor(std::log2(std::max(w, h)))) : 1;
  GlTexture t = createTexture2D(srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, w, h, levels);
  glTextureSubImage2D(t.id(), 0, 0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  if (mipmaps) glTextureParameteri(t.id(), GL_TEXTURE_WRAP_S, GL_REPEAT);
  if (mipmaps) glTextureParameteri(t.id(), GL_TEXTURE_WRAP_T, GL_REPEAT);
  if (mipmaps) glGenerateTextureMipmap(t.id());
  return t;
}

}  // namespace

GpuScene::GpuScene(const Scene& scene, const Background& background)
    : scene_(scene), background_(background) {
  GLuint vao = 0;
  glCreateVertexArrays(1, &vao);
  vao_ = GlVertexArray(vao);
  vertices_ = createBuffer(std::max<size_t>(1, scene.vertices.size()) * sizeof(Vertex),
                           scene.vertices.empty() ? nullptr : scene.vertices.data());
  indices_ = createBuffer(std::max<size_t>(1, scene.indices.size()) * sizeof(uint32_t),
                          scene.indices.empty() ? nullptr : scene.indices.data());
  glVertexArrayVertexBuffer(vao, 0, vertices_.id(), 0, sizeof(Vertex));
  glVertexArrayElementBuffer(vao, indices_.id());
  const GLuint offsets[4] = {offsetof(Vertex, position), offsetof(Vertex, normal),
                             offsetof(Vertex, uv), offsetof(Vertex, tangent)};
  const GLint sizes[4] = {3, 3, 2, 4};
  for (GLuint a = 0; a < 4; ++a) {
    glEnableVertexArrayAttrib(vao, a);
    glVertexArrayAttribFormat(vao, a, sizes[a], GL_FLOAT, GL_FALSE, offsets[a]);
    glVertexArrayAttribBinding(vao, a, 0);
  }
  std::vector<bool> asSrgb(scene.images.size(), false), asLinear(scene.images.size(), false);
  auto mark = [](std::vector<bool>& uses, int image) {
    if (image >= 0 && static_cast<size_t>(image) < uses.size()) uses[image] = true;
  };
  for (const Material& m : scene.materials) {
    mark(asSrgb, m.baseColorTexture);
    mark(asSrgb, m.emissiveTexture);
    mark(asLinear, m.normalTexture);
  }
  linearTextures_.resize(scene.images.size());
  srgbTextures_.resize(scene.images.size());
  for (size_t i = 0; i < scene.images.size(); ++i) {
    const ImageRGBA8& img = scene.images[i];
    if (img.pixels.empty()) continue;
    if (asLinear[i])
      linearTextures_[i] = uploadRGBA8(img.width, img.height, img.pixels.data(), true);
    if (asSrgb[i])
      srgbTextures_[i] = uploadRGBA8(img.width, img.height, img.pixels.data(), true, true);
  }
  const uint8_t white[4] = {255, 255, 255, 255}, flat[4] = {128, 128, 255, 255};
  white_ = uploadRGBA8(1, 1, white, false);
  flatNormal_ = uploadRGBA8(1, 1, flat, false);
  if (!background.environmentPath.empty()) {
    const ImageF env = readImage(background.environmentPath);
    environment_ = createTexture2D(GL_RGBA32F, env.width, env.height);
    // ImageF is top-down; flip so v = 1 is the top of the sky in GL's bottom-up convention.
    std::vector<float> flipped(env.rgba.size());
    const size_t row = static_cast<size_t>(env.width) * 4;
    for (int y = 0; y < env.height; ++y)
      std::copy_n(&env.rgba[static_cast<size_t>(env.height - 1 - y) * row], row, &flipped[y * row]);
    glTextureSubImage2D(environment_.id(), 0, 0, 0, env.width, env.height, GL_RGBA, GL_FLOAT,
                        flipped.data());
    glTextureParameteri(environment_.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(environment_.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(environment_.id(), GL_TEXTURE_WRAP_S, GL_REPEAT);
  }
}

void GpuScene::setViewUniforms(GLuint program, const ViewUniforms& view) const {
  auto loc = [&](const char* name) { return glGetUniformLocation(program, name); };
  glProgramUniformMatrix4fv(program, loc("u_view"), 1, GL_FALSE, glm::value_ptr(view.view));
  glProgramUniformMatrix4fv(program, loc("u_projection"), 1, GL_FALSE,
                            glm::value_ptr(view.projection));
  glProgramUniform3fv(program, loc("u_cameraPosition"), 1, glm::value_ptr(view.cameraPosition));
  glProgramUniform1f(program, loc("u_exposure"), view.exposure);
  glProgramUniform1f(program, loc("u_textureLodBias"), view.textureLodBias);
  glProgramUniform3fv(program, loc("u_backgroundColor"), 1, glm::value_ptr(background_.color));
  const int count = std::min<int>(kMaxLights, static_cast<int>(scene_.lights.size()));
  glProgramUniform1i(program, loc("u_lightCount"), count);
  for (int i = 0; i < count; ++i) {
    const Light& l = scene_.lights[i];
    const std::string at = "u_lights[" + std::to_string(i) + "].";
    glProgramUniform1i(program, loc((at + "type").c_str()), l.type == Light::Type::Point ? 1 : 0);
    glProgramUniform3fv(program, loc((at + "color").c_str()), 1, glm::value_ptr(l.color));
    glProgramUniform3fv(program, loc((at + "position").c_str()), 1, glm::value_ptr(l.position));
    glProgramUniform3fv(program, loc((at + "direction").c_str()), 1, glm::value_ptr(l.direction));
  }
}

const GpuScene::MaterialLocations& GpuScene::locations(GLuint program) const {
  auto it = locations_.find(program);
  if (it != locations_.end()) return it->second;
  auto loc = [&](const char* name) { return glGetUniformLocation(program, name); };
  return locations_[program] = {
             loc("u_baseColor"),        loc("u_emissive"),          loc("u_unlit"),
             loc("u_alphaMode"),        loc("u_alphaCutoff"),       loc("u_hasBaseTexture"),
             loc("u_hasNormalTexture"), loc("u_hasEmissiveTexture")};
}

GLuint GpuScene::textureOr(int image, bool srgb, GLuint fallback) const {
  const std::vector<GlTexture>& textures = srgb ? srgbTextures_ : linearTextures_;
  if (image < 0 || static_cast<size_t>(image) >= textures.size() || !textures[image].id())
    return fallback;
  return textures[image].id();
}

void GpuScene::draw(GLuint program) const {
  if (scene_.draws.empty()) return;
  glUseProgram(program);
  glBindVertexArray(vao_.id());
  const MaterialLocations& l = locations(program);
  for (const DrawRange& d : scene_.draws) {
    const Material& m = scene_.materials[d.material];
    glProgramUniform4fv(program, l.baseColor, 1, glm::value_ptr(m.baseColor));
    glProgramUniform3fv(program, l.emissive, 1, glm::value_ptr(m.emissive));
    glProgramUniform1i(program, l.unlit, m.unlit);
    glProgramUniform1i(program, l.alphaMode, static_cast<int>(m.alphaMode));
    glProgramUniform1f(program, l.alphaCutoff, m.alphaCutoff);
    glProgramUniform1i(program, l.hasBase, m.baseColorTexture >= 0);
    glProgramUniform1i(program, l.hasNormal, m.normalTexture >= 0);
    glProgramUniform1i(program, l.hasEmissive, m.emissiveTexture >= 0);
    const GLuint units[3] = {textureOr(m.baseColorTexture, true, white_.id()),
                             textureOr(m.normalTexture, false, flatNormal_.id()),
                             textureOr(m.emissiveTexture, true, white_.id())};
    glBindTextures(0, 3, units);
    if (m.doubleSided)
      glDisable(GL_CULL_FACE);
    else
      glEnable(GL_CULL_FACE);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(d.indexCount), GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(static_cast<uintptr_t>(d.firstIndex) * 4));
  }
  glDisable(GL_CULL_FACE);
  glBindVertexArray(0);
}

void GpuScene::drawEnvironment(GLuint program, const ViewUniforms& view) const {
  if (!hasEnvironment()) return;
  glUseProgram(program);
  glProgramUniformMatrix4fv(program, glGetUniformLocation(program, "u_inverseViewProjection"), 1,
                            GL_FALSE, glm::value_ptr(directionUnprojection(view)));
  glProgramUniform1f(program, glGetUniformLocation(program, "u_exposure"), view.exposure);
  glBindTextureUnit(0, environment_.id());
  GLboolean depthMask = GL_TRUE;
  glGetBooleanv(GL_DEPTH_WRITEMASK, &depthMask);
  glDepthMask(GL_FALSE);
  drawFullscreenTriangle();
  glDepthMask(depthMask);
}

}  // namespace dof

namespace dof {
ViewUniforms viewUniformsFor(const Camera& camera, glm::ivec2 size) {
  ViewUniforms v;
  v.view = glm::mat4(viewMatrix(camera));
  v.projection = glm::mat4(projectionMatrix(camera, static_cast<double>(size.x) / size.y));
  v.cameraPosition = glm::vec3(camera.position);
  v.exposure = static_cast<float>(std::exp2(camera.exposureEv));
  return v;
}
}  // namespace dof

namespace dof {
glm::mat4 directionUnprojection(const ViewUniforms& view) {
  return glm::inverse(view.projection * glm::mat4(glm::mat3(view.view)));
}
}  // namespace dof
