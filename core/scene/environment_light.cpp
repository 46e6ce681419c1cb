#include "scene/environment_light.h"

#include <cmath>
#include <filesystem>
#include <map>

namespace dof {
namespace {

constexpr float kPi = 3.14159265358979f;
// Roughness steps of the specular chain: enough that linear filtering between levels stays
// within the lobe's change, few enough that the smallest level still holds the sky's shape.
constexpr int kSpecularLevels = 6;
constexpr int kSpecularMaxWidth = 512;
constexpr int kSpecularSamples = 128;

// The equirectangular convention of shaders/include/environment.glsl, for v up.
glm::vec3 directionAt(float u, float v) {
  const float phi = (u - 0.5f) * 2.0f * kPi, theta = (v - 0.5f) * kPi;
  return {std::sin(phi) * std::cos(theta), std::sin(theta), -std::cos(phi) * std::cos(theta)};
}

glm::vec2 hammersley(uint32_t i, uint32_t n) {
  uint32_t bits = i;
  bits = (bits << 16u) | (bits >> 16u);
  bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
  bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
  bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
  bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
  return {float(i) / float(n), float(bits) * 2.3283064365386963e-10f};
}

struct CachedLight {
  std::filesystem::file_time_type written;
  IrradianceSh irradiance;
  int width = 0, height = 0;
  std::vector<std::vector<float>> levels;  // RGBA float, bottom-up
};

std::map<std::string, CachedLight>& cache() {
  static std::map<std::string, CachedLight> entries;
  return entries;
}

CachedLight filterOnGpu(const ImageF& image, GLuint source, ShaderLibrary& shaders) {
  CachedLight light;
  light.irradiance = irradianceSh(image);
  light.width = std::min(kSpecularMaxWidth, image.width);
  light.height = std::max(1, light.width / 2);
  const int levels = std::min(kSpecularLevels, mipLevelCount(light.width, light.height));
  GlTexture target = createTexture2D(GL_RGBA16F, light.width, light.height, levels);
  const GLuint program = shaders.program({"include/prefilter_environment.comp"});
  glUseProgram(program);
  glProgramUniform1i(program, uniformLocation(program, "u_sampleCount"), kSpecularSamples);
  glProgramUniform1f(program, uniformLocation(program, "u_sourceTexelSolidAngle"),
                     4.0f * kPi / (float(image.width) * float(image.height)));
  glProgramUniform1f(program, uniformLocation(program, "u_sourceLevelOfTarget"),
                     std::log2(float(image.width) / float(light.width)));
  glBindTextureUnit(0, source);
  for (int level = 0; level < levels; ++level) {
    const float roughness = levels > 1 ? float(level) / float(levels - 1) : 0.0f;
    glProgramUniform1f(program, uniformLocation(program, "u_roughness"), roughness);
    glBindImageTexture(0, target.id(), level, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    const int w = std::max(1, light.width >> level), h = std::max(1, light.height >> level);
    glDispatchCompute(GLuint((w + 7) / 8), GLuint((h + 7) / 8), 1);
  }
  glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT);
  for (int level = 0; level < levels; ++level) {
    const int w = std::max(1, light.width >> level), h = std::max(1, light.height >> level);
    std::vector<float> pixels(size_t(w) * h * 4);
    glGetTextureImage(target.id(), level, GL_RGBA, GL_FLOAT, GLsizei(pixels.size() * 4),
                      pixels.data());
    light.levels.push_back(std::move(pixels));
  }
  return light;
}

}  // namespace

std::array<float, 9> shBasis(glm::vec3 d) {
  return {0.282095f,
          0.488603f * d.y,
          0.488603f * d.z,
          0.488603f * d.x,
          1.092548f * d.x * d.y,
          1.092548f * d.y * d.z,
          0.315392f * (3.0f * d.z * d.z - 1.0f),
          1.092548f * d.x * d.z,
          0.546274f * (d.x * d.x - d.y * d.y)};
}

IrradianceSh irradianceSh(const ImageF& equirect) {
  std::array<glm::dvec3, 9> sum{};
  const double texel = (2.0 * kPi / equirect.width) * (kPi / equirect.height);
  for (int y = 0; y < equirect.height; ++y) {
    const float v = 1.0f - (float(y) + 0.5f) / float(equirect.height);  // rows are top-down
    const double solidAngle = texel * std::cos((v - 0.5) * kPi);
    for (int x = 0; x < equirect.width; ++x) {
      const float* p = equirect.at(x, y);
      const glm::dvec3 radiance(p[0], p[1], p[2]);
      const auto basis = shBasis(directionAt((float(x) + 0.5f) / float(equirect.width), v));
      for (int i = 0; i < 9; ++i) sum[i] += radiance * double(basis[i]) * solidAngle;
    }
  }
  // The cosine lobe's bands (π, 2π/3, π/4), over π for radiance.
  const double band[9] = {1.0, 2.0 / 3, 2.0 / 3, 2.0 / 3, 0.25, 0.25, 0.25, 0.25, 0.25};
  IrradianceSh out;
  for (int i = 0; i < 9; ++i) out[i] = glm::vec3(sum[i] * band[i]);
  return out;
}

std::vector<glm::vec2> splitSumBrdfTable(int size) {
  constexpr uint32_t kSamples = 512;
  std::vector<glm::vec2> table(size_t(size) * size);
  for (int j = 0; j < size; ++j) {
    const float roughness = (float(j) + 0.5f) / float(size), a = roughness * roughness;
    for (int i = 0; i < size; ++i) {
      const float nv = (float(i) + 0.5f) / float(size);
      const glm::vec3 v(std::sqrt(1.0f - nv * nv), 0.0f, nv);
      glm::vec2 sum(0.0f);
      for (uint32_t s = 0; s < kSamples; ++s) {
        const glm::vec2 xi = hammersley(s, kSamples);
        const float phi = 2.0f * kPi * xi.x;
        const float cosTheta = std::sqrt((1.0f - xi.y) / (1.0f + (a * a - 1.0f) * xi.y));
        const float sinTheta = std::sqrt(1.0f - cosTheta * cosTheta);
        const glm::vec3 h(sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta);
        const float vh = glm::dot(v, h);
        const glm::vec3 l = 2.0f * vh * h - v;
        const float nl = l.z, nh = h.z;
        if (nl <= 0.0f || vh <= 0.0f) continue;
        // Height-correlated Smith visibility, as the glTF specification's appendix gives it.
        const float a2 = a * a;
        const float vis = 0.5f / (nl * std::sqrt(nv * nv * (1.0f - a2) + a2) +
                                  nv * std::sqrt(nl * nl * (1.0f - a2) + a2));
        const float weight = vis * 4.0f * nl * vh / nh;
        const float fc = std::pow(1.0f - vh, 5.0f);
        sum += glm::vec2((1.0f - fc) * weight, fc * weight);
      }
      table[size_t(j) * size + i] = sum / float(kSamples);
    }
  }
  return table;
}

EnvironmentLight environmentLightFor(const std::string& path, const ImageF& image, GLuint source,
                                     ShaderLibrary& shaders) {
  std::error_code ignored;
  const auto written = std::filesystem::last_write_time(path, ignored);
  auto it = cache().find(path);
  if (it == cache().end() || it->second.written != written) {
    CachedLight light = filterOnGpu(image, source, shaders);
    light.written = written;
    it = cache().insert_or_assign(path, std::move(light)).first;
  }
  const CachedLight& c = it->second;
  EnvironmentLight out;
  out.irradiance = c.irradiance;
  out.specularLevels = int(c.levels.size());
  out.specular = createTexture2D(GL_RGBA16F, c.width, c.height, out.specularLevels);
  for (int level = 0; level < out.specularLevels; ++level)
    glTextureSubImage2D(out.specular.id(), level, 0, 0, std::max(1, c.width >> level),
                        std::max(1, c.height >> level), GL_RGBA, GL_FLOAT, c.levels[level].data());
  glTextureParameteri(out.specular.id(), GL_TEXTURE_WRAP_S, GL_REPEAT);
  return out;
}

}  // namespace dof
