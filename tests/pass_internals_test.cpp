// A pass' internal slots: scratch it declares (mip chains, multisampled targets, tables of
// tiles, atlases sized while it runs) that the graph plans, reuses, creates on first use,
// counts and shows; and the named stages a pass times.
#include <gtest/gtest.h>

#include "fake_passes.h"
#include "gl_environment.h"
#include "graph/executor.h"
#include "input_error.h"

namespace dof::test {
namespace {

// "source": out (r32f). "scratchy": in (r32f) → out (r32f), with an internal r32f texture of
// the image's size that it touches on the frames `use` says, and an atlas it sizes to
// `atlas` (0×0 releases it), in two named stages.
struct Behaviour {
  bool use = true;
  glm::ivec2 atlas{0, 0};
};

class ScratchyPass : public Pass {
 public:
  explicit ScratchyPass(const Behaviour* b) : b_(b) {}
  std::vector<SlotDecl> slots() const override {
    return {SlotDecl::textureIn("in", Format::R32F, ""),
            SlotDecl::textureInternal("scratch", Format::R32F, "the pass' own"),
            SlotDecl::textureOut("out", Format::R32F, ""),
            SlotDecl::textureInternal("atlas", Format::RGBA32F, "", TextureSize::atRun(16))};
  }
  void execute(PassContext& ctx) override {
    ctx.beginStage("first");
    const float one[4] = {1, 1, 1, 1};
    glClearTexImage(ctx.resource("out").id(), 0, GL_RED, GL_FLOAT, one);
    if (b_->use) glClearTexImage(ctx.resource("scratch").id(), 0, GL_RED, GL_FLOAT, one);
    ctx.beginStage("second");
    ctx.resizeTexture("atlas", b_->atlas);
  }

 private:
  const Behaviour* b_;
};

class SourcePass : public Pass {
 public:
  std::vector<SlotDecl> slots() const override {
    return {SlotDecl::textureOut("out", Format::R32F, "")};
  }
  void execute(PassContext& ctx) override {
    const float half[4] = {0.5f, 0, 0, 0};
    glClearTexImage(ctx.resource("out").id(), 0, GL_RED, GL_FLOAT, half);
  }
};

PassType type(const std::string& name, std::function<std::unique_ptr<Pass>()> make) {
  return {name, "test pass", {}, [make](const ParamValues&) { return make(); }};
}

Behaviour behaviour;

PassRegistry registry() {
  PassRegistry r;
  r.add(type("source", [] { return std::make_unique<SourcePass>(); }));
  r.add(type("pipe", [] {
    return declaringPass({SlotDecl::textureIn("in", Format::R32F, ""),
                          SlotDecl::textureOut("out", Format::R32F, "")});
  }));
  r.add(type("scratchy", [] { return std::make_unique<ScratchyPass>(&behaviour); }));
  r.add(type("shapes", [] {
    return declaringPass(
        {SlotDecl::textureOut("out", Format::R32F, ""),
         SlotDecl::textureInternal("chain", Format::RGBA16F, "", {}, 0),
         SlotDecl::multisampledInternal("ms", Format::Depth32F, 4, ""),
         SlotDecl::textureInternal("tiles", Format::RG32F, "", TextureSize::tiles(16)),
         SlotDecl::bufferInternal("words", BufferSize::perPixel(12), "")});
  }));
  return r;
}

CompiledGraph compile(const std::string& json, glm::ivec2 size = {64, 64}) {
  static const PassRegistry r = registry();
  return compileGraph(parseGraphText(json, "internal.json"), r, {size, 16384});
}

// a → p1 → s → p2: a.out dies at p1, before s runs.
const char* kChain = R"({"passes": [
    {"name": "a", "type": "source"}, {"name": "p1", "type": "pipe"},
    {"name": "s", "type": "scratchy"}, {"name": "p2", "type": "pipe"}],
  "connections": [{"from": "a.out", "to": "p1.in"}, {"from": "p1.out", "to": "s.in"},
                  {"from": "s.out", "to": "p2.in"}],
  "outputs": ["p2.out"]})";

