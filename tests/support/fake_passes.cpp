#include "fake_passes.h"

#include "graph/graph.h"

namespace dof::test {
namespace {

class FakePass : public Pass {
 public:
  explicit FakePass(std::vector<SlotDecl> slots) : slots_(std::move(slots)) {}
  std::vector<SlotDecl> slots() const override { return slots_; }
  void execute(PassContext&) override {}

 private:
  std::vector<SlotDecl> slots_;
};

PassType fake(const std::string& name, std::vector<SlotDecl> slots) {
  return {name,
          "test pass",
          {{.name = "gain",
            .type = ParamType::Float,
            .defaultValue = 1.0,
            .min = 0.0,
            .max = 10.0,
            .doc = "a parameter"},
           {.name = "mode",
            .type = ParamType::Enum,
            .defaultValue = "a",
            .choices = {"a", "b"},
            .doc = "a choice"}},
          [slots](const ParamValues&) { return declaringPass(slots); }};
}

}  // namespace

std::unique_ptr<Pass> declaringPass(std::vector<SlotDecl> slots) {
  return std::make_unique<FakePass>(std::move(slots));
}

PassRegistry fakeRegistry() {
  PassRegistry r;
  r.add(fake("source", {SlotDecl::textureOut("out", Format::R32F, "")}));
  r.add(fake("pipe", {SlotDecl::textureIn("in", Format::R32F, ""),
                      SlotDecl::textureOut("out", Format::R32F, "")}));
  r.add(fake("join",
             {SlotDecl::textureIn("a", Format::Any, ""), SlotDecl::textureIn("b", Format::Any, ""),
              SlotDecl::textureOut("out", Format::R32F, "")}));
  r.add(fake("buffer_source", {SlotDecl::bufferOut("out", BufferSize::perPixel(16), "")}));
  r.add(fake("buffer_sink",
             {SlotDecl::bufferIn("in", ""), SlotDecl::textureOut("out", Format::R32F, "")}));
  r.add(fake("uint_pipe", {SlotDecl::textureIn("in", Format::R32F, ""),
                           SlotDecl::textureOut("out", Format::R32UI, "")}));
  r.add(fake("depth_pipe", {SlotDecl::textureIn("in", Format::R32F, ""),
                            SlotDecl::textureOut("out", Format::Depth32F, "")}));
  r.add(fake("color_pipe", {SlotDecl::textureIn("in", Format::RGBA16F, ""),
                            SlotDecl::textureOut("out", Format::RGBA16F, "")}));
  return r;
}

CompiledGraph compileFake(const std::string& json, glm::ivec2 size) {
  static const PassRegistry registry = fakeRegistry();
  return compileGraph(parseGraphText(json, "test.json"), registry, {size, 16384});
}

}  // namespace dof::test
