#pragma once
// glTF materials as Scene::materials: factors, the KHR_materials_* extensions dayflux reads
// (transmission, ior, emissive strength), textures reduced to their mean, and the materials
// made up on the way (the default grey, default-glass variants). Also what using a material for
// a role implies, since that can add a material and warnings: a window needs glazing, and an
// opaque surface reports a reflectance that had to be lowered below 1.
#include <glm/glm.hpp>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "scene/gltf_container.h"
#include "scene/gltf_diagnostics.h"
#include "scene/scene.h"

namespace dayflux::gltf {

class MaterialTable {
 public:
  // Materials are appended to `materials` (Scene::materials) as they are first used.
  MaterialTable(const GltfFile& file, Diagnostics& diag, std::vector<Material>& materials)
      : model_(file.model), images_(file.images), diag_(diag), materials_(materials) {}

  // Index in `materials` of glTF material `gltf_material`, converted (and checked) on first
  // use; `user` names the primitive that refers to it.
  int sceneMaterial(int gltf_material, const std::string& user);
  // The grey of primitives without a material.
  int defaultMaterial();
  // The material a surface with `role` uses in place of `material`: for a window without
  // glazing, a copy with the default glazing (warned about once, naming `surface`). The first
  // opaque surface to use a material whose reflectance was lowered below 1 warns of that.
  int forRole(int material, Role role, const std::string& surface);

 private:
  // What a material's conversion left to be said when a surface uses it.
  struct Info {
    bool reflectance_clamped = false;
    bool clamp_warned = false;
    int glazed_variant = -1;  // index of its copy with the default glazing
  };

  int glazedVariant(int scene_material);
  std::optional<double> numberIn(const tinygltf::Value& object, const std::string& key,
                                 const std::string& element) const;
  glm::dvec3 colourFactor(const std::vector<double>& factor, size_t n,
                          const std::string& element) const;
  std::optional<glm::dvec3> textureMean(int texture, const std::string& element);

  const tinygltf::Model& model_;
  const std::vector<std::vector<unsigned char>>& images_;  // GltfFile::images
  Diagnostics& diag_;
  std::vector<Material>& materials_;
  std::map<int, int> index_;  // glTF material -> index in materials_
  std::vector<Info> info_;    // parallel to materials_
  int default_material_ = -1;
  std::map<int, std::optional<glm::dvec3>> texture_mean_;  // by image index
};

}  // namespace dayflux::gltf
