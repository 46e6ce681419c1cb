#pragma once
// Images in linear float RGBA, rows top-down. PNG is written sRGB-encoded 8-bit; EXR and PFM
// keep linear float. Writes go to a temporary file renamed into place, so a failed run never
// leaves a half-written or clobbered output.
#include <string>
#include <vector>

namespace dof {

struct ImageF {
  int width = 0;
  int height = 0;
  std::vector<float> rgba;  // 4 floats a pixel, rows top-down

  float* at(int x, int y) { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
  const float* at(int x, int y) const { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
};

float srgbEncode(float linear);
float srgbDecode(float encoded);

// The extension (.png, .exr, .pfm) picks the format; throws InputError for others.
void checkOutputPath(const std::string& path);
void writeImage(const std::string& path, const ImageF& image);
// Reads .png/.jpg (sRGB-decoded to linear), .hdr, .exr and .pfm. Throws InputError.
ImageF readImage(const std::string& path);

}  // namespace dof
