// Validated reading of vertex data (see gltf_accessors.h).
#include "scene/gltf_accessors.h"

#include <cmath>
#include <cstring>

#include "scene/gltf_binary.h"

namespace dayflux::gltf {

namespace {

const char* componentTypeName(int t) {
  switch (t) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
      return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT:
      return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_INT:
      return "INT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      return "UNSIGNED_INT";
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return "FLOAT";
    case TINYGLTF_COMPONENT_TYPE_DOUBLE:
      return "DOUBLE";
  }
  return "an unknown component type";
}

const char* typeName(int t) {
  switch (t) {
    case TINYGLTF_TYPE_SCALAR:
      return "SCALAR";
    case TINYGLTF_TYPE_VEC2:
      return "VEC2";
    case TINYGLTF_TYPE_VEC3:
      return "VEC3";
    case TINYGLTF_TYPE_VEC4:
      return "VEC4";
    case TINYGLTF_TYPE_MAT2:
      return "MAT2";
    case TINYGLTF_TYPE_MAT3:
      return "MAT3";
    case TINYGLTF_TYPE_MAT4:
      return "MAT4";
  }
  return "an unknown type";
}

// Bytes of one unsigned index, or 0 for a component type indices may not have.
size_t indexSize(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      return 4;
  }
  return 0;
}

uint32_t readIndex(const unsigned char* p, size_t size) {
  if (size == 1) return p[0];
  if (size == 2) {
    uint16_t v;
    std::memcpy(&v, p, 2);
    return v;
  }
  return readU32(p);
}

}  // namespace

