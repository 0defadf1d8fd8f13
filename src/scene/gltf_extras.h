#pragma once
// What dayflux itself reads from glTF `extras`: the role tag extras.dayflux.role, which nodes,
// meshes and materials may carry (docs/scene-conventions.md, Roles). Parsed in one place so that
// all three accept and refuse the same things; which of them wins is the loader's business.
#include <tiny_gltf.h>

#include <optional>
#include <string>

#include "scene/gltf_diagnostics.h"
#include "scene/scene.h"

namespace dayflux::gltf {

// The role in `extras` of the element named `owner` (e.g. "nodes[3]"); nullopt when there is
// none. Anything but one of the four role names is an InputError.
std::optional<Role> roleFrom(const tinygltf::Value& extras, const std::string& owner,
                             const Diagnostics& diag);

// The diffusing shade in extras.dayflux.shade of node `owner` ({"group", "transmittance",
// "reflectance", "operable"}, as the --materials key), or switched glazing ({"group",
// "closed_glazing", "operable"}, closed_glazing then holding the glTF material's index for the
// loader to convert); nullopt when there is none.
std::optional<ShadeGroup> shadeFrom(const tinygltf::Value& extras, const std::string& owner,
                                    const Diagnostics& diag);

}  // namespace dayflux::gltf
