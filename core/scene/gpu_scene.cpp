#include "scene/gpu_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/gtc/type_ptr.hpp>

#include "image/image_io.h"

namespace dof {
namespace {

constexpr int kMaxLights = 8;
constexpr int kBrdfTableSize = 32;
constexpr int kTextureUnits[5] = {0, 1, 2, 6, 7};  // base, normal, emissive, metal-rough, occlusion

GlTexture uploadRGBA8(int w, int h, const uint8_t* pixels, bool mipmaps, bool srgb = false) {
  const int levels = mipmaps ? mipLevelCount(w, h) : 1;
  GlTexture t = createTexture2D(srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, w, h, levels);
  glTextureSubImage2D(t.id(), 0, 0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  if (mipmaps) glTextureParameteri(t.id(), GL_TEXTURE_WRAP_S, GL_REPEAT);
  if (mipmaps) glTextureParameteri(t.id(), GL_TEXTURE_WRAP_T, GL_REPEAT);
  if (mipmaps) glGenerateTextureMipmap(t.id());
  return t;
}

}  // namespace

GpuScene::GpuScene(const Scene& scene, const Background& background, ShaderLibrary& shaders)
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
    mark(asSrgb, m.baseColorTexture.image);
    mark(asSrgb, m.emissiveTexture.image);
    mark(asLinear, m.normalTexture.image);
    mark(asLinear, m.metallicRoughnessTexture.image);
    mark(asLinear, m.occlusionTexture.image);
  }
  drawCentres_.resize(scene.draws.size());
  for (size_t i = 0; i < scene.draws.size(); ++i) {
    const DrawRange& d = scene.draws[i];
    if (!scene.materials[d.material].translucent() || d.indexCount == 0) continue;
    glm::dvec3 sum(0.0);
    for (uint32_t t = 0; t < d.indexCount; t += 3) {
      translucentTriangles_.push_back({d.firstIndex + t, uint32_t(i)});
      for (int k = 0; k < 3; ++k)
        sum += glm::dvec3(scene.vertices[scene.indices[d.firstIndex + t + k]].position);
    }
    drawCentres_[i] = glm::vec3(sum / double(d.indexCount));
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
    environment_ =
        createTexture2D(GL_RGBA32F, env.width, env.height, mipLevelCount(env.width, env.height));
    // ImageF is top-down; flip so v = 1 is the top of the sky in GL's bottom-up convention.
    std::vector<float> flipped(env.rgba.size());
    const size_t row = static_cast<size_t>(env.width) * 4;
    for (int y = 0; y < env.height; ++y)
      std::copy_n(&env.rgba[static_cast<size_t>(env.height - 1 - y) * row], row, &flipped[y * row]);
    glTextureSubImage2D(environment_.id(), 0, 0, 0, env.width, env.height, GL_RGBA, GL_FLOAT,
                        flipped.data());
    glGenerateTextureMipmap(environment_.id());
    glTextureParameteri(environment_.id(), GL_TEXTURE_WRAP_S, GL_REPEAT);
    environmentLight_ =
        environmentLightFor(background.environmentPath, env, environment_.id(), shaders);
  }
  static const std::vector<glm::vec2> table = splitSumBrdfTable(kBrdfTableSize);
  brdfTable_ = createTexture2D(GL_RG32F, kBrdfTableSize, kBrdfTableSize);
  glTextureSubImage2D(brdfTable_.id(), 0, 0, 0, kBrdfTableSize, kBrdfTableSize, GL_RG, GL_FLOAT,
                      table.data());
  glTextureParameteri(brdfTable_.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(brdfTable_.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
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
  glProgramUniform1i(program, loc("u_hasEnvironmentLight"), environmentLight_.specularLevels > 0);
  glProgramUniform3fv(program, loc("u_irradianceSh"), 9,
                      glm::value_ptr(environmentLight_.irradiance[0]));
  glProgramUniform1f(program, loc("u_specularLevels"), float(environmentLight_.specularLevels));
  for (int i = 0; i < count; ++i) {
    const Light& l = scene_.lights[i];
    const std::string at = "u_lights[" + std::to_string(i) + "].";
    glProgramUniform1i(program, loc((at + "type").c_str()), static_cast<int>(l.type));
    glProgramUniform3fv(program, loc((at + "color").c_str()), 1, glm::value_ptr(l.color));
    glProgramUniform3fv(program, loc((at + "position").c_str()), 1, glm::value_ptr(l.position));
    glProgramUniform3fv(program, loc((at + "direction").c_str()), 1, glm::value_ptr(l.direction));
    glProgramUniform1f(program, loc((at + "range").c_str()), l.range);
    // The cone's smooth edge, as KHR_lights_punctual writes it.
    const float cosOuter = std::cos(l.outerConeRad);
    const float scale = 1.0f / std::max(1e-3f, std::cos(l.innerConeRad) - cosOuter);
    glProgramUniform1f(program, loc((at + "spotScale").c_str()), scale);
    glProgramUniform1f(program, loc((at + "spotOffset").c_str()), -cosOuter * scale);
  }
}

const GpuScene::MaterialLocations& GpuScene::locations(GLuint program) const {
  auto it = locations_.find(program);
  if (it != locations_.end()) return it->second;
  auto loc = [&](const char* name) { return glGetUniformLocation(program, name); };
  return locations_[program] = {loc("u_baseColor"),           loc("u_metallic"),
                                loc("u_roughness"),           loc("u_normalScale"),
                                loc("u_occlusionStrength"),   loc("u_emissive"),
                                loc("u_transmission"),        loc("u_unlit"),
                                loc("u_alphaMode"),           loc("u_alphaCutoff"),
                                loc("u_hasBaseTexture"),      loc("u_hasNormalTexture"),
                                loc("u_hasEmissiveTexture"),  loc("u_hasMetallicRoughnessTexture"),
                                loc("u_hasOcclusionTexture"), loc("u_uvTransforms")};
}

GLuint GpuScene::textureOr(const TextureRef& texture, bool srgb, GLuint fallback) const {
  const std::vector<GlTexture>& textures = srgb ? srgbTextures_ : linearTextures_;
  const int image = texture.image;
  if (image < 0 || static_cast<size_t>(image) >= textures.size() || !textures[image].id())
    return fallback;
  return textures[image].id();
}

void GpuScene::setMaterial(GLuint program, const Material& m) const {
  const MaterialLocations& l = locations(program);
  glProgramUniform4fv(program, l.baseColor, 1, glm::value_ptr(m.baseColor));
  glProgramUniform1f(program, l.metallic, m.metallic);
  glProgramUniform1f(program, l.roughness, m.roughness);
  glProgramUniform1f(program, l.normalScale, m.normalScale);
  glProgramUniform1f(program, l.occlusionStrength, m.occlusionStrength);
  glProgramUniform3fv(program, l.emissive, 1, glm::value_ptr(m.emissive));
  glProgramUniform1f(program, l.transmission, m.transmission);
  glProgramUniform1i(program, l.unlit, m.unlit);
  glProgramUniform1i(program, l.alphaMode, static_cast<int>(m.alphaMode));
  glProgramUniform1f(program, l.alphaCutoff, m.alphaCutoff);
  glProgramUniform1i(program, l.hasBase, m.baseColorTexture.present());
  glProgramUniform1i(program, l.hasNormal, m.normalTexture.present());
  glProgramUniform1i(program, l.hasEmissive, m.emissiveTexture.present());
  glProgramUniform1i(program, l.hasMetallicRoughness, m.metallicRoughnessTexture.present());
  glProgramUniform1i(program, l.hasOcclusion, m.occlusionTexture.present());
  const TextureRef* refs[5] = {&m.baseColorTexture, &m.normalTexture, &m.emissiveTexture,
                               &m.metallicRoughnessTexture, &m.occlusionTexture};
  glm::mat3 transforms[5];
  for (int i = 0; i < 5; ++i) transforms[i] = refs[i]->uvTransform;
  glProgramUniformMatrix3fv(program, l.uvTransforms, 5, GL_FALSE, glm::value_ptr(transforms[0]));
  const GLuint units[5] = {textureOr(m.baseColorTexture, true, white_.id()),
                           textureOr(m.normalTexture, false, flatNormal_.id()),
                           textureOr(m.emissiveTexture, true, white_.id()),
                           textureOr(m.metallicRoughnessTexture, false, white_.id()),
                           textureOr(m.occlusionTexture, false, white_.id())};
  for (int i = 0; i < 5; ++i) glBindTextureUnit(kTextureUnits[i], units[i]);
}

void GpuScene::drawRange(uint32_t firstIndex, uint32_t indexCount, bool doubleSided) const {
  if (doubleSided)
    glDisable(GL_CULL_FACE);
  else
    glEnable(GL_CULL_FACE);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indexCount), GL_UNSIGNED_INT,
                 reinterpret_cast<const void*>(static_cast<uintptr_t>(firstIndex) * 4));
}