bool finite(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

const tinygltf::BufferView& AccessorReader::bufferView(int view, const std::string& who) const {
  if (view < 0 || size_t(view) >= model_.bufferViews.size()) {
    diag_.fail(who, doesNotExist("bufferView", view, model_.bufferViews.size(), "buffer views"));
  }
  return model_.bufferViews[size_t(view)];
}

const unsigned char* AccessorReader::viewRange(int view, size_t offset, size_t bytes,
                                               const std::string& who) const {
  const tinygltf::BufferView& bv = bufferView(view, who);
  const std::string element = indexed("bufferViews", size_t(view));
  if (bv.buffer < 0 || size_t(bv.buffer) >= model_.buffers.size()) {
    diag_.fail(element, doesNotExist("buffer", bv.buffer, model_.buffers.size(), "buffers"));
  }
  const tinygltf::Buffer& buffer = model_.buffers[size_t(bv.buffer)];
  if (!viewInsideBuffer(bv, buffer)) {
    diag_.fail(element, "byteOffset " + std::to_string(bv.byteOffset) + " + byteLength " +
                            std::to_string(bv.byteLength) + " lies outside " +
                            indexed("buffers", size_t(bv.buffer)) + " (" +
                            std::to_string(buffer.data.size()) + " bytes)");
  }
  size_t end = 0;
  if (!checkedAdd(offset, bytes, end) || end > bv.byteLength) {
    diag_.fail(who, "its data (" + std::to_string(bytes) + " bytes from byte " +
                        std::to_string(offset) + ") runs past the end of " + element +
                        " (byteLength " + std::to_string(bv.byteLength) + ")");
  }
  return buffer.data.data() + bv.byteOffset + offset;
}

AccessorReader::Elements AccessorReader::locate(int accessor, size_t element_size,
                                                const std::string& who) const {
  const tinygltf::Accessor& acc = model_.accessors[size_t(accessor)];
  // Data behind an accessor is bounded by the file's size, but an accessor with no bufferView
  // (zeros) is not: a count limit keeps a tiny file from asking for gigabytes.
  const size_t limit = max_triangles_ * 3 + 2;
  if (acc.count > limit) {
    diag_.fail(who, "count " + std::to_string(acc.count) + " exceeds the limit of " +
                        std::to_string(limit) + " elements (3 x LoadOptions::max_triangles)");
  }
  Elements e;
  e.count = acc.count;
  if (acc.bufferView == -1) return e;
  const tinygltf::BufferView& bv = bufferView(acc.bufferView, who);
  e.stride = bv.byteStride != 0 ? bv.byteStride : element_size;
  if (e.stride < element_size) {
    diag_.fail(indexed("bufferViews", size_t(acc.bufferView)),
               "byteStride " + std::to_string(bv.byteStride) + " is smaller than the " +
                   std::to_string(element_size) + "-byte elements of " +
                   indexed("accessors", size_t(accessor)));
  }
  size_t span = 0;
  if (acc.count > 0) {
    size_t steps = 0;
    if (!checkedMul(e.stride, acc.count - 1, steps) || !checkedAdd(steps, element_size, span)) {
      diag_.fail(who, "count " + std::to_string(acc.count) + " overflows the buffer arithmetic");
    }
  }
  size_t end = 0;
  if (!checkedAdd(acc.byteOffset, span, end) || end > bv.byteLength) {
    // Checked separately from viewRange to name the arithmetic that went wrong.
    viewRange(acc.bufferView, 0, 0, who);  // the view itself must lie in its buffer
    diag_.fail(who, "byteOffset " + std::to_string(acc.byteOffset) + " + byteStride " +
                        std::to_string(e.stride) + " x (count " + std::to_string(acc.count) +
                        " - 1) + " + std::to_string(element_size) + " bytes runs past the end of " +
                        indexed("bufferViews", size_t(acc.bufferView)) + " (byteLength " +
                        std::to_string(bv.byteLength) + ")");
  }
  e.data = viewRange(acc.bufferView, acc.byteOffset, span, who);
  return e;
}

// Sparse accessors: `count` replacements (index, value) applied over the base data.
template <class Put>
void AccessorReader::applySparse(int accessor, size_t element_size, const std::string& who,
                                 Put put) const {
  const tinygltf::Accessor& acc = model_.accessors[size_t(accessor)];
  if (!acc.sparse.isSparse) return;
  const int count = acc.sparse.count;
  if (count < 1 || size_t(count) > acc.count) {
    diag_.fail(who, "sparse.count " + std::to_string(count) + " is not within 1.." +
                        std::to_string(acc.count));
  }
  const size_t isize = indexSize(acc.sparse.indices.componentType);
  if (isize == 0) {
    diag_.fail(who, std::string("sparse.indices.componentType is ") +
                        componentTypeName(acc.sparse.indices.componentType) +
                        " (expected UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT)");
  }
  if (acc.sparse.indices.byteOffset < 0 || acc.sparse.values.byteOffset < 0) {
    diag_.fail(who, "negative sparse byteOffset");
  }
  const unsigned char* indices =
      viewRange(acc.sparse.indices.bufferView, size_t(acc.sparse.indices.byteOffset),
                size_t(count) * isize, who + " sparse.indices");
  const unsigned char* values =
      viewRange(acc.sparse.values.bufferView, size_t(acc.sparse.values.byteOffset),
                size_t(count) * element_size, who + " sparse.values");
  for (size_t k = 0; k < size_t(count); ++k) {
    const uint32_t target = readIndex(indices + k * isize, isize);
    if (target >= acc.count) {
      diag_.fail(who, "sparse index " + std::to_string(target) + " is out of range (count " +
                          std::to_string(acc.count) + ")");
    }
    put(target, values + k * element_size);
  }
}

std::vector<glm::dvec3> AccessorReader::positions(int accessor, const std::string& who) const {
  const tinygltf::Accessor& acc = model_.accessors[size_t(accessor)];
  if (acc.type != TINYGLTF_TYPE_VEC3 || acc.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) {
    diag_.fail(who, std::string("POSITION must be VEC3 of FLOAT, not ") + typeName(acc.type) +
                        " of " + componentTypeName(acc.componentType));
  }
  const Elements e = locate(accessor, 12, who);
  std::vector<glm::dvec3> out(e.count, glm::dvec3(0.0));
  auto get = [](const unsigned char* p) {
    float f[3];
    std::memcpy(f, p, 12);
    return glm::dvec3(f[0], f[1], f[2]);
  };
  if (e.data != nullptr) {
    for (size_t i = 0; i < e.count; ++i) out[i] = get(e.data + i * e.stride);
  }
  applySparse(accessor, 12, who, [&](uint32_t i, const unsigned char* p) { out[i] = get(p); });
  for (size_t i = 0; i < out.size(); ++i) {
    if (!finite(out[i])) {
      diag_.fail(who, "position " + std::to_string(i) + " is not finite " + formatVec(out[i]));
    }
  }
  return out;
}

std::vector<uint32_t> AccessorReader::indices(int accessor, const std::string& who) const {
  const tinygltf::Accessor& acc = model_.accessors[size_t(accessor)];
  const size_t isize = indexSize(acc.componentType);
  if (acc.type != TINYGLTF_TYPE_SCALAR || isize == 0) {
    diag_.fail(who, std::string("indices must be SCALAR of UNSIGNED_BYTE, UNSIGNED_SHORT or "
                                "UNSIGNED_INT, not ") +
                        typeName(acc.type) + " of " + componentTypeName(acc.componentType));
  }
  const Elements e = locate(accessor, isize, who);
  std::vector<uint32_t> out(e.count, 0);
  if (e.data != nullptr) {
    for (size_t i = 0; i < e.count; ++i) out[i] = readIndex(e.data + i * e.stride, isize);
  }
  applySparse(accessor, isize, who,
              [&](uint32_t i, const unsigned char* p) { out[i] = readIndex(p, isize); });
  return out;
}

}  // namespace dayflux::gltf
