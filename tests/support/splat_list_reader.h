#pragma once
// The splat list ppll_sort and image_splats write (shaders/include/splat_list.glsl), read back
// entry by entry.
#include <glm/glm.hpp>

#include <cstdint>
#include <cstring>
#include <vector>

#include "half_float.h"
#include "shared/splat_list.h"

namespace dof::test {

struct ListedSplat {
  int x, y;  // GL pixel, rows bottom-up
  glm::vec3 color;
  float weight;
  float coc;
  bool behind;  // not its pixel's nearest node
  int part;     // 0, or which part of a parted pixel (kNearPartSplat, kFarPartSplat)
};

// shaders/include/splat_list.glsl's kNearPart and kFarPart.
constexpr int kNearPartSplat = 1, kFarPartSplat = 2;

inline std::vector<ListedSplat> readSplatList(const std::vector<uint8_t>& buffer) {
  uint32_t header[8];
  std::memcpy(header, buffer.data(), sizeof(header));
  std::vector<ListedSplat> out;
  for (uint32_t i = 0; i < header[1]; ++i) {
    uint32_t e[4];
    std::memcpy(e, buffer.data() + kSplatHeaderBytes + i * kSplatBytes, kSplatBytes);
    float coc;
    std::memcpy(&coc, &e[3], 4);
    out.push_back({int(e[0] & 0x7FFF),
                   int((e[0] >> 15) & 0x3FFF),
                   {unpackHalf2(e[1]), unpackHalf2(e[2]).x},
                   unpackHalf2(e[2]).y,
                   coc,
                   (e[0] >> 31) != 0,
                   int((e[0] >> 29) & 3)});
  }
  return out;
}

}  // namespace dof::test
