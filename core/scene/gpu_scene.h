#pragma once
// A scene on the GPU: geometry, material textures, lights and the background, drawn the same
// way by every pass that renders the scene (forward, depth, PPLL build, accumulation).
#include <glm/glm.hpp>
#include <map>
#include <vector>

#include "gl/gl.h"
#include "gl/shader.h"
#include "scene/environment_light.h"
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

// Which surfaces a draw covers: depth-only passes draw the opaque ones (a glass does not hide
// what is behind it), the pinhole render draws the translucent ones after them, far to near.
enum class Surfaces { All, Opaque, Translucent };

class GpuScene {
 public:
  // `shaders` pre-filters the environment, once per file for the process.
  GpuScene(const Scene& scene, const Background& background, ShaderLibrary& shaders);

  const Scene& scene() const { return scene_; }
  const Background& background() const { return background_; }
  bool hasEnvironment() const { return environment_.id() != 0; }
  GLuint environmentTexture() const { return environment_.id(); }

  bool hasTranslucent() const { return !translucentTriangles_.empty(); }

  // Sets the view, light, environment-light and background uniforms a scene program reads
  // (shaders/include/scene.glsl).
  void setViewUniforms(GLuint program, const ViewUniforms& view) const;
  // Draws the surfaces asked for with their materials' uniforms and textures (units 0 base
  // colour, 1 normal, 2 emissive, 6 metallic-roughness, 7 occlusion; 8 and 9 the environment's
  // specular chain and the BRDF table). Back faces are culled unless the material is
  // double-sided. Translucent triangles go far to near from `eye`: object by object (by the
  // centre of each draw range, as engines sort), then triangle by triangle within one, sorted
  // again only when the eye has moved by more than a twentieth of its distance to them.
  void draw(GLuint program, Surfaces which = Surfaces::All, glm::vec3 eye = glm::vec3(0)) const;
  // Fills the bound framebuffer's background with `program` (include/fullscreen.vert and
  // include/environment.frag): the environment at infinity where there is one (depth
  // untouched), else nothing: callers clear to color.
  void drawEnvironment(GLuint program, const ViewUniforms& view) const;

 private:
  struct MaterialLocations {
    GLint baseColor, metallic, roughness, normalScale, occlusionStrength, emissive, transmission,
        unlit, alphaMode, alphaCutoff, hasBase, hasNormal, hasEmissive, hasMetallicRoughness,
        hasOcclusion, uvTransforms;
  };
  struct TranslucentRun {
    uint32_t firstIndex, indexCount;
    int material;
  };
  const MaterialLocations& locations(GLuint program) const;
  void setMaterial(GLuint program, const Material& m) const;
  void drawRange(uint32_t firstIndex, uint32_t indexCount, bool doubleSided) const;
  void sortTranslucent(glm::vec3 eye) const;
  // The image as the colour space its use wants (sRGB: base colour, emissive), or `fallback`.
  GLuint textureOr(const TextureRef& texture, bool srgb, GLuint fallback) const;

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
  EnvironmentLight environmentLight_;
  GlTexture brdfTable_;
  // Translucent triangles (first index of each, its draw range), the centre of each draw range,
  // and the index buffer their far-to-near order is drawn from.
  struct TranslucentTriangle {
    uint32_t firstIndex;
    uint32_t draw;
  };
  std::vector<TranslucentTriangle> translucentTriangles_;
  std::vector<glm::vec3> drawCentres_;
  mutable GlBuffer sortedIndices_;
  mutable std::vector<TranslucentRun> sortedRuns_;
  mutable glm::vec3 sortedEye_{0.0f};
  mutable bool sorted_ = false;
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
