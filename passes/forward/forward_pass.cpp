// forward: the pinhole render of the scene, shaded (Blinn-Phong, lights, ambient, emissive).
#include "graph/registry.h"
#include "shared/pinhole_render.h"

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
    renderPinhole(ctx, viewUniformsFor(ctx.camera(), ctx.outputSize()), ctx.resource("color").id(),
                  ctx.resource("depth").id(), ambient_);
  }

 private:
  float ambient_;
};

PassType makeForwardPassType() {
  return {.name = "forward",
          .doc =
              "pinhole render of the scene: Blinn-Phong with its lights, ambient, base colour, "
              "emissive",
          .params = {{.name = "ambient",
                      .type = ParamType::Float,
                      .defaultValue = 0.08,
                      .min = 0.0,
                      .max = 10.0,
                      .doc = "ambient light, as a fraction of the base colour"}},
          .create = [](const ParamValues& p) { return std::make_unique<ForwardPass>(p); }};
}

}  // namespace
DOFGRAPH_REGISTER_PASS(makeForwardPassType);
}  // namespace dof
