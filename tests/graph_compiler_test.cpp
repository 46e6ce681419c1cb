// The compiler's steps: order from dependencies, cull what no output needs, reuse memory.
#include <gtest/gtest.h>

#include "fake_passes.h"

namespace dof::test {
namespace {

std::vector<std::string> orderOf(const CompiledGraph& g) {
  std::vector<std::string> names;
  for (int p : g.order) names.push_back(g.passes[p].name);
  return names;
}

TEST(GraphCompiler, OrdersByDependencyNotFileOrder) {
  const auto g = compileFake(R"({"passes": [
      {"name": "c", "type": "pipe"}, {"name": "b", "type": "pipe"}, {"name": "a", "type": "source"}],
    "connections": [{"from": "a.out", "to": "b.in"}, {"from": "b.out", "to": "c.in"}],
    "outputs": ["c.out"]})");
  EXPECT_EQ(orderOf(g), (std::vector<std::string>{"a", "b", "c"}));
}

TEST(GraphCompiler, CullsPassesNoOutputNeeds) {
  const auto g = compileFake(R"({"passes": [
      {"name": "a", "type": "source"}, {"name": "used", "type": "pipe"},
      {"name": "unused", "type": "pipe"}, {"name": "unused2", "type": "pipe"}],
    "connections": [{"from": "a.out", "to": "used.in"}, {"from": "a.out", "to": "unused.in"},
                    {"from": "unused.out", "to": "unused2.in"}],
    "outputs": ["used.out"]})");
  EXPECT_EQ(orderOf(g), (std::vector<std::string>{"a", "used"}));
  EXPECT_TRUE(g.passes[g.findPass("unused")].culled);
  EXPECT_TRUE(g.passes[g.findPass("unused2")].culled);
  EXPECT_FALSE(g.passes[g.findPass("used")].culled);
  EXPECT_EQ(g.resources.size(), 2u);  // culled passes get no resources
  const std::string dot = toDot(g);
  EXPECT_NE(dot.find("\"unused\" [label=\"unused\\n(pipe)\", fillcolor=\"#dddddd\""),
            std::string::npos)
      << dot;
  EXPECT_NE(dot.find("\"used\" [label=\"used\\n(pipe)\", fillcolor=\"#cfe2ff\""), std::string::npos)
      << dot;
}

TEST(GraphCompiler, TransientResourcesWithDisjointLifetimesShareMemory) {
  // a → p1 → p2 → p3: a.out dies at p1, so p2.out can take its memory; p1.out dies at p2, so
  // p3.out (the marked output) takes p1.out's. Two objects back four resources.
  const auto g = compileFake(R"({"passes": [
      {"name": "a", "type": "source"}, {"name": "p1", "type": "pipe"},
      {"name": "p2", "type": "pipe"}, {"name": "p3", "type": "pipe"}],
    "connections": [{"from": "a.out", "to": "p1.in"}, {"from": "p1.out", "to": "p2.in"},
                    {"from": "p2.out", "to": "p3.in"}],
    "outputs": ["p3.out"]})",
                             {32, 16});
  ASSERT_EQ(g.resources.size(), 4u);
  EXPECT_EQ(g.physicalCount, 2);
  auto physical = [&](const char* pass) {
    return g.resources[g.resourceOf({pass, "out"})].physical;
  };
  EXPECT_EQ(physical("a"), physical("p2"));
  EXPECT_EQ(physical("p1"), physical("p3"));
  EXPECT_NE(physical("a"), physical("p1"));
  EXPECT_EQ(g.resources[0].bytes, 32u * 16u * 4u);
}

TEST(GraphCompiler, FormatsOfOneTexelSizeShareMemoryAndDepthKeepsItsOwn) {
  // a → p1 → u → d: a.out (r32f) dies at p1, and u.out (r32ui, 4 B a texel too) takes its
  // memory, seen through a view; d.out is a depth format, which no view of a colour format
  // can be, so it has an object of its own although p1.out died before it.
  const auto g = compileFake(R"({"passes": [
      {"name": "a", "type": "source"}, {"name": "p1", "type": "pipe"},
      {"name": "u", "type": "uint_pipe"}, {"name": "d", "type": "depth_pipe"}],
    "connections": [{"from": "a.out", "to": "p1.in"}, {"from": "p1.out", "to": "u.in"},
                    {"from": "p1.out", "to": "d.in"}],
    "outputs": ["u.out", "d.out"]})");
  auto physical = [&](const char* pass) {
    return g.resources[g.resourceOf({pass, "out"})].physical;
  };
  EXPECT_EQ(physical("u"), physical("a"));
  EXPECT_NE(physical("d"), physical("a"));
  EXPECT_NE(physical("d"), physical("p1"));
  EXPECT_EQ(g.physicalCount, 3);
}

TEST(GraphCompiler, MarkedOutputsAndLiveInputsAreNeverShared) {
  // s1 and s2 both feed the join: alive at once, so distinct; the join's output is marked.
  const auto g = compileFake(R"({"passes": [
      {"name": "s1", "type": "source"}, {"name": "s2", "type": "source"}, {"name": "j", "type": "join"}],
    "connections": [{"from": "s1.out", "to": "j.a"}, {"from": "s2.out", "to": "j.b"}],
    "outputs": ["j.out", "s1.out"]})");
  EXPECT_EQ(g.physicalCount, 3);
}

TEST(GraphCompiler, BufferSizesFollowTheirRule) {
  const auto g = compileFake(R"({"passes": [{"name": "b", "type": "buffer_source"},
                                            {"name": "s", "type": "buffer_sink"}],
                                 "connections": [{"from": "b.out", "to": "s.in"}],
                                 "outputs": ["s.out"]})",
                             {10, 20});
  EXPECT_EQ(g.resources[g.resourceOf({"b", "out"})].bytes, 10u * 20u * 16u);
}

}  // namespace
}  // namespace dof::test
