#pragma once
// Reads glTF accessors (attributes and indices) after checking that every byte they name lies
// inside its buffer: a truncated or lying file is an error, never a read past the end.
#include <tiny_gltf.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "base/error.h"

namespace dof {

class GltfReader {
 public:
  GltfReader(const tinygltf::Model& model, const std::string& path) : model_(model), path_(path) {}

  [[noreturn]] void bad(const std::string& what) const { throw InputError(path_ + ": " + what); }

  // Reads `count` elements of `components` floats, converting normalized integers.
  std::vector<float> readFloats(int accessorIndex, int components) const {
    const auto& acc = accessor(accessorIndex);
    if (componentsOf(acc.type) != components)
      bad("accessor " + std::to_string(accessorIndex) + " has " +
          std::to_string(componentsOf(acc.type)) + " components, expected " +
          std::to_string(components));
    std::vector<float> out(acc.count * static_cast<size_t>(components));
    const size_t elemSize = componentBytes(acc, accessorIndex);
    forEachElement(acc, elemSize * components, [&](size_t i, const unsigned char* p) {
      for (int c = 0; c < components; ++c)
        out[i * components + c] =
            readComponent(p + c * elemSize, acc.componentType, acc.normalized);
    });
    return out;
  }

  std::vector<uint32_t> readIndices(int accessorIndex) const {
    const auto& acc = accessor(accessorIndex);
    if (acc.type != TINYGLTF_TYPE_SCALAR) bad("index accessor is not scalar");
    const size_t elemSize = componentBytes(acc, accessorIndex);
    std::vector<uint32_t> out(acc.count);
    forEachElement(acc, elemSize, [&](size_t i, const unsigned char* p) {
      switch (acc.componentType) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
          out[i] = *p;
          break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
          uint16_t v;
          std::memcpy(&v, p, 2);
          out[i] = v;
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
          std::memcpy(&out[i], p, 4);
          break;
        default:
          bad("index accessor has a non-integer component type");
      }
    });
    return out;
  }

  const tinygltf::Accessor& accessor(int index) const {
    if (index < 0 || static_cast<size_t>(index) >= model_.accessors.size())
      bad("accessor " + std::to_string(index) + " does not exist");
    return model_.accessors[index];
  }

 private:
  // Bytes a component of the accessor takes; an unknown component type is the file's error
  // (tinygltf answers -1, which as a size would wrap every offset computed from it).
  size_t componentBytes(const tinygltf::Accessor& acc, int accessorIndex) const {
    const int bytes = tinygltf::GetComponentSizeInBytes(acc.componentType);
    if (bytes <= 0)
      bad("accessor " + std::to_string(accessorIndex) + " has component type " +
          std::to_string(acc.componentType) + ", which glTF does not define");
    return static_cast<size_t>(bytes);
  }

  static int componentsOf(int type) {
    switch (type) {
      case TINYGLTF_TYPE_SCALAR:
        return 1;
      case TINYGLTF_TYPE_VEC2:
        return 2;
      case TINYGLTF_TYPE_VEC3:
        return 3;
      case TINYGLTF_TYPE_VEC4:
        return 4;
      default:
        return 0;
    }
  }

  static float readComponent(const unsigned char* p, int type, bool normalized) {
    switch (type) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float v;
        std::memcpy(&v, p, 4);
        return v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return normalized ? *p / 255.0f : *p;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t v;
        std::memcpy(&v, p, 2);
        return normalized ? v / 65535.0f : v;
      }
      case TINYGLTF_COMPONENT_TYPE_BYTE: {
        int8_t v;
        std::memcpy(&v, p, 1);
        return normalized ? std::max(v / 127.0f, -1.0f) : v;
      }
      case TINYGLTF_COMPONENT_TYPE_SHORT: {
        int16_t v;
        std::memcpy(&v, p, 2);
        return normalized ? std::max(v / 32767.0f, -1.0f) : v;
      }
      default:
        return 0.0f;
    }
  }

  // Visits each element's bytes after checking that the whole range lies inside the buffer:
  // a truncated or lying file is an error, never a read past the end.
  template <typename F>
  void forEachElement(const tinygltf::Accessor& acc, size_t elemBytes, F&& visit) const {
    if (acc.bufferView < 0 || static_cast<size_t>(acc.bufferView) >= model_.bufferViews.size())
      bad("accessor refers to a missing bufferView (sparse accessors are not supported)");
    const auto& view = model_.bufferViews[acc.bufferView];
    if (view.buffer < 0 || static_cast<size_t>(view.buffer) >= model_.buffers.size())
      bad("bufferView refers to a missing buffer");
    const auto& data = model_.buffers[view.buffer].data;
    const size_t stride = view.byteStride ? view.byteStride : elemBytes;
    const size_t start = view.byteOffset + acc.byteOffset;
    if (acc.count == 0) return;
    const size_t end = start + stride * (acc.count - 1) + elemBytes;
    if (end > data.size() || end > view.byteOffset + view.byteLength || elemBytes == 0)
      bad("accessor reads past the end of its buffer (" + std::to_string(end) + " > " +
          std::to_string(data.size()) + " bytes): the .bin file is missing or truncated");
    for (size_t i = 0; i < acc.count; ++i) visit(i, data.data() + start + i * stride);
  }

  const tinygltf::Model& model_;
  const std::string& path_;
};

}  // namespace dof
