#pragma once
// The glTF file as tinygltf parses it, and everything between the bytes on disk and that parse:
// reading the file, checking a GLB container ourselves, refusing JSON nested deeply enough to
// overflow tinygltf's stack, keeping images encoded until a material needs them, turning
// tinygltf's errors into our one-line messages, and refusing files of another glTF version or
// requiring extensions we lack. It keeps tinygltf's quirks out of the rest of the loader, which
// starts from the model in memory and re-checks whatever it uses (tinygltf checks little).
#include <tiny_gltf.h>

#include <vector>

#include "scene/gltf_diagnostics.h"

namespace dayflux::gltf {

struct GltfFile {
  tinygltf::Model model;
  // Encoded bytes of each image, by image index (empty or missing: none). tinygltf's decoder is
  // bypassed (see keepEncodedImage in gltf_container.cpp) so that only used textures are decoded.
  std::vector<std::vector<unsigned char>> images;
};

// Reads and parses diag.path() into `file` (empty on entry), then checks asset.version and
// extensionsRequired. Notes tinygltf leaves on success become warnings.
void readGltfFile(Diagnostics& diag, GltfFile& file);

}  // namespace dayflux::gltf
