// A sample plugin: the `exposure` pass scales a colour texture by 2^stops. It shows the whole
// plugin contract (plugin_api.h) and is loaded by tests/plugin_test.cpp through a graph file.
#include <cmath>

#include "plugin_api.h"
#include "registry.h"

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
    const GLuint program = ctx.program({"fullscreen.vert", "exposure.frag"}, "");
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
      {"exposure",
       "(plugin) scales colour by 2^stops",
       {{"stops", dof::ParamType::Float, 0.0, -20.0, 20.0, {}, "exposure change in stops"}},
       [](const dof::ParamValues& p) { return std::make_unique<ExposurePass>(p); }});
}

const DofgraphPluginInfo kInfo = {DOFGRAPH_PLUGIN_API_VERSION, "exposure", registerPasses};

}  // namespace

extern "C" __attribute__((visibility("default"))) const DofgraphPluginInfo*
dofgraph_plugin_entry() {
  return &kInfo;
}
