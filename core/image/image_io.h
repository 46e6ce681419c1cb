#pragma once
// Images in linear float RGBA, rows top-down. PNG is written sRGB-encoded 8-bit; EXR and PFM
// keep linear float. Writes go to a temporary file renamed into place, so a failed run never
// leaves a half-written or clobbered output.
#include <cstdint>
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
// What a PNG holds of an image: sRGB-encoded 8-bit RGBA (alpha linear), rows top-down.
std::vector<uint8_t> encodeSrgb8(const ImageF& image);
bool isPngPath(const std::string& path);
// Writes such pixels (a window's, say) to a .png the same safe way as writeImage.
void writePng8(const std::string& path, int width, int height, const std::vector<uint8_t>& rgba);
// Reads .png/.jpg (sRGB-decoded to linear), .hdr, .exr and .pfm. Throws InputError.
ImageF readImage(const std::string& path);

}  // namespace dof
