#pragma once
// glTF 2.0 (.gltf with embedded or external buffers, .glb) to the scene model.
#include <string>

#include "scene/scene.h"

namespace dayflux {

struct LoadOptions {
  // Optional upper bound on triangles, so an absurd file fails with a message instead of
  // exhausting memory.
  size_t max_triangles = 20'000'000;
};

// Loads `path`. Throws InputError("<path>", "<glTF element, e.g. meshes[2].primitives[0]>",
// "<what is wrong>") for anything malformed: unreadable file, invalid JSON or GLB container,
// accessors or buffer views pointing outside their data, wrong accessor types, indices out of
// range, NaN or infinite positions, an unknown extras.dayflux.role, an empty scene (no
// triangles). Non-triangle primitives and degenerate triangles are skipped with a warning.
//
// What the caller sees beyond docs/scene-conventions.md (the reasons are in gltf_loader.cpp):
//  - The nodes loaded are those of `scene`, else scenes[0], else every root node.
//  - Only what those nodes reach is read and validated. Scene::materials holds the materials
//    used, in order of first use, among them made-up ones (the default grey for primitives
//    without a material, a default-glass copy of a material used by a `window` without
//    KHR_materials_transmission). It is not indexed like the glTF's materials array.
//  - Scene::warnings: one line each, without the file name (that is Scene::file).
Scene loadGltf(const std::string& path, const LoadOptions& options = {});

}  // namespace dayflux