TEST(PassInternals, AreSizedFromTheirDeclarations) {
  const CompiledGraph g = compile(R"({"passes": [{"name": "x", "type": "shapes"}],
                                      "outputs": ["x.out"]})",
                                  {70, 33});
  auto bytes = [&](const char* slot) { return g.resources[g.resourceOf({"x", slot})].bytes; };
  // 70×33, 35×16, 17×8, 8×4, 4×2, 2×1, 1×1: 3049 texels of 8 bytes.
  EXPECT_EQ(bytes("chain"), 3049u * 8u);
  EXPECT_EQ(bytes("ms"), 70u * 33u * 4u * 4u);  // four samples of four bytes
  const VirtualResource& tiles = g.resources[g.resourceOf({"x", "tiles"})];
  EXPECT_EQ(tiles.width, 5);  // rounded up: every pixel in a tile
  EXPECT_EQ(tiles.height, 3);
  EXPECT_EQ(bytes("words"), 70u * 33u * 12u);
}

TEST(PassInternals, LiveForTheirPassAloneAndReuseWhatDiedBefore) {
  const CompiledGraph g = compile(kChain, {32, 32});
  const VirtualResource& scratch = g.resources[g.resourceOf({"s", "scratch"})];
  EXPECT_EQ(scratch.firstUse, 2);
  EXPECT_EQ(scratch.lastUse, 2);
  // a.out (r32f, 32×32) died at p1: s' scratch takes its memory; s' input p1.out is alive.
  EXPECT_EQ(scratch.physical, g.resources[g.resourceOf({"a", "out"})].physical);
  EXPECT_NE(scratch.physical, g.resources[g.resourceOf({"p1", "out"})].physical);
  // Its lifetime over with s, p2's output takes the same memory again.
  EXPECT_EQ(scratch.physical, g.resources[g.resourceOf({"p2", "out"})].physical);
  // Sized while running: never shared.
  const VirtualResource& atlas = g.resources[g.resourceOf({"s", "atlas"})];
  int sharing = 0;
  for (const auto& r : g.resources) sharing += r.physical == atlas.physical ? 1 : 0;
  EXPECT_EQ(sharing, 1);
}

TEST(PassInternals, CannotBeConnectedOrMarkedAsAnOutput) {
  const std::string connected = inputErrorOf([] {
    compile(R"({"passes": [{"name": "a", "type": "source"}, {"name": "s", "type": "scratchy"},
                           {"name": "p", "type": "pipe"}],
                "connections": [{"from": "a.out", "to": "s.in"},
                                {"from": "s.scratch", "to": "p.in"}],
                "outputs": ["p.out"]})");
  });
  for (const char* part :
       {"internal.json", "pass 's'", "connections[1]",
        "'s.scratch': 'scratch' is internal to the pass, not an input or output"})
    EXPECT_NE(connected.find(part), std::string::npos) << part << " in: " << connected;
  const std::string marked = inputErrorOf([] {
    compile(R"({"passes": [{"name": "a", "type": "source"}, {"name": "s", "type": "scratchy"}],
                "connections": [{"from": "a.out", "to": "s.in"}],
                "outputs": ["s.scratch"]})");
  });
  for (const char* part : {"internal.json", "outputs", "'s.scratch' is internal to pass 's'"})
    EXPECT_NE(marked.find(part), std::string::npos) << part << " in: " << marked;
}

struct ChainRun {
  CompiledGraph graph;
  Scene scene;
  ShaderLibrary shaders{ShaderLibrary::defaultDirectory()};
  std::unique_ptr<GpuScene> gpuScene;
  std::unique_ptr<GraphExecutor> executor;

