#pragma once
// Validated reading of vertex data: accessors, the buffer views behind them and their sparse
// substitutions, down to positions and indices. tinygltf checks none of the ranges involved
// (offsets, strides, counts, sparse indices), so every range is checked here, with a message
// naming the arithmetic that failed, before a byte is read.
#include <tiny_gltf.h>

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "scene/gltf_diagnostics.h"

namespace dayflux::gltf {

// No NaN or infinite component: demanded of every position, read or transformed.
bool finite(const glm::dvec3& v);

class AccessorReader {
 public:
  // `max_triangles` is LoadOptions::max_triangles, which also bounds accessor counts: an
  // accessor without a bufferView (all zeros) costs memory without costing file size.
  AccessorReader(const tinygltf::Model& model, const Diagnostics& diag, size_t max_triangles)
      : model_(model), diag_(diag), max_triangles_(max_triangles) {}

  // The accessor must exist; `who` names it in messages. POSITION: VEC3 of FLOAT, all finite.
  std::vector<glm::dvec3> positions(int accessor, const std::string& who) const;
  // SCALAR of an unsigned type; the caller checks them against its vertex count.
  std::vector<uint32_t> indices(int accessor, const std::string& who) const;

 private:
  struct Elements {
    const unsigned char* data = nullptr;  // nullptr: no bufferView, all zeros
    size_t stride = 0;
    size_t count = 0;
  };
  const tinygltf::BufferView& bufferView(int view, const std::string& who) const;
  const unsigned char* viewRange(int view, size_t offset, size_t bytes,
                                 const std::string& who) const;
  Elements locate(int accessor, size_t element_size, const std::string& who) const;
  template <class Put>
  void applySparse(int accessor, size_t element_size, const std::string& who, Put put) const;

  const tinygltf::Model& model_;
  const Diagnostics& diag_;
  const size_t max_triangles_;
};

}  // namespace dayflux::gltf
