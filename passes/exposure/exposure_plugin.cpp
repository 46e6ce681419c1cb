// A sample plugin: the `exposure` pass scales a colour texture by 2^stops. It shows the whole
// plugin contract (graph/plugin_api.h): a pass type registered by name, its parameter and
// slots declared apart from executing, and a shader shipped beside the code
// (passes/exposure/exposure.frag). tests/passes/exposure_test.cpp loads it through a graph
// file; docs/adding_a_pass.md builds one like it outside the tree.
#include <cmath>

#include "graph/plugin_api.h"
#include "graph/registry.h"

#ifndef EXPOSURE_SHADER_DIR
#error "EXPOSURE_SHADER_DIR must name the folder holding exposure.frag"
#endif

namespace {

class ExposurePass : public dof::Pass {
 public:
  explicit ExposurePass(const dof::ParamValues& p)
      : stops_(static_cast<float>(p.getFloat("stops"))) {}

  std::vector<dof::SlotDecl> slots() const override {
    return {dof::SlotDecl::textureIn("color", dof::Format::Any, "linear colour"),
            dof::SlotDecl::textureOut("color_out", dof::Format::RGBA32F, "colour × 2^stops")};
  }

  void execute(dof::PassContext& ctx) override {
    // include/fullscreen.vert is the host's; exposure.frag is found in this plugin's folder.
    const GLuint program = ctx.program({"include/fullscreen.vert", "exposure.frag"});
    const glm::ivec2 size = ctx.outputSize();
    const dof::RenderTarget target({ctx.resource("color_out").id()}, 0, size.x, size.y);
    glUseProgram(program);
    glProgramUniform1f(program, glGetUniformLocation(program, "u_scale"), std::exp2(stops_));
    glBindTextureUnit(0, ctx.resource("color").id());
    dof::drawFullscreenTriangle();
  }

 private:
  float stops_;
};

void registerPasses(void* registry) {
  static_cast<dof::PassRegistry*>(registry)->add(
      {.name = "exposure",
       .doc = "(plugin) scales colour by 2^stops",
       .params = {{.name = "stops",
                   .type = dof::ParamType::Float,
                   .defaultValue = 0.0,
                   .min = -20.0,
                   .max = 20.0,
                   .doc = "exposure change in stops"}},
       .create = [](const dof::ParamValues& p) { return std::make_unique<ExposurePass>(p); }});
}

const DofgraphPluginInfo kInfo = {.api_version = DOFGRAPH_PLUGIN_API_VERSION,
                                  .name = "exposure",
                                  .register_passes = registerPasses,
                                  .shader_dir = EXPOSURE_SHADER_DIR};

}  // namespace

extern "C" __attribute__((visibility("default"))) const DofgraphPluginInfo*
dofgraph_plugin_entry() {
  return &kInfo;
}