  explicit ChainRun(bool alias) {
    static const PassRegistry r = registry();
    graph = compileGraph(parseGraphText(kChain, "internal.json"), r, {{32, 32}, 16384, alias});
    gpuScene = std::make_unique<GpuScene>(scene, Background{}, shaders);
    executor = std::make_unique<GraphExecutor>(graph, *gpuScene, shaders, gl().info());
  }
  int index(const char* pass, const char* slot) const { return graph.resourceOf({pass, slot}); }
  size_t internalBytesOf(const char* pass) const {
    for (const PassMemory& m : executor->passMemory())
      if (m.pass == pass) return m.internalBytes;
    return ~size_t(0);
  }
};

TEST(PassInternals, AreCreatedOnFirstUseAndCountedAsThePassInternalMemory) {
  gl();
  ChainRun run(false);
  behaviour = {.use = false, .atlas = {0, 0}};
  run.executor->execute(Camera{}, false);
  // A frame that did not touch its scratch holds none of it.
  EXPECT_FALSE(run.executor->created(run.index("s", "scratch")));
  EXPECT_FALSE(run.executor->created(run.index("s", "atlas")));
  EXPECT_EQ(run.executor->memory().internalBytes, 0u);
  EXPECT_EQ(run.internalBytesOf("s"), 0u);
  // The outputs written (a and s'; p1 and p2 touch none of theirs, so none was made).
  EXPECT_EQ(run.executor->memory().allocatedBytes, 2u * 32u * 32u * 4u);

  behaviour = {.use = true, .atlas = {10, 3}};
  run.executor->execute(Camera{}, false);
  EXPECT_TRUE(run.executor->created(run.index("s", "scratch")));
  const size_t internal = 32u * 32u * 4u + 10u * 3u * 16u;
  EXPECT_EQ(run.executor->memory().internalBytes, internal);
  EXPECT_EQ(run.internalBytesOf("s"), internal);
  EXPECT_EQ(run.executor->memory().allocatedBytes, 2u * 32u * 32u * 4u + internal);
  const ImageF scratch = readTexture(run.executor->resource(run.index("s", "scratch")));
  EXPECT_EQ(scratch.at(31, 31)[0], 1.0f);

  // Sized to nothing, the atlas is given back.
  behaviour = {.use = true, .atlas = {0, 0}};
  run.executor->execute(Camera{}, false);
  EXPECT_FALSE(run.executor->created(run.index("s", "atlas")));
  EXPECT_EQ(run.executor->memory().internalBytes, 32u * 32u * 4u);
}

TEST(PassInternals, APassTimesItsNamedStagesUnderItsOwnRow) {
  gl();
  ChainRun run(true);
  behaviour = {.use = true, .atlas = {4, 4}};
  run.executor->execute(Camera{}, true);
  std::vector<std::string> names;
  for (const PassTiming& t : run.executor->timings()) {
    names.push_back(t.name());
    EXPECT_GE(t.milliseconds, 0.0) << t.name();
  }
  EXPECT_EQ(names, (std::vector<std::string>{"a", "p1", "s", "s/first", "s/second", "p2"}));
  // Untimed, nothing is timed, stages included.
  run.executor->execute(Camera{}, false);
  EXPECT_TRUE(run.executor->timings().empty());
}

// "pool": out, a buffer it sizes before each run to pool bytes; "reader": reads it, writes an
// r32f texture; "merger": after the pool is dead, an internal buffer sized each run to merged
// bytes, and one sized as it runs that keeps what it holds (kept bytes).
struct BufferSizes {
  size_t pool = 1000, merged = 600, kept = 64;
  size_t poolSeen = 0, mergedSeen = 0;
};
BufferSizes sizes;

class PoolPass : public Pass {
 public:
  std::vector<SlotDecl> slots() const override {
    return {SlotDecl::bufferOut("out", BufferSize::dynamicEachRun(4), "")};
  }
  void execute(PassContext& ctx) override {
    ctx.resizeBuffer("out", sizes.pool);
    sizes.poolSeen = ctx.resource("out").bytes;
  }
};

