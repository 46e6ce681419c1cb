#include "ppll_stack.h"

#include <algorithm>
#include <cstring>

#include "half_float.h"
#include "shared/ppll_node.h"
#include "test_scenes.h"

namespace dof::test {
namespace {

Scene stackScene() {
  return quadScene({{{-0.5f, -1.0f}, {0.2f, 1.0f}, -2.0f, {1, 0, 0}},
                    {{-0.3f, -2.0f}, {0.6f, 2.0f}, -3.0f, {0, 1, 0}},
                    {{-1.0f, -2.0f}, {1.0f, 2.0f}, -4.0f, {0, 0, 1}}});
}

glm::vec3 unpackHalf3(uint32_t rg, uint32_t ba) {
  return {unpackHalf2(rg), unpackHalf2(ba).x};
}

// The head pointers as they are: r32ui, 0xFFFFFFFF for an empty list.
std::vector<uint32_t> readHeads(const Resource& heads) {
  std::vector<uint32_t> out(size_t(heads.width) * heads.height);
  glGetTextureImage(heads.texture.id(), 0, GL_RED_INTEGER, GL_UNSIGNED_INT, GLsizei(out.size() * 4),
                    out.data());
  return out;
}

}  // namespace

PpllStack::PpllStack(double phi, double maxNodesPerPixel, double resolveSharpPx, double fNumber,
                     const char* poolSizing)
    : depth("depth", nlohmann::json::object(), {64, 64}, stackScene()),
      build("ppll_build",
            {{"max_nodes_per_pixel", maxNodesPerPixel},
             {"resolve_sharp_px", resolveSharpPx},
             {"pool_sizing", poolSizing}},
            {64, 64}, stackScene(), Background{{0.2f, 0.2f, 0.2f}, ""}) {
  depth.camera() = originCamera(50, fNumber, 3);
  build.camera() = depth.camera();
  depth.run();
  build.share("linear_depth", depth.resource("linear_depth"));
  build.share("depth", depth.resource("depth"));
  runWithPhi(phi);
}

void PpllStack::runWithPhi(double phi) {
  build.setTexture("occlusion", ImageF{64, 64, std::vector<float>(64 * 64 * 4, float(phi))});
  build.run();
}

std::map<int, std::vector<ListNode>> PpllStack::lists() {
  const std::vector<uint32_t> heads = readHeads(build.resource("heads"));
  const std::vector<uint8_t> pool = build.buffer("nodes");
  const size_t capacity = pool.size() / kPpllNodeBytes;
  std::map<int, std::vector<ListNode>> out;
  for (int x : {5, 16, 30, 45}) {
    std::vector<ListNode> list;
    for (uint32_t i = heads[32 * 64 + x]; i != kPpllNullNode && list.size() < 1000;) {
      if (i >= capacity) {
        list.push_back({i, {}, 0, 0});  // out of the pool: the caller's assertion catches it
        break;
      }
      uint32_t n[PPLL_NODE_WORDS];
      std::memcpy(n, &pool[i * kPpllNodeBytes], kPpllNodeBytes);
      float z;
      std::memcpy(&z, &n[PPLL_WORD_DEPTH], 4);
      const uint32_t rg = n[PPLL_WORD_RED_GREEN], bw = n[PPLL_WORD_BLUE_WEIGHT];
      list.push_back({i, unpackHalf3(rg, bw), unpackHalf3(bw >> 16, 0).x, z});
      i = n[PPLL_WORD_NEXT];
    }
    std::sort(list.begin(), list.end(),
              [](const ListNode& a, const ListNode& b) { return a.depth < b.depth; });
    out[x] = list;
  }
  return out;
}

double PpllStack::totalNodes() {
  const std::vector<uint32_t> heads = readHeads(build.resource("heads"));
  const std::vector<uint8_t> pool = build.buffer("nodes");
  double total = 0;
  for (uint32_t head : heads)
    for (uint32_t i = head; i != kPpllNullNode && i < pool.size() / kPpllNodeBytes;) {
      ++total;
      std::memcpy(&i, &pool[i * kPpllNodeBytes + PPLL_WORD_NEXT * 4], 4);
    }
  return total;
}

}  // namespace dof::test
