#pragma once
// Bytes of a glTF file read as the little-endian values they encode, and size arithmetic that
// cannot overflow. Offsets and lengths come straight from the file, so both the GLB container
// and the accessor reader need exactly these checks; they live here so that there is one copy.
#include <tiny_gltf.h>

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace dayflux::gltf {

static_assert(std::endian::native == std::endian::little,
              "glTF binary data is little-endian and is read with memcpy");

inline bool checkedAdd(size_t a, size_t b, size_t& out) {
  return !__builtin_add_overflow(a, b, &out);
}
inline bool checkedMul(size_t a, size_t b, size_t& out) {
  return !__builtin_mul_overflow(a, b, &out);
}

inline uint32_t readU32(const unsigned char* p) {
  uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

// Whether `view` lies inside `buffer`, the buffer it names. tinygltf does not check this, and
// it is asked both before an image is handed over and before any accessor data is read.
inline bool viewInsideBuffer(const tinygltf::BufferView& view, const tinygltf::Buffer& buffer) {
  size_t end = 0;
  return checkedAdd(view.byteOffset, view.byteLength, end) && end <= buffer.data.size();
}

}  // namespace dayflux::gltf
