// vignette: darkens the image toward its corners as a thin lens does (cos⁴ of the field
// angle), a plugin pass built outside dofgraph's tree (docs/adding_a_pass.md).
#include "graph/plugin_api.h"
#include "graph/registry.h"

namespace {

class VignettePass : public dof::Pass {
 public:
  explicit VignettePass(const dof::ParamValues& p)
      : strength_(static_cast<float>(p.getFloat("strength"))) {}

  // Declaring: what the pass reads and writes, apart from running it.
  std::vector<dof::SlotDecl> slots() const override {
    return {dof::SlotDecl::textureIn("color", dof::Format::Any, "linear colour"),
            dof::SlotDecl::textureOut("color_out", dof::Format::RGBA16F, "vignetted colour")};
  }

  // Executing: the graph has bound every slot to a resource of the declared format and size.
  void execute(dof::PassContext& ctx) override {
    const GLuint program = ctx.program({"include/fullscreen.vert", "vignette/vignette.frag"});
    const glm::ivec2 size = ctx.outputSize();
    const dof::Lens lens = ctx.lens();  // the camera's lens on this image
    glProgramUniform1f(program, glGetUniformLocation(program, "u_focalPx"),
                       static_cast<float>(lens.f * lens.pixelsPerMetre()));
    glProgramUniform1f(program, glGetUniformLocation(program, "u_strength"), strength_);
    const dof::RenderTarget target({ctx.resource("color_out").id()}, 0, size.x, size.y);
    glUseProgram(program);
    glBindTextureUnit(0, ctx.resource("color").id());
    dof::drawFullscreenTriangle();
  }

 private:
  float strength_;
};

void registerPasses(void* registry) {
  static_cast<dof::PassRegistry*>(registry)->add(
      {.name = "vignette",
       .doc = "(plugin) cos^4 fall-off of a thin lens toward the corners",
       .params = {{.name = "strength",
                   .type = dof::ParamType::Float,
                   .defaultValue = 1.0,
                   .min = 0.0,
                   .max = 1.0,
                   .doc = "0 leaves the image as it is, 1 is the full cos^4 law"}},
       .create = [](const dof::ParamValues& p) { return std::make_unique<VignettePass>(p); }});
}

const DofgraphPluginInfo kInfo = {.api_version = DOFGRAPH_PLUGIN_API_VERSION,
                                  .name = "vignette",
                                  .register_passes = registerPasses,
                                  .shader_dir = VIGNETTE_SHADER_DIR};

}  // namespace

extern "C" __attribute__((visibility("default"))) const DofgraphPluginInfo*
dofgraph_plugin_entry() {
  return &kInfo;
}
