// libFuzzer target: glTF (JSON) and GLB bytes through tinygltf and the flattener. A broken
// file must come back as an InputError; nothing may read out of bounds.
#include <cstddef>
#include <cstdint>
#include <string>

#include "base/error.h"
#include "scene/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    const dof::Scene scene = dof::loadGltfSceneFromMemory(bytes, "fuzz.gltf");
    // Every index the flattener kept must name a vertex.
    for (uint32_t i : scene.indices)
      if (i >= scene.vertices.size()) __builtin_trap();
  } catch (const dof::InputError&) {
  }
  return 0;
}
