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
Scene loadGltf(const std::string& path, const LoadOptions& options = {});

}  // namespace dayflux