void GpuScene::sortTranslucent(glm::vec3 eye) const {
  const glm::vec3 centre = (scene_.boundsMin + scene_.boundsMax) * 0.5f;
  if (sorted_ && glm::length(eye - sortedEye_) <= 0.05f * glm::length(centre - sortedEye_)) return;
  struct Key {
    float draw, triangle;  // negated squared distances: the farthest first
    size_t t;
    bool operator<(const Key& o) const {
      return draw != o.draw           ? draw < o.draw
             : triangle != o.triangle ? triangle < o.triangle
                                      : t < o.t;
    }
  };
  auto far = [&](glm::vec3 p) { return -glm::dot(p - eye, p - eye); };
  std::vector<Key> order(translucentTriangles_.size());
  for (size_t t = 0; t < order.size(); ++t) {
    const TranslucentTriangle& tri = translucentTriangles_[t];
    const uint32_t* corner = &scene_.indices[tri.firstIndex];
    const glm::vec3 c = (scene_.vertices[corner[0]].position + scene_.vertices[corner[1]].position +
                         scene_.vertices[corner[2]].position) /
                        3.0f;
    order[t] = {far(drawCentres_[tri.draw]), far(c), t};
  }
  std::sort(order.begin(), order.end());
  std::vector<uint32_t> indices;
  indices.reserve(order.size() * 3);
  sortedRuns_.clear();
  uint32_t runDraw = UINT32_MAX;
  for (const Key& key : order) {
    const TranslucentTriangle& tri = translucentTriangles_[key.t];
    if (tri.draw != runDraw)
      sortedRuns_.push_back({uint32_t(indices.size()), 0, scene_.draws[tri.draw].material});
    runDraw = tri.draw;
    for (int k = 0; k < 3; ++k) indices.push_back(scene_.indices[tri.firstIndex + k]);
    sortedRuns_.back().indexCount += 3;
  }
  sortedIndices_ = createBuffer(indices.size() * sizeof(uint32_t), indices.data());
  sortedEye_ = eye;
  sorted_ = true;
}

