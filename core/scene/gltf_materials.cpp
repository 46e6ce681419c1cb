#include "scene/gltf_materials.h"

#include <cmath>
#include <glm/gtc/type_ptr.hpp>

namespace dof {
namespace {

// KHR_texture_transform: translation · rotation · scale, as the extension's text gives them.
glm::mat3 uvTransform(const tinygltf::ExtensionMap& extensions, int& texCoord) {
  auto it = extensions.find("KHR_texture_transform");
  if (it == extensions.end()) return glm::mat3(1.0f);
  const tinygltf::Value& t = it->second;
  auto pair = [&](const char* key, glm::vec2 fallback) {
    if (!t.Has(key) || !t.Get(key).IsArray() || t.Get(key).ArrayLen() != 2) return fallback;
    return glm::vec2(t.Get(key).Get(0).GetNumberAsDouble(), t.Get(key).Get(1).GetNumberAsDouble());
  };
  const glm::vec2 offset = pair("offset", {0, 0}), scale = pair("scale", {1, 1});
  const float r = t.Has("rotation") ? float(t.Get("rotation").GetNumberAsDouble()) : 0.0f;
  if (t.Has("texCoord")) texCoord = t.Get("texCoord").GetNumberAsInt();
  const glm::mat3 translation(1, 0, 0, 0, 1, 0, offset.x, offset.y, 1);
  const glm::mat3 rotation(std::cos(r), -std::sin(r), 0, std::sin(r), std::cos(r), 0, 0, 0, 1);
  const glm::mat3 scaling(scale.x, 0, 0, 0, scale.y, 0, 0, 0, 1);
  return translation * rotation * scaling;
}

class MaterialReader {
 public:
  MaterialReader(const tinygltf::Model& model, int index, const GltfReader& reader,
                 std::vector<std::string>& warnings)
      : model_(model), index_(index), reader_(reader), warnings_(warnings) {}

  TextureRef texture(int textureIndex, int texCoord, const tinygltf::ExtensionMap& extensions,
                     const char* field) const {
    if (textureIndex < 0) return {};
    const std::string where = "material " + std::to_string(index_) + " " + field;
    if (static_cast<size_t>(textureIndex) >= model_.textures.size())
      reader_.bad(where + ": texture " + std::to_string(textureIndex) + " does not exist");
    const int source = model_.textures[textureIndex].source;
    if (source < 0 || static_cast<size_t>(source) >= model_.images.size())
      reader_.bad(where + ": texture " + std::to_string(textureIndex) + " has no image (source " +
                  std::to_string(source) + ")");
    TextureRef ref;
    ref.image = source;
    ref.uvTransform = uvTransform(extensions, texCoord);
    if (texCoord != 0)
      warnings_.push_back(where + " reads TEXCOORD_" + std::to_string(texCoord) +
                          "; only TEXCOORD_0 is read");
    return ref;
  }

  Material read() const {
    const tinygltf::Material& m = model_.materials[index_];
    Material out;
    const auto& pbr = m.pbrMetallicRoughness;
    if (pbr.baseColorFactor.size() == 4)
      out.baseColor = glm::vec4(glm::make_vec4(pbr.baseColorFactor.data()));
    out.metallic = static_cast<float>(pbr.metallicFactor);
    out.roughness = static_cast<float>(pbr.roughnessFactor);
    out.baseColorTexture = texture(pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord,
                                   pbr.baseColorTexture.extensions, "baseColorTexture");
    out.metallicRoughnessTexture =
        texture(pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord,
                pbr.metallicRoughnessTexture.extensions, "metallicRoughnessTexture");
    out.normalTexture = texture(m.normalTexture.index, m.normalTexture.texCoord,
                                m.normalTexture.extensions, "normalTexture");
    out.normalScale = static_cast<float>(m.normalTexture.scale);
    out.occlusionTexture = texture(m.occlusionTexture.index, m.occlusionTexture.texCoord,
                                   m.occlusionTexture.extensions, "occlusionTexture");
    out.occlusionStrength = static_cast<float>(m.occlusionTexture.strength);
    out.emissiveTexture = texture(m.emissiveTexture.index, m.emissiveTexture.texCoord,
                                  m.emissiveTexture.extensions, "emissiveTexture");
    if (m.emissiveFactor.size() == 3)
      out.emissive = glm::vec3(glm::make_vec3(m.emissiveFactor.data()));
    if (const tinygltf::Value* v =
            extensionField(m, "KHR_materials_emissive_strength", "emissiveStrength"))
      out.emissive *= static_cast<float>(v->GetNumberAsDouble());
    if (const tinygltf::Value* v =
            extensionField(m, "KHR_materials_transmission", "transmissionFactor"))
      out.transmission = std::clamp(static_cast<float>(v->GetNumberAsDouble()), 0.0f, 1.0f);
    out.unlit = m.extensions.count("KHR_materials_unlit") > 0;
    if (m.alphaMode == "MASK") out.alphaMode = AlphaMode::Mask;
    if (m.alphaMode == "BLEND") out.alphaMode = AlphaMode::Blend;
    out.alphaCutoff = static_cast<float>(m.alphaCutoff);
    out.doubleSided = m.doubleSided;
    return out;
  }

 private:
  static const tinygltf::Value* extensionField(const tinygltf::Material& m, const char* extension,
                                               const char* field) {
    auto it = m.extensions.find(extension);
    if (it == m.extensions.end() || !it->second.Has(field)) return nullptr;
    return &it->second.Get(field);
  }

  const tinygltf::Model& model_;
  int index_;
  const GltfReader& reader_;
  std::vector<std::string>& warnings_;
};

}  // namespace

Material convertGltfMaterial(const tinygltf::Model& model, int materialIndex,
                             const GltfReader& reader, std::vector<std::string>& warnings) {
  return MaterialReader(model, materialIndex, reader, warnings).read();
}

}  // namespace dof
