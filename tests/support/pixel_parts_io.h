#pragma once
// The parted pixels forward lists (shaders/include/pixel_parts.glsl): read back into an image
// each, or written for a pass that reads them.
#include <glm/glm.hpp>

#include <cstdint>
#include <cstring>
#include <vector>

#include "half_float.h"
#include "image/image_io.h"
#include "shared/pixel_parts.h"

namespace dof::test {

// What forward's part_index and parts say of each pixel: zero where it is not parted.
struct PartsImages {
  ImageF nearPart;   // colour × coverage, coverage
  ImageF cocs;       // the near part's mean CoC, the far part's
  ImageF nearShape;  // mean position from the centre, the box's sides
  ImageF farShape;
  uint32_t count = 0;  // records listed
};

inline PartsImages readPixelParts(const ImageF& index, const std::vector<uint8_t>& list) {
  auto blank = [&] {
    return ImageF{index.width, index.height, std::vector<float>(index.rgba.size())};
  };
  PartsImages out{blank(), blank(), blank(), blank()};
  std::memcpy(&out.count, list.data(), 4);
  for (int y = 0; y < index.height; ++y)
    for (int x = 0; x < index.width; ++x) {
      // As the passes read it: an index past the list's count (a frame that parted none leaves
      // the index as it was) names no record.
      const uint32_t i = uint32_t(index.at(x, y)[0]);
      if (i == 0 || i > out.count) continue;
      uint32_t r[8];
      std::memcpy(r, list.data() + kPixelPartsHeaderBytes + (i - 1) * kPixelPartsRecordBytes,
                  sizeof(r));
      auto put = [&](ImageF& image, glm::vec4 v) {
        for (int c = 0; c < 4; ++c) image.at(x, y)[c] = v[c];
      };
      float cocs[2];
      std::memcpy(cocs, &r[2], sizeof(cocs));
      put(out.nearPart, {unpackHalf2(r[0]), unpackHalf2(r[1])});
      put(out.cocs, {cocs[0], cocs[1], 0, 0});
      put(out.nearShape, {unpackHalf2(r[4]), unpackHalf2(r[5])});
      put(out.farShape, {unpackHalf2(r[6]), unpackHalf2(r[7])});
    }
  return out;
}

// Every pixel of a `width` × `height` image parted alike: its near part (colour × coverage,
// coverage: positive) and the two parts' CoCs, each part over the whole pixel.
struct PartsInput {
  ImageF index;
  std::vector<uint8_t> list;
};

inline PartsInput everyPixelParted(int width, int height, glm::vec4 nearPart, glm::vec2 cocs) {
  PartsInput in{ImageF{width, height, std::vector<float>(size_t(width) * height * 4)}, {}};
  const size_t n = size_t(width) * height;
  in.list.resize(kPixelPartsHeaderBytes + n * kPixelPartsRecordBytes);
  const uint32_t count = uint32_t(n);
  std::memcpy(in.list.data(), &count, 4);
  const uint32_t wholePixel = packHalf2(1.0f, 1.0f);  // centred, sides of one
  uint32_t record[8] = {packHalf2(nearPart.r, nearPart.g),
                        packHalf2(nearPart.b, nearPart.a),
                        0,
                        0,
                        0,
                        wholePixel,
                        0,
                        wholePixel};
  std::memcpy(&record[2], &cocs.x, 4);
  std::memcpy(&record[3], &cocs.y, 4);
  for (size_t i = 0; i < n; ++i) {
    std::memcpy(in.list.data() + kPixelPartsHeaderBytes + i * kPixelPartsRecordBytes, record,
                sizeof(record));
    in.index.rgba[i * 4] = float(i + 1);
  }
  return in;
}

}  // namespace dof::test
