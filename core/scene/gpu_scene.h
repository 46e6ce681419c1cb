#pragma once
// A scene on the GPU: geometry, material textures, lights and the background, drawn the same
// way by every pass that renders the scene (forward, depth, PPLL build, accumulation).
#include <glm/glm.hpp>
#include <map>
#include <vector>

#include "gl/gl.h"
#include "scene/scene.h"
#include "scene/view_settings.h"

namespace dof {

struct ViewUniforms {
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};
  glm::vec3 cameraPosition{0.0f};
  float exposure = 1.0f;  // 2^exposure_ev
  // Added to every texture lookup's level of detail: negative where many jittered samples a
  // pixel already integrate its footprint (the mip filter must not blur it a second time).
  float textureLodBias = 0.0f;
};

class GpuScene {
 public:
  GpuScene(const Scene& scene, const Background& background);

  const Scene& scene() const { return scene_; }
  const Background& background() const { return background_; }
  bool hasEnvironment() const { return environment_.id() != 0; }
  GLuint environmentTexture() const { return environment_.id(); }

  // Sets the view, light and background uniforms a scene program reads
  // (shaders/include/scene.glsl).
  void setViewUniforms(GLuint program, const ViewUniforms& view) const;
  // Draws every triangle with its material's uniforms and textures (units 0 base colour,
  // 1 normal, 2 emissive). Back faces are culled unless the material is double-sided.
  void draw(GLuint program) const;
  // Fills the bound framebuffer's background with `program` (include/fullscreen.vert and
  // include/environment.frag): the environment at infinity where there is one (depth
  // untouched), else nothing: callers clear to color.
  void drawEnvironment(GLuint program, const ViewUniforms& view) const;

 private:
  struct MaterialLocations {
    GLint baseColor, emissive, unlit, alphaMode, alphaCutoff, hasBase, hasNormal, hasEmissive;
  };
  const MaterialLocations& locations(GLuint program) const;
  // The image as the colour space its use wants (sRGB: base colour, emissive), or `fallback`.
  GLuint textureOr(int image, bool srgb, GLuint fallback) const;

  const Scene& scene_;
  Background background_;
  GlVertexArray vao_;
  GlBuffer vertices_;
  GlBuffer indices_;
  // Per scene image, mipmapped, uploaded in each colour space a material uses it in: sRGB ones
  // decode before filtering and mipmapping, so both average light, not encoded values.
  std::vector<GlTexture> linearTextures_, srgbTextures_;
  GlTexture white_;
  GlTexture flatNormal_;
  GlTexture environment_;
  mutable std::map<GLuint, MaterialLocations> locations_;
};

}  // namespace dof

namespace dof {
// The view of a camera rendering a `size` image through its centre of projection.
ViewUniforms viewUniformsFor(const Camera& camera, glm::ivec2 size);
// Maps clip-space positions to world-space view directions (translation dropped): how the
// background shaders find the direction to look the environment up in.
glm::mat4 directionUnprojection(const ViewUniforms& view);
}  // namespace dof
