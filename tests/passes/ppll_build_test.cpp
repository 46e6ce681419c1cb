// ppll_build on a stack of overlapping quads: every fragment a pixel should get, in each list.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "ppll_stack.h"
#include "shared/ppll_node.h"
#include "test_scenes.h"

namespace dof::test {
namespace {

TEST(PpllBuildPass, ListsHoldEveryOverlappingFragment) {
  PpllStack stack(0.25);  // Phi 0.25: hidden fragments weigh 0.75
  const auto lists = stack.lists();
  // Row 32, columns chosen from the quads' projections (see ppll_stack.h).
  auto expect = [&](int x, std::vector<float> depths, std::vector<float> weights) {
    const auto& list = lists.at(x);
    ASSERT_EQ(list.size(), depths.size()) << "x " << x;
    for (size_t i = 0; i < list.size(); ++i) {
      EXPECT_NEAR(list[i].depth / depths[i], 1.0f, 1e-5f) << "x " << x << " node " << i;
      EXPECT_NEAR(list[i].weight, weights[i], 1e-3f) << "x " << x << " node " << i;
    }
  };
  expect(5, {kSkyDepth}, {1.0f});                    // nothing but the sky
  expect(16, {2, 4, kSkyDepth}, {1, 0.75f, 0.75f});  // A in front of C
  expect(30, {2, 3, 4, kSkyDepth}, {1, 0.75f, 0.75f, 0.75f});
  expect(45, {3, 4, kSkyDepth}, {1, 0.75f, 0.75f});
  EXPECT_EQ(lists.at(30)[1].color, glm::vec3(0, 1, 0));  // B, unlit green

  // The pool holds exactly what was needed: counted first, then sized.
  EXPECT_EQ(stack.build.report("nodes_needed"), stack.totalNodes());
  EXPECT_EQ(stack.build.report("overflow"), 0.0);
  EXPECT_EQ(stack.build.resource("nodes").bytes, size_t(stack.totalNodes()) * kPpllNodeBytes);
}

TEST(PpllBuildPass, OpaqueWhereverPhiIsOne) {
  PpllStack stack(1.0);  // nothing see-through: one node a pixel
  EXPECT_EQ(stack.build.report("nodes_needed"), 64.0 * 64.0);
  for (const auto& [x, list] : stack.lists()) EXPECT_EQ(list.size(), 1u) << x;
}

TEST(PpllBuildPass, AnInFocusSurfaceWithNothingHiddenGetsNoList) {
  // f/0.25: A (2 m) blurs by 3 px, C (4 m) by 1.5 px, the sky by 5.9 px; B, at the 3 m focus,
  // is sharp. With Phi 1 nothing is hidden, so B's pixels need no node.
  PpllStack stack(1.0, 16.0, 1.0, 0.25);
  const auto lists = stack.lists();
  EXPECT_TRUE(lists.at(45).empty());                                 // B
  for (int x : {5, 16, 30}) EXPECT_EQ(lists.at(x).size(), 1u) << x;  // sky, A, A
  const ImageF depth = stack.depth.texture("linear_depth");
  int inPlace = 0;  // B's pixels: its strip between A's edge and its own
  for (size_t i = 0; i < depth.rgba.size(); i += 4)
    inPlace += std::abs(depth.rgba[i] - 3.0f) < 1e-4f;
  EXPECT_GT(inPlace, 300);
  EXPECT_EQ(stack.build.report("nodes_needed"), 64.0 * 64.0 - inPlace);
  EXPECT_EQ(stack.build.resource("nodes").bytes, size_t(64 * 64 - inPlace) * kPpllNodeBytes);
}

TEST(PpllBuildPass, AFrameWithNothingToListEmptiesTheListsWithoutDrawingThemAgain) {
  // A blurred frame fills the lists; the next, at the pinhole limit with Phi 1, needs no node at
  // all: the count finds none, and every head must be empty though no append draw clears it.
  // Seen from the CPU (every CoC the view can see under a pixel), the count is not drawn either.
  PpllStack stack(1.0, 16.0, 1.0, 0.25);
  ASSERT_GT(stack.build.report("nodes_needed"), 1000.0);
  EXPECT_EQ(stack.build.report("skipped_no_blur"), 0.0);
  stack.build.camera() = originCamera(50, 1e6, 3);
  stack.build.run();
  EXPECT_EQ(stack.build.report("skipped_no_blur"), 1.0);
  EXPECT_EQ(stack.build.report("nodes_needed"), 0.0);
  EXPECT_EQ(stack.build.report("pool_bytes"), double(kPpllNodeBytes));  // one node, the least
  for (const auto& [x, list] : stack.lists()) EXPECT_TRUE(list.empty()) << x;
  EXPECT_EQ(stack.totalNodes(), 0.0);
}

TEST(PpllBuildPass, AFrameWhoseCountFindsNothingIsEmptiedToo) {
  // f/0.25 blurs A by 3 px and the sky by 5.9, so the CPU cannot rule a list out; but with
  // every CoC under resolve_sharp_px and Phi 1 the count finds no pixel that needs one.
  PpllStack stack(1.0, 16.0, 32.0, 0.25);
  EXPECT_EQ(stack.build.report("skipped_no_blur"), 0.0);
  EXPECT_EQ(stack.build.report("nodes_needed"), 0.0);
  for (const auto& [x, list] : stack.lists()) EXPECT_TRUE(list.empty()) << x;
  EXPECT_EQ(stack.totalNodes(), 0.0);
}

TEST(PpllBuildPass, SizedFromThePreviousFrameAFrameThatAsksForMoreIsDrawnAgain) {
  // pool_sizing previous_frame: the first frame, opaque, is counted (one node a pixel, exactly)
  // and sizes the next frame's pool at 1.25 nodes a pixel; the next, see-through, asks for more:
  // drawn again into a pool of what it asked for, it holds every list the counted pool holds.
  // The one after it fits its pool.
  PpllStack counted(0.25);
  PpllStack stack(1.0, 16.0, 0.0, 2.0, "previous_frame");
  const double opaque = 64.0 * 64.0;
  EXPECT_EQ(stack.build.report("nodes_needed"), opaque);
  EXPECT_EQ(stack.build.report("redrawn"), 0.0);
  EXPECT_EQ(stack.build.report("pool_bytes"), opaque * kPpllNodeBytes);
  stack.runWithPhi(0.25);
  const double needed = counted.build.report("nodes_needed");
  ASSERT_GT(needed, 1.25 * opaque);
  EXPECT_EQ(stack.build.report("redrawn"), 1.0);
  EXPECT_EQ(stack.build.report("nodes_needed"), needed);
  EXPECT_EQ(stack.build.report("overflow"), 0.0);
  EXPECT_EQ(stack.build.resource("nodes").bytes, size_t(needed) * kPpllNodeBytes);
  const auto lists = stack.lists(), expected = counted.lists();
  for (const auto& [x, list] : expected) {
    ASSERT_EQ(lists.at(x).size(), list.size()) << x;
    for (size_t i = 0; i < list.size(); ++i) EXPECT_EQ(lists.at(x)[i].depth, list[i].depth) << x;
  }
  stack.runWithPhi(0.25);
  EXPECT_EQ(stack.build.report("redrawn"), 0.0);
  EXPECT_EQ(stack.build.report("overflow"), 0.0);
  EXPECT_EQ(stack.build.report("pool_bytes"), std::floor(1.25 * needed) * kPpllNodeBytes);
}

TEST(PpllBuildPass, OverflowIsCountedAndNothingIsWrittenPastThePool) {
  PpllStack stack(0.25, 0.5);  // a cap of half a node a pixel
  const double needed = stack.build.report("nodes_needed");
  EXPECT_EQ(stack.build.report("nodes_stored"), 2048.0);
  EXPECT_EQ(stack.build.report("overflow"), needed - 2048.0);
  EXPECT_EQ(stack.build.resource("nodes").bytes, 2048u * kPpllNodeBytes);
  // Every head and next pointer refers inside the pool.
  for (const auto& [x, list] : stack.lists())
    for (const auto& n : list) EXPECT_LT(n.index, 2048u);
}

}  // namespace
}  // namespace dof::test
