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

  // Reads `count` elements of `components` floats, converting normalized integers. `use` names
  // what the accessor is for in messages ("POSITION of mesh 2").
  std::vector<float> readFloats(int accessorIndex, int components, const std::string& use) const {
    const auto& acc = accessor(accessorIndex);
    if (componentsOf(acc.type) != components)
      bad(named(accessorIndex, use) + " has " + std::to_string(componentsOf(acc.type)) +
          " components, expected " + std::to_string(components));
    const size_t elemSize = componentBytes(acc, accessorIndex);
    const Elements elements = checkedElements(acc, accessorIndex, use, elemSize * components);
    std::vector<float> out(acc.count * static_cast<size_t>(components));
    elements.forEach([&](size_t i, const unsigned char* p) {
      for (int c = 0; c < components; ++c)
        out[i * components + c] =
            readComponent(p + c * elemSize, acc.componentType, acc.normalized);
    });
    return out;
  }

  std::vector<uint32_t> readIndices(int accessorIndex, const std::string& use) const {
    const auto& acc = accessor(accessorIndex);
    if (acc.type != TINYGLTF_TYPE_SCALAR) bad(named(accessorIndex, use) + " is not scalar");
    const size_t elemSize = componentBytes(acc, accessorIndex);
    const Elements elements = checkedElements(acc, accessorIndex, use, elemSize);
    std::vector<uint32_t> out(acc.count);
    elements.forEach([&](size_t i, const unsigned char* p) {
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
          bad(named(accessorIndex, use) + " has a non-integer component type");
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

  struct Elements {
    const unsigned char* first;
    size_t stride;
    size_t count;
    template <typename F>
    void forEach(F&& visit) const {
      for (size_t i = 0; i < count; ++i) visit(i, first + i * stride);
    }
  };

  static std::string named(int accessorIndex, const std::string& use) {
    return "accessor " + std::to_string(accessorIndex) + " (" + use + ")";
  }

  // The accessor's elements, after checking that the whole range lies inside its buffer view
  // and buffer, before anything is allocated for them: a count that lies (10^9 elements in a
  // 36-byte view) is the file's error, found in microseconds, not after gigabytes are zeroed.
  Elements checkedElements(const tinygltf::Accessor& acc, int accessorIndex, const std::string& use,
                           size_t elemBytes) const {
    if (acc.bufferView < 0 || static_cast<size_t>(acc.bufferView) >= model_.bufferViews.size())
      bad(named(accessorIndex, use) +
          " refers to a missing bufferView (sparse accessors are not supported)");
    const auto& view = model_.bufferViews[acc.bufferView];
    if (view.buffer < 0 || static_cast<size_t>(view.buffer) >= model_.buffers.size())
      bad("bufferView " + std::to_string(acc.bufferView) + " refers to a missing buffer");
    const auto& data = model_.buffers[view.buffer].data;
    const size_t stride = view.byteStride ? view.byteStride : elemBytes;
    const size_t start = view.byteOffset + acc.byteOffset;
    if (acc.count == 0) return {nullptr, stride, 0};
    const size_t viewEnd = view.byteOffset + view.byteLength;
    // In long double so that count × stride cannot wrap for any count a file can state.
    const long double end = static_cast<long double>(start) +
                            static_cast<long double>(stride) * (acc.count - 1) +
                            static_cast<long double>(elemBytes);
    if (end > viewEnd)
      bad(named(accessorIndex, use) + ": count " + std::to_string(acc.count) + " × stride " +
          std::to_string(stride) + " bytes from byte " + std::to_string(start) +
          " passes the end of bufferView " + std::to_string(acc.bufferView) + " (" +
          std::to_string(viewEnd) + " bytes)");
    if (end > data.size())
      bad(named(accessorIndex, use) + " reads past the end of its buffer (" +
          std::to_string(static_cast<size_t>(end)) + " > " + std::to_string(data.size()) +
          " bytes): the .bin file is missing or truncated");
    return {data.data() + start, stride, acc.count};
  }

  const tinygltf::Model& model_;
  const std::string& path_;
};

}  // namespace dof
