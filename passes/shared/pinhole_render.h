#pragma once
// One pinhole render of the scene, shaded as `forward` shades it: what the forward pass makes
// once and the accumulation pass once per lens sample.
#include <string>

#include "graph/pass.h"
#include "lens/lens_uniforms.h"
#include "scene/gpu_scene.h"

namespace dof {

// The part of the image a target holds: `extent` texels from `origin` (the whole image where
// the extent is 0).
struct PinholeTile {
  glm::ivec2 origin{0, 0};
  glm::ivec2 extent{0, 0};
  // Where not 0, an r32ui texture of the image's pixels from `edgesLo`, one where one is drawn
  // and zero where it is not (forward's edge pixels, drawn again `edgeFactor` times finer).
  GLuint edges = 0;
  int edgeFactor = 1;
  glm::ivec2 edgesLo{0, 0};
};

// Clears `color` to the background and `depth` to the far plane, draws the environment at
// infinity and then the scene with shaders/forward/shade.frag: the opaque surfaces, then the
// translucent ones far to near, each letting its transmittance of what is behind through. `color`
// and `depth` are GL textures holding `tile` of an image of `size` (the pass' output size
// where it is 0): the viewport is the whole image, moved by the tile's origin, so a tile's
// texels are the image's.
inline void renderPinhole(PassContext& ctx, const ViewUniforms& view, GLuint color, GLuint depth,
                          glm::ivec2 size = {0, 0}, PinholeTile tile = {}) {
  if (size.x == 0) size = ctx.outputSize();
  if (tile.extent.x == 0) tile.extent = size;
  GpuScene& scene = ctx.scene();
  const RenderTarget target({color}, depth, tile.extent.x, tile.extent.y);
  glViewport(-tile.origin.x, -tile.origin.y, size.x, size.y);
  const glm::vec3 bg = scene.background().color * view.exposure;
  const float clearColor[4] = {bg.r, bg.g, bg.b, 1.0f};
  const float clearDepth = 0.0f;  // reversed Z: 0 is the far plane
  glClearNamedFramebufferfv(target.id(), GL_COLOR, 0, clearColor);
  glClearNamedFramebufferfv(target.id(), GL_DEPTH, 0, &clearDepth);
  const std::string only = tile.edges ? "#define EDGES_ONLY\n" : "";
  auto limitToEdges = [&](GLuint program) {
    if (!tile.edges) return;
    glProgramUniform2i(program, glGetUniformLocation(program, "u_edgeOrigin"), tile.origin.x,
                       tile.origin.y);
    glProgramUniform1i(program, glGetUniformLocation(program, "u_edgeFactor"), tile.edgeFactor);
    glProgramUniform2i(program, glGetUniformLocation(program, "u_edgesLo"), tile.edgesLo.x,
                       tile.edgesLo.y);
    glBindTextureUnit(15, tile.edges);
  };
  if (scene.hasEnvironment()) {
    const GLuint sky = ctx.program({"include/fullscreen.vert", "include/environment.frag"}, only);
    limitToEdges(sky);
    scene.drawEnvironment(sky, view);
  }
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);
  const GLuint program = ctx.program({"include/scene.vert", "forward/shade.frag"}, only);
  limitToEdges(program);
  scene.setViewUniforms(program, view);
  glProgramUniform1f(program, glGetUniformLocation(program, "u_ambient"),
                     scene.background().ambient);
  scene.draw(program, Surfaces::Opaque);
  if (scene.hasTranslucent()) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_SRC1_COLOR);
    glDepthMask(GL_FALSE);
    scene.draw(program, Surfaces::Translucent, view.cameraPosition);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ZERO);  // GL's default: passes that blend set their own, or assume it
  }
  glDisable(GL_DEPTH_TEST);
}

}  // namespace dof
