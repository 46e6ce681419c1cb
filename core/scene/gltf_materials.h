#pragma once
// glTF materials to the scene's: metallic-roughness, its textures with KHR_texture_transform,
// KHR_materials_emissive_strength, KHR_materials_unlit and KHR_materials_transmission.
#include <tiny_gltf.h>

#include <vector>

#include "scene/gltf_accessors.h"
#include "scene/scene.h"

namespace dof {

// A texture that does not exist is
// the file's error, named by material and field; a texture set other than TEXCOORD_0 is warned
// of on `warnings` (only the first is read).
Material convertGltfMaterial(const tinygltf::Model& model, int materialIndex,
                             const GltfReader& reader, std::vector<std::string>& warnings);

}  // namespace dof