class MergerPass : public Pass {
 public:
  std::vector<SlotDecl> slots() const override {
    return {SlotDecl::textureIn("in", Format::R32F, ""),
            SlotDecl::textureOut("out", Format::R32F, ""),
            SlotDecl::bufferInternal("merged", BufferSize::dynamicEachRun(2), ""),
            SlotDecl::bufferInternal("kept", BufferSize::dynamic(1), "")};
  }
  void execute(PassContext& ctx) override {
    ctx.resizeBuffer("merged", sizes.merged);
    ctx.resizeBuffer("kept", sizes.kept);
    sizes.mergedSeen = ctx.resource("merged").bytes;
    ctx.resource("kept");
  }
};

const char* kPoolThenMerge = R"({"passes": [
    {"name": "pool", "type": "pool"}, {"name": "reader", "type": "reader"},
    {"name": "merger", "type": "merger"}],
  "connections": [{"from": "pool.out", "to": "reader.in"}, {"from": "reader.out", "to": "merger.in"}],
  "outputs": ["merger.out"]})";

CompiledGraph compilePoolThenMerge() {
  static const PassRegistry r = [] {
    PassRegistry registry;
    registry.add(type("pool", [] { return std::make_unique<PoolPass>(); }));
    registry.add(type("reader", [] {
      return declaringPass(
          {SlotDecl::bufferIn("in", ""), SlotDecl::textureOut("out", Format::R32F, "")});
    }));
    registry.add(type("merger", [] { return std::make_unique<MergerPass>(); }));
    return registry;
  }();
  return compileGraph(parseGraphText(kPoolThenMerge, "pool.json"), r, {{32, 32}, 16384});
}

TEST(PassInternals, BuffersSizedEachRunShareAnObjectAsLargeAsTheMostAnyAsked) {
  gl();
  CompiledGraph graph = compilePoolThenMerge();
  auto index = [&](const char* pass, const char* slot) { return graph.resourceOf({pass, slot}); };
  // The pool is dead once the reader has run: the merger's buffer sized each run takes its
  // object; the one that keeps its contents between runs has its own.
  const int shared = graph.resources[index("pool", "out")].physical;
  EXPECT_EQ(graph.resources[index("merger", "merged")].physical, shared);
  EXPECT_NE(graph.resources[index("merger", "kept")].physical, shared);

  Scene scene;
  ShaderLibrary shaders{ShaderLibrary::defaultDirectory()};
  GpuScene gpuScene(scene, Background{}, shaders);
  GraphExecutor executor(graph, gpuScene, shaders, gl().info());
  // Estimated at the larger of the two a pixel (4 B, not 4 + 2), and the kept one's 1 B.
  EXPECT_EQ(executor.estimate().runSizedBytes, (4u + 1u) * 32u * 32u);

  sizes = {.pool = 1000, .merged = 600, .kept = 64};
  executor.execute(Camera{}, false);
  // Each pass sees the size it asked for; the object keeps the pool's 1000 bytes.
  EXPECT_EQ(sizes.poolSeen, 1000u);
  EXPECT_EQ(sizes.mergedSeen, 600u);
  EXPECT_EQ(executor.resource(index("pool", "out")).allocated, 1000u);
  // No pass touched a texture: the two objects are all there is.
  EXPECT_EQ(executor.memory().allocatedBytes, 1000u + 64u);

  // The merger asks for more: the object grows to it, and the pool's smaller need keeps it.
  sizes = {.pool = 400, .merged = 1500, .kept = 64};
  executor.execute(Camera{}, false);
  executor.execute(Camera{}, false);
  EXPECT_EQ(sizes.poolSeen, 400u);
  EXPECT_EQ(sizes.mergedSeen, 1500u);
  EXPECT_EQ(executor.resource(index("pool", "out")).allocated, 1500u);
  EXPECT_EQ(executor.memory().allocatedBytes, 1500u + 64u);
}

}  // namespace
}  // namespace dof::test