void GpuScene::draw(GLuint program, Surfaces which, glm::vec3 eye) const {
  if (scene_.draws.empty()) return;
  glUseProgram(program);
  glBindVertexArray(vao_.id());
  glBindTextureUnit(
      8, environmentLight_.specular.id() ? environmentLight_.specular.id() : white_.id());
  glBindTextureUnit(9, brdfTable_.id());
  if (which != Surfaces::Translucent)
    for (const DrawRange& d : scene_.draws) {
      const Material& m = scene_.materials[d.material];
      if (which == Surfaces::Opaque && m.translucent()) continue;
      setMaterial(program, m);
      drawRange(d.firstIndex, d.indexCount, m.doubleSided);
    }
  if (which == Surfaces::Translucent && hasTranslucent()) {
    sortTranslucent(eye);
    glVertexArrayElementBuffer(vao_.id(), sortedIndices_.id());
    for (const TranslucentRun& run : sortedRuns_) {
      const Material& m = scene_.materials[run.material];
      setMaterial(program, m);
      drawRange(run.firstIndex, run.indexCount, m.doubleSided);
    }
    glVertexArrayElementBuffer(vao_.id(), indices_.id());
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
  v.exposure = static_cast<float>(camera.exposureScale());
  return v;
}
}  // namespace dof

namespace dof {
glm::mat4 directionUnprojection(const ViewUniforms& view) {
  return glm::inverse(view.projection * glm::mat4(glm::mat3(view.view)));
}
}  // namespace dof
