#pragma once
// The HDR environment as a light source, split-sum style: diffuse irradiance as nine spherical
// harmonics, specular radiance pre-filtered by GGX roughness into an equirectangular mip chain
// (level k holds roughness k / (levels − 1)), and the BRDF's scale and bias table. Computed once
// per environment file and kept for the process: the viewer's reloads and a bench's many
// configurations upload it again without filtering it again.
#include <array>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "gl/gl.h"
#include "gl/shader.h"
#include "image/image_io.h"

namespace dof {

// Coefficients already convolved with the cosine lobe and divided by π: the sum over the basis
// at a normal is the radiance a white Lambertian surface with that normal reflects.
using IrradianceSh = std::array<glm::vec3, 9>;

IrradianceSh irradianceSh(const ImageF& equirect);
// The nine basis functions at a unit direction (the order shaders/include/scene.glsl sums in).
std::array<float, 9> shBasis(glm::vec3 d);

// ∫ f·cos over the hemisphere for F0 = 1 split into F0·scale + bias (Karis 2013), at
// (n·v, roughness) on a size × size grid, row-major by roughness; red scale, green bias.
std::vector<glm::vec2> splitSumBrdfTable(int size);

struct EnvironmentLight {
  IrradianceSh irradiance{};
  GlTexture specular;  // RGBA16F, equirectangular, mip level k: roughness k / (levels − 1)
  int specularLevels = 0;
};

// `source` is the environment on the GPU (GL_RGBA32F, bottom-up, with its mip chain); `image`
// the same pixels on the CPU.
EnvironmentLight environmentLightFor(const std::string& path, const ImageF& image, GLuint source,
                                     ShaderLibrary& shaders);

}  // namespace dof
