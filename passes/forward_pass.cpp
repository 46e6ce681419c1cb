// forward: the pinhole render of the scene, shaded (Blinn-Phong, lights, ambient, emissive).
#include "gpu_scene.h"
#include "registry.h"

namespace dof {
namespace {

class ForwardPass : public Pass {
 public:
  explicit ForwardPass(const ParamValues& params)
      : ambient_(static_cast<float>(params.getFloat("ambient"))) {}

  std::vector<SlotDecl> slots() const override {
    return {
        SlotDecl::textureOut("color", Format::RGBA16F, "linear HDR radiance of the pinhole render"),
        SlotDecl::textureOut("depth", Format::Depth32F, "reversed-Z depth buffer")};
  }

  void execute(PassContext& ctx) override {
    const glm::ivec2 size = ctx.outputSize();
    GpuScene& scene = ctx.scene();
    const ViewUniforms view = viewUniformsFor(ctx.camera(), size);
    GlFramebuffer fbo = createFramebuffer();
    glNamedFramebufferTexture(fbo.id(), GL_COLOR_ATTACHMENT0, ctx.resource("color").id(), 0);
    glNamedFramebufferTexture(fbo.id(), GL_DEPTH_ATTACHMENT, ctx.resource("depth").id(), 0);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo.id());
    glViewport(0, 0, size.x, size.y);
    const glm::vec3 bg = scene.background().color * view.exposure;
    const float clearColor[4] = {bg.r, bg.g, bg.b, 1.0f};
    const float clearDepth = 0.0f;  // reversed Z: 0 is the far plane
    glClearNamedFramebufferfv(fbo.id(), GL_COLOR, 0, clearColor);
    glClearNamedFramebufferfv(fbo.id(), GL_DEPTH, 0, &clearDepth);
    scene.drawEnvironment(ctx, view);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER);
    const GLuint program = ctx.program({"scene.vert", "forward.frag"});
    scene.setViewUniforms(program, view);
    glProgramUniform1f(program, glGetUniformLocation(program, "u_ambient"), ambient_);
    scene.draw(program);
    glDisable(GL_DEPTH_TEST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }

 private:
  float ambient_;
};

PassType makeForwardPassType() {
  return {
      "forward",
      "pinhole render of the scene: Blinn-Phong with its lights, ambient, base colour, emissive",
      {{"ambient",
        ParamType::Float,
        0.08,
        0.0,
        10.0,
        {},
        "ambient light, as a fraction of the base colour"}},
      [](const ParamValues& p) { return std::make_unique<ForwardPass>(p); }};
}

}  // namespace
DOFGRAPH_REGISTER_PASS(makeForwardPassType);
}  // namespace dof
