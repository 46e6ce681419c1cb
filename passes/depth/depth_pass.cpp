// depth: the scene's planar view depth in metres (r32f, kSkyDepth where nothing is) and its
// reversed-Z depth buffer.
#include "graph/registry.h"
#include "lens/lens_uniforms.h"
#include "scene/gpu_scene.h"

namespace dof {
namespace {

class DepthPass : public Pass {
 public:
  std::vector<SlotDecl> slots() const override {
    return {SlotDecl::textureOut("linear_depth", Format::R32F, "planar view depth, metres"),
            SlotDecl::textureOut("depth", Format::Depth32F, "reversed-Z depth buffer")};
  }

  void execute(PassContext& ctx) override {
    const glm::ivec2 size = ctx.outputSize();
    const RenderTarget target({ctx.resource("linear_depth").id()}, ctx.resource("depth").id(),
                              size.x, size.y);
    const float sky = kSkyDepth, far = 0.0f;
    glClearNamedFramebufferfv(target.id(), GL_COLOR, 0, &sky);
    glClearNamedFramebufferfv(target.id(), GL_DEPTH, 0, &far);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER);
    const GLuint program = ctx.program({"include/scene.vert", "depth/linear_depth.frag"});
    ctx.scene().setViewUniforms(program, viewUniformsFor(ctx.camera(), size));
    ctx.scene().draw(program, Surfaces::Opaque);  // a glass hides nothing behind it
    glDisable(GL_DEPTH_TEST);
  }
};

PassType makeDepthPassType() {
  return {.name = "depth",
          .doc = "linear view depth (r32f) and the depth buffer of the scene",
          .params = {},
          .create = [](const ParamValues&) { return std::make_unique<DepthPass>(); }};
}

}  // namespace
DOFGRAPH_REGISTER_PASS(makeDepthPassType);
}  // namespace dof
