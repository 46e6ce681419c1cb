#pragma once
// One pinhole render of the scene, shaded as `forward` shades it: what the forward pass makes
// once and the accumulation pass once per lens sample.
#include <string>

#include "graph/pass.h"
#include "lens/lens_uniforms.h"
#include "scene/gpu_scene.h"

namespace dof {

// Where a pinhole render also puts what is in focus: a texture as large as its colour, and the
// CoC under which a surface (or the sky) counts as in focus, pixels.
struct FocusTarget {
  GLuint texture = 0;
  float cocPx = 0.0f;
};

// Clears `color` to the background (and `depth` to the far plane), draws the environment at
// infinity and then the scene with shaders/forward/shade.frag: the opaque surfaces, then the
// translucent ones far to near, each letting its transmittance of what is behind through. `color`
// and `depth` are GL textures of `size` (the pass' output size where it is 0). With a `focus`
// texture, the opaque surfaces and the sky in focus go there too (radiance, 1), the rest as 0:
// multisampled, it resolves to each pixel's in-focus colour × coverage and coverage.
inline void renderPinhole(PassContext& ctx, const ViewUniforms& view, GLuint color, GLuint depth,
                          float ambient, glm::ivec2 size = {0, 0}, FocusTarget focus = {}) {
  if (size.x == 0) size = ctx.outputSize();
  GpuScene& scene = ctx.scene();
  const bool withFocus = focus.texture != 0;
  const RenderTarget target = withFocus
                                  ? RenderTarget({color, focus.texture}, depth, size.x, size.y)
                                  : RenderTarget({color}, depth, size.x, size.y);
  const glm::vec3 bg = scene.background().color * view.exposure;
  const float clearColor[4] = {bg.r, bg.g, bg.b, 1.0f};
  const float clearDepth = 0.0f;  // reversed Z: 0 is the far plane
  glClearNamedFramebufferfv(target.id(), GL_COLOR, 0, clearColor);
  glClearNamedFramebufferfv(target.id(), GL_DEPTH, 0, &clearDepth);
  const bool skyInFocus = withFocus && ctx.lens().cocPixelsAtInfinity() < focus.cocPx;
  const std::string defines = withFocus ? "#define FOCUS_OUTPUT" : "";
  if (withFocus) {
    const float none[4] = {0, 0, 0, 0};
    glClearNamedFramebufferfv(target.id(), GL_COLOR, 1, skyInFocus ? clearColor : none);
  }
  if (scene.hasEnvironment()) {
    const GLuint sky =
        ctx.program({"include/fullscreen.vert", "include/environment.frag"}, defines);
    glProgramUniform1i(sky, glGetUniformLocation(sky, "u_skyInFocus"), skyInFocus);
    scene.drawEnvironment(sky, view);
  }
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);
  const GLuint program = ctx.program({"include/scene.vert", "forward/shade.frag"}, defines);
  scene.setViewUniforms(program, view);
  glProgramUniform1f(program, glGetUniformLocation(program, "u_ambient"), ambient);
  if (withFocus) {
    setLensUniforms(program, ctx.lens(), 1e30);
    glProgramUniform1f(program, glGetUniformLocation(program, "u_focusCocPx"), focus.cocPx);
  }
  scene.draw(program, Surfaces::Opaque);
  if (scene.hasTranslucent()) {
    // Dual-source blending draws into one target only: the in-focus one keeps the opaque
    // surfaces (ppll_sort parts no pixel where translucent nodes are).
    const GLenum first[2] = {GL_COLOR_ATTACHMENT0, GL_NONE};
    if (withFocus) glNamedFramebufferDrawBuffers(target.id(), 2, first);
    const GLuint blended =
        withFocus ? ctx.program({"include/scene.vert", "forward/shade.frag"}) : program;
    if (withFocus) {
      scene.setViewUniforms(blended, view);
      glProgramUniform1f(blended, glGetUniformLocation(blended, "u_ambient"), ambient);
    }
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_SRC1_COLOR);
    glDepthMask(GL_FALSE);
    scene.draw(blended, Surfaces::Translucent, view.cameraPosition);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ZERO);  // GL's default: passes that blend set their own, or assume it
  }
  glDisable(GL_DEPTH_TEST);
}

}  // namespace dof
