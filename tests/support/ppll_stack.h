#pragma once
// The PPLL test scene: three overlapping unlit quads in front of a camera at the origin,
// 64×64, built by the depth and ppll_build passes with a constant Phi.
//   A: z = −2, x ∈ [−0.5, 0.2] red     B: z = −3, x ∈ [−0.3, 0.6] green
//   C: z = −4, x ∈ [−1, 1]     blue
// Along row 32: column 5 sees only the sky, 16 sees A over C, 30 A over B over C, 45 B over C.
#include <map>
#include <vector>

#include "lens/lens_uniforms.h"
#include "pass_harness.h"

namespace dof::test {

struct ListNode {
  uint32_t index;
  glm::vec3 color;
  float weight;
  float depth;
};

struct PpllStack {
  // Focus 3 m (B) with a 50 mm lens at fNumber. resolveSharpPx 0: every pixel gets a list.
  explicit PpllStack(double phi, double maxNodesPerPixel = 16.0, double resolveSharpPx = 0.0,
                     double fNumber = 2.0, const char* poolSizing = "count");

  // The lists along row 32 (columns 5, 16, 30, 45), walked on the CPU, nearest first.
  std::map<int, std::vector<ListNode>> lists();
  double totalNodes();          // nodes in every list of the image
  void runWithPhi(double phi);  // the build again, with another constant Phi

  PassHarness depth;
  PassHarness build;
};

}  // namespace dof::test
