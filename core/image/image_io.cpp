#include "image/image_io.h"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>
#include <tinyexr.h>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "base/error.h"

namespace dof {
namespace fs = std::filesystem;

float srgbEncode(float x) {
  if (!(x > 0.0f)) return 0.0f;
  if (x >= 1.0f) return 1.0f;
  return x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
}

float srgbDecode(float x) {
  return x <= 0.04045f ? x / 12.92f : std::pow((x + 0.055f) / 1.055f, 2.4f);
}

namespace {

std::string extensionOf(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

void writePngBytes(const std::string& path, int width, int height,
                   const std::vector<uint8_t>& rgba) {
  if (!stbi_write_png(path.c_str(), width, height, 4, rgba.data(), width * 4))
    throw std::runtime_error(path + ": cannot write PNG");
}

void writeExr(const std::string& path, const ImageF& image) {
  const char* err = nullptr;
  if (SaveEXR(image.rgba.data(), image.width, image.height, 4, 0, path.c_str(), &err) != 0) {
    std::string message = err ? err : "unknown error";
    FreeEXRErrorMessage(err);
    throw std::runtime_error(path + ": cannot write EXR: " + message);
  }
}

// PFM: "PF" colour, rows bottom-up, a negative scale for little-endian floats.
void writePfm(const std::string& path, const ImageF& image) {
  std::ofstream out(path, std::ios::binary);
  out << "PF\n" << image.width << " " << image.height << "\n-1.0\n";
  std::vector<float> row(static_cast<size_t>(image.width) * 3);
  for (int y = image.height - 1; y >= 0; --y) {
    for (int x = 0; x < image.width; ++x)
      for (int c = 0; c < 3; ++c) row[static_cast<size_t>(x) * 3 + c] = image.at(x, y)[c];
    out.write(reinterpret_cast<const char*>(row.data()),
              static_cast<std::streamsize>(row.size() * 4));
  }
  if (!out) throw std::runtime_error(path + ": cannot write PFM");
}

ImageF readPfm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string magic;
  int w = 0, h = 0;
  double scale = 0;
  in >> magic >> w >> h >> scale;
  in.get();
  const int channels = magic == "PF" ? 3 : magic == "Pf" ? 1 : 0;
  if (!in || channels == 0 || w <= 0 || h <= 0 || w > 65536 || h > 65536)
    throw InputError(path + ": not a PFM file");
  ImageF image{w, h, std::vector<float>(static_cast<size_t>(w) * h * 4, 1.0f)};
  std::vector<float> row(static_cast<size_t>(w) * channels);
  for (int y = h - 1; y >= 0; --y) {
    in.read(reinterpret_cast<char*>(row.data()), static_cast<std::streamsize>(row.size() * 4));
    if (!in) throw InputError(path + ": PFM file is truncated");
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c)
        image.at(x, y)[c] = row[static_cast<size_t>(x) * channels + (channels == 3 ? c : 0)];
  }
  return image;
}

// Writes through `write` to a temporary file in the target's directory, then renames it into
// place (atomic there), so a failure never leaves a half-written or clobbered file. The
// temporary keeps the extension for tools that sniff it.
void writeAtomically(const std::string& path,
                     const std::function<void(const std::string&)>& write) {
  const fs::path target(path);
  if (target.has_parent_path()) fs::create_directories(target.parent_path());
  const std::string temp = (target.parent_path() / (".tmp-" + std::to_string(::getpid()) + "-" +
                                                    target.filename().string()))
                               .string();
  try {
    write(temp);
    fs::rename(temp, target);
  } catch (...) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw;
  }
}

}  // namespace

std::vector<uint8_t> encodeSrgb8(const ImageF& image) {
  std::vector<uint8_t> bytes(static_cast<size_t>(image.width) * image.height * 4);
  for (size_t i = 0; i < bytes.size(); ++i) {
    const float v =
        (i % 4 == 3) ? std::clamp(image.rgba[i], 0.0f, 1.0f) : srgbEncode(image.rgba[i]);
    bytes[i] = static_cast<uint8_t>(std::lround(v * 255.0f));
  }
  return bytes;
}

bool isPngPath(const std::string& path) {
  return extensionOf(path) == ".png";
}

void writePng8(const std::string& path, int width, int height, const std::vector<uint8_t>& rgba) {
  if (!isPngPath(path)) throw InputError(path + ": 8-bit pixels are written as .png only");
  writeAtomically(path, [&](const std::string& temp) { writePngBytes(temp, width, height, rgba); });
}

void checkOutputPath(const std::string& path) {
  const auto ext = extensionOf(path);
  if (ext != ".png" && ext != ".exr" && ext != ".pfm")
    throw InputError("--out " + path + ": the output must end in .png, .exr or .pfm");
}

void writeImage(const std::string& path, const ImageF& image) {
  checkOutputPath(path);
  const auto ext = extensionOf(path);
  writeAtomically(path, [&](const std::string& temp) {
    if (ext == ".png") writePngBytes(temp, image.width, image.height, encodeSrgb8(image));
    if (ext == ".exr") writeExr(temp, image);
    if (ext == ".pfm") writePfm(temp, image);
  });
}

ImageF readImage(const std::string& path) {
  if (!fs::is_regular_file(path)) throw InputError(path + ": image file not found");
  const auto ext = extensionOf(path);
  if (ext == ".pfm") return readPfm(path);
  if (ext == ".exr") {
    float* data = nullptr;
    int w = 0, h = 0;
    const char* err = nullptr;
    if (LoadEXR(&data, &w, &h, path.c_str(), &err) != 0) {
      std::string message = err ? err : "unknown error";
      FreeEXRErrorMessage(err);
      throw InputError(path + ": cannot read EXR: " + message);
    }
    ImageF image{w, h, std::vector<float>(data, data + static_cast<size_t>(w) * h * 4)};
    std::free(data);
    return image;
  }
  int w = 0, h = 0, n = 0;
  if (ext == ".hdr") {
    float* data = stbi_loadf(path.c_str(), &w, &h, &n, 4);
    if (!data) throw InputError(path + ": cannot read HDR: " + stbi_failure_reason());
    ImageF image{w, h, std::vector<float>(data, data + static_cast<size_t>(w) * h * 4)};
    stbi_image_free(data);
    return image;
  }
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 4);
  if (!data) throw InputError(path + ": cannot read image: " + stbi_failure_reason());
  ImageF image{w, h, std::vector<float>(static_cast<size_t>(w) * h * 4)};
  for (size_t i = 0; i < image.rgba.size(); ++i)
    image.rgba[i] = (i % 4 == 3) ? data[i] / 255.0f : srgbDecode(data[i] / 255.0f);
  stbi_image_free(data);
  return image;
}

}  // namespace dof
