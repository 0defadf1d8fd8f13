// glTF 2.0 to the scene model (INTERFACE.md section 1; errors per section 4).
//
// tinygltf 2.7 parses the JSON and fetches buffers; everything it hands back is re-validated
// here, because it checks little of what it parses (accessor and buffer view ranges, index
// ranges, array lengths, node references) and has a few holes of its own that a malformed file
// can reach (see readGlb and keepEncodedImage). Decisions where INTERFACE.md is silent:
//
//  - Which nodes: the `scene` property's scene; without one, scenes[0] (with a warning when there
//    are several); without any scene, every root node (with a warning). A node is instanced once
//    even if several listed nodes reach it, always with its full parent chain applied.
//  - The node graph must be a forest: a node with two parents, a cycle or more than kMaxDepth
//    levels is an InputError (glTF requires strict trees; accepting a DAG would let a small file
//    expand exponentially).
//  - Only what the scene reaches is read and validated: meshes, accessors, materials and
//    textures that no instanced node uses are not looked at. Scene::materials therefore holds
//    the used materials in order of first use, synthesised ones (the default grey, default-glass
//    variants) among them; it is not indexed like the glTF's materials array.
//  - A `window` whose material has no KHR_materials_transmission gets a copy of the material
//    with the default glazing of daylight/glazing.h (Tn 0.88, ior 1.5, neutral tint) and a
//    warning: the role states the intent, and the file most likely comes from a modeller that
//    cannot write the extension.
//  - transmissionFactor above what a pane of that ior can transmit (2n / (n^2 + 1), e.g. 0.923
//    for n = 1.5; Blender writes 1 for clear glass) is lowered to that maximum with a warning.
//  - Reflectance >= 1 becomes 0.99 with a warning, issued only when a surface with an opaque role
//    uses the material (for glass the base colour is a tint, and white glass is normal).
//  - An emissiveTexture multiplies the emission by its mean like a base colour texture does;
//    transmissionTexture is ignored with a warning.
//  - Node roles apply to the node's own mesh only, not to its children (INTERFACE.md names the
//    node of the primitive).
//  - Warnings are one line each, without the file name (Scene::file carries it).
#include "scene/gltf_loader.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <glm/glm.hpp>
#include <limits>
#include <map>
#include <memory>
#include <new>
#include <numbers>
#include <optional>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "core/error.h"
#include "daylight/glazing.h"

namespace dayflux {

namespace {

static_assert(std::endian::native == std::endian::little,
              "glTF binary data is little-endian and is read with memcpy");

// Deeper node hierarchies than this are generated garbage, not buildings.
constexpr int kMaxDepth = 1024;
// tinygltf turns `extras`/`extensions` into its Value type recursively; JSON nested deeper than
// this would overflow the stack there, so it is refused before tinygltf sees it.
constexpr int kMaxJsonNesting = 512;
// Triangles smaller than this (m^2, after the node transforms) carry no light and make normals
// meaningless.
constexpr double kMinTriangleArea = 1e-12;
// A texture is only averaged; one larger than 8192 x 8192 would cost gigabytes to decode.
constexpr uint64_t kMaxTexturePixels = uint64_t(1) << 26;
// Reflectance is kept below 1 or radiosity never converges.
constexpr double kMaxReflectance = 0.99;
constexpr uint32_t kGlbMagic = 0x46546C67;      // "glTF"
constexpr uint32_t kGlbChunkJson = 0x4E4F534A;  // "JSON"
constexpr uint32_t kGlbChunkBin = 0x004E4942;   // "BIN\0"

std::string indexed(const char* array, size_t i) {
  return std::string(array) + "[" + std::to_string(i) + "]";
}

// Names and strings from the file go into one-line messages: no control characters, and no
// bytes that are not UTF-8 (parse errors quote what was read, which may be binary).
std::string printable(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    size_t n = c < 0x80             ? 1
               : (c & 0xE0) == 0xC0 ? 2
               : (c & 0xF0) == 0xE0 ? 3
               : (c & 0xF8) == 0xF0 ? 4
                                    : 0;
    bool valid = n > 0 && i + n <= s.size() && !(n == 2 && c < 0xC2);
    for (size_t k = 1; valid && k < n; ++k)
      valid = (static_cast<unsigned char>(s[i + k]) & 0xC0) == 0x80;
    if (!valid) {
      out += '?';
      ++i;
    } else if (n == 1) {
      out += (c < 0x20 || c == 0x7f) ? '?' : char(c);
      ++i;
    } else {
      out.append(s, i, n);
      i += n;
    }
  }
  return out;
}

std::string inQuotes(const std::string& s) {
  // Appends rather than "'" + ... + "'": GCC 12 at -O3 warns falsely (-Wrestrict) on that form.
  std::string out(1, '\'');
  out += printable(s);
  out += '\'';
  return out;
}

// tinygltf's messages can be several lines, and some quote a whole data URI (megabytes of
// base64): keep the first non-empty line, elide base64 payloads and cap the length.
std::string oneLine(const std::string& text) {
  size_t begin = 0;
  std::string line;
  while (begin < text.size()) {
    size_t end = text.find_first_of("\r\n", begin);
    if (end == std::string::npos) end = text.size();
    line = text.substr(begin, end - begin);
    if (line.find_first_not_of(" \t") != std::string::npos) break;
    line.clear();
    begin = end + 1;
  }
  std::string out;
  for (size_t i = 0; i < line.size();) {
    const size_t b64 = line.find(";base64,", i);
    if (b64 == std::string::npos) {
      out += line.substr(i);
      break;
    }
    const size_t payload = b64 + 8;
    size_t end = payload;
    while (end < line.size() && (std::isalnum(static_cast<unsigned char>(line[end])) ||
                                 line[end] == '+' || line[end] == '/' || line[end] == '=')) {
      ++end;
    }
    out += line.substr(i, payload - i);
    if (end - payload > 16) {
      out += "...";
    } else {
      out += line.substr(payload, end - payload);
    }
    i = end;
  }
  while (!out.empty() && (out.back() == ' ' || out.back() == '.')) out.pop_back();
  out = printable(out);
  constexpr size_t kMax = 300;
  if (out.size() > kMax) out = out.substr(0, kMax) + "...";
  return out;
}

bool checkedAdd(size_t a, size_t b, size_t& out) { return !__builtin_add_overflow(a, b, &out); }
bool checkedMul(size_t a, size_t b, size_t& out) { return !__builtin_mul_overflow(a, b, &out); }

uint32_t readU32(const unsigned char* p) {
  uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

uint32_t readBigEndian(const unsigned char* p, int bytes) {
  uint32_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | p[i];
  return v;
}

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

bool finite(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

std::string formatVec(const glm::dvec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%g, %g, %g)", v.x, v.y, v.z);
  return buf;
}

std::string formatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

double srgbToLinear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// Width and height from a PNG or JPEG header without decoding, so that a texture too large to be
// worth averaging is refused before stb allocates it. nullopt: not recognised (stb still tries).
std::optional<std::pair<uint32_t, uint32_t>> peekImageSize(const std::vector<unsigned char>& b) {
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (b.size() >= 24 && std::memcmp(b.data(), kPng, 8) == 0 &&
      std::memcmp(b.data() + 12, "IHDR", 4) == 0) {
    return std::make_pair(readBigEndian(&b[16], 4), readBigEndian(&b[20], 4));
  }
  if (b.size() >= 4 && b[0] == 0xFF && b[1] == 0xD8) {
    size_t pos = 2;
    while (pos + 4 <= b.size()) {
      if (b[pos] != 0xFF) return std::nullopt;
      const unsigned char marker = b[pos + 1];
      if (marker == 0xFF) {  // fill byte
        ++pos;
        continue;
      }
      if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD8)) {  // markers without a length
        pos += 2;
        continue;
      }
      const size_t length = readBigEndian(&b[pos + 2], 2);
      const bool sof =
          marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
      if (sof) {
        if (pos + 9 > b.size()) return std::nullopt;
        return std::make_pair(readBigEndian(&b[pos + 7], 2), readBigEndian(&b[pos + 5], 2));
      }
      if (length < 2) return std::nullopt;
      pos += 2 + length;
    }
  }
  return std::nullopt;
}

// Maximum nesting of arrays and objects in JSON text (strings skipped), stopping once `limit`
// is passed.
int jsonNesting(const unsigned char* s, size_t n, int limit) {
  int depth = 0, deepest = 0;
  bool in_string = false, escaped = false;
  for (size_t i = 0; i < n; ++i) {
    const unsigned char c = s[i];
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
      if (deepest > limit) return deepest;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return deepest;
}

// tinygltf first looks for an external file in the glTF's folder, then in the current
// directory. The second would silently pick up an unrelated file of the same name, so only
// absolute paths may exist: we pass the glTF's folder as an absolute path.
bool fileExistsBesideGltf(const std::string& path, void*) {
  std::error_code ec;
  const std::filesystem::path p(path);
  return p.is_absolute() && std::filesystem::is_regular_file(p, ec);
}

// Encoded image bytes kept by the image callback, decoded later only for the textures a used
// material needs.
struct ImageStore {
  const tinygltf::Model* model = nullptr;
  std::vector<std::vector<unsigned char>> encoded;  // by image index; empty: none
};

// Replaces tinygltf's decoder, which (1) decodes every image in the file, used or not, (2) fails
// the whole load when one embedded image cannot be decoded, where we only want a warning, and
// (3) is handed `&buffer.data[bufferView.byteOffset]` with bufferView.byteLength without any
// check that the view lies inside the buffer. Here the range is checked against the model
// tinygltf is filling (buffers and bufferViews are parsed before images) before a byte is read.
bool keepEncodedImage(tinygltf::Image* image, const int image_index, std::string* err, std::string*,
                      int, int, const unsigned char* bytes, int size, void* user_data) {
  auto* store = static_cast<ImageStore*>(user_data);
  if (image_index < 0) return false;
  if (image->bufferView >= 0) {
    // tinygltf has checked that the view and its buffer exist.
    const tinygltf::BufferView& view = store->model->bufferViews[size_t(image->bufferView)];
    const tinygltf::Buffer& buffer = store->model->buffers[size_t(view.buffer)];
    size_t end = 0;
    if (!checkedAdd(view.byteOffset, view.byteLength, end) || end > buffer.data.size()) {
      if (err) {
        *err += indexed("images", size_t(image_index)) + ": " +
                indexed("bufferViews", size_t(image->bufferView)) + " (byteOffset " +
                std::to_string(view.byteOffset) + ", byteLength " +
                std::to_string(view.byteLength) + ") lies outside " +
                indexed("buffers", size_t(view.buffer)) + " (" +
                std::to_string(buffer.data.size()) + " bytes)\n";
      }
      return false;
    }
  }
  if (store->encoded.size() <= size_t(image_index)) store->encoded.resize(size_t(image_index) + 1);
  if (bytes != nullptr && size > 0) store->encoded[size_t(image_index)].assign(bytes, bytes + size);
  return true;
}

// A primitive's triangles as vertex indices into its positions, before any node transform:
// read once per primitive however many nodes instance the mesh.
struct LocalPrimitive {
  bool usable = false;  // false: skipped, already warned about
  int position_accessor = -1;
  std::vector<glm::dvec3> positions;
  std::vector<std::array<uint32_t, 3>> triangles;
};

struct MaterialInfo {
  bool reflectance_clamped = false;
  bool clamp_warned = false;
  int glazed_variant = -1;  // Scene index of its copy with the default glazing
};

class Loader {
 public:
  Loader(const std::string& path, const LoadOptions& options) : path_(path), options_(options) {}

  Scene load();

 private:
  [[noreturn]] void fail(const std::string& element, const std::string& what) const {
    throw InputError(path_, element, what);
  }
  void warn(const std::string& message) { scene_.warnings.push_back(message); }

  // Reading and parsing.
  std::vector<unsigned char> readWholeFile() const;
  std::vector<unsigned char> readGlb(std::vector<unsigned char> file);
  void checkJsonNesting(const unsigned char* json, size_t size, bool binary) const;
  void parse();
  [[noreturn]] void failParse(const std::string& err, const std::string& warn_text,
                              const std::string& hint = "") const;
  void checkAssetAndExtensions();

  // Node graph.
  void checkNodeGraph();
  std::vector<int> sceneRoots();
  glm::dmat4 localTransform(int node) const;
  void traverse(const std::vector<int>& roots);

  // Data.
  const unsigned char* viewRange(int view, size_t offset, size_t bytes,
                                 const std::string& who) const;
  struct Elements {
    const unsigned char* data = nullptr;  // nullptr: no bufferView, all zeros
    size_t stride = 0;
    size_t count = 0;
  };
  Elements locate(int accessor, size_t element_size, const std::string& who) const;
  template <class Put>
  void applySparse(int accessor, size_t element_size, const std::string& who, Put put) const;
  std::vector<glm::dvec3> readPositions(int accessor, const std::string& who) const;
  std::vector<uint32_t> readIndices(int accessor, const std::string& who) const;
  const LocalPrimitive& localPrimitive(int mesh, int primitive);

  // Instances.
  void addMeshInstance(int node, const glm::dmat4& world);
  void addCamera(int node, const glm::dmat4& world);
  std::optional<Role> roleFrom(const tinygltf::Value& extras, const std::string& owner) const;

  // Materials.
  int sceneMaterial(int gltf_material, const std::string& user);
  int defaultMaterial();
  int glazedVariant(int scene_material);
  std::optional<double> numberIn(const tinygltf::Value& object, const std::string& key,
                                 const std::string& element) const;
  glm::dvec3 colourFactor(const std::vector<double>& factor, size_t n,
                          const std::string& element) const;
  std::optional<glm::dvec3> textureMean(int texture, const std::string& element);

  const std::string path_;
  const LoadOptions options_;
  tinygltf::Model model_;
  ImageStore images_;
  Scene scene_;

  std::vector<int> parent_;
  std::map<std::pair<int, int>, LocalPrimitive> local_;
  std::map<int, int> material_index_;        // glTF material -> Scene::materials index
  std::vector<MaterialInfo> material_info_;  // parallel to Scene::materials
  int default_material_ = -1;
  std::map<int, std::optional<glm::dvec3>> texture_mean_;  // by image index
  size_t surfaces_without_material_ = 0;
  std::string first_surface_without_material_;
  bool warned_skin_ = false;
  size_t skipped_primitives_ = 0;
};

// --- Reading and parsing ---------------------------------------------------------------------

std::vector<unsigned char> Loader::readWholeFile() const {
  std::error_code ec;
  if (std::filesystem::is_directory(path_, ec)) fail("", "is a directory, not a glTF file");
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path_.c_str(), "rb"), &std::fclose);
  if (!f) fail("", std::string("cannot open: ") + std::strerror(errno));
  std::vector<unsigned char> data;
  unsigned char chunk[1 << 16];
  for (;;) {
    const size_t n = std::fread(chunk, 1, sizeof chunk, f.get());
    data.insert(data.end(), chunk, chunk + n);
    if (n < sizeof chunk) break;
    // tinygltf takes the length as an unsigned int.
    if (data.size() > UINT_MAX) fail("", "the file is larger than 4 GiB");
  }
  if (std::ferror(f.get())) fail("", std::string("cannot read: ") + std::strerror(errno));
  if (data.empty()) fail("", "the file is empty");
  return data;
}

// Checks the GLB container (header, chunk lengths) ourselves and hands tinygltf a canonical
// copy. tinygltf's own check of the BIN chunk forgets the 8-byte chunk header, so a chunk
// length that runs to the very end of the file made it read 8 bytes past the data; it also
// rejects files the spec allows (unknown chunk types, which must be ignored; JSON padded with
// NULs by some old exporters).
std::vector<unsigned char> Loader::readGlb(std::vector<unsigned char> file) {
  const size_t size = file.size();
  if (size < 12) {
    fail("", "truncated GLB: " + std::to_string(size) + " bytes, less than the 12-byte header");
  }
  const uint32_t version = readU32(&file[4]);
  const uint32_t length = readU32(&file[8]);
  if (version != 2) fail("", "GLB container version " + std::to_string(version) + " (expected 2)");
  if (length > size) {
    fail("", "truncated GLB: the header says " + std::to_string(length) + " bytes, the file has " +
                 std::to_string(size));
  }
  if (length < size) {
    warn(std::to_string(size - length) + " bytes after the end of the GLB container ignored");
  }
  if (length < 20) fail("", "truncated GLB: no room for the JSON chunk");
  const uint32_t json_length = readU32(&file[12]);
  if (readU32(&file[16]) != kGlbChunkJson) fail("", "the first GLB chunk is not JSON");
  if (json_length == 0) fail("", "the GLB JSON chunk is empty");
  if (json_length > length - 20) {
    fail("", "truncated GLB: the JSON chunk (" + std::to_string(json_length) +
                 " bytes) runs past the end of the container");
  }
  size_t json_size = json_length;
  while (json_size > 0 && file[20 + json_size - 1] == 0) --json_size;  // NUL padding
  if (json_size == 0) fail("", "the GLB JSON chunk is empty");

  // Chunks after JSON: the first BIN chunk is the binary buffer, others are ignored.
  size_t pos = 20 + size_t(json_length);
  size_t bin_pos = 0, bin_size = 0;
  bool has_bin = false;
  while (length - pos >= 8) {
    const uint32_t chunk_length = readU32(&file[pos]);
    const uint32_t chunk_type = readU32(&file[pos + 4]);
    if (chunk_length > length - pos - 8) {
      fail("", "truncated GLB: the chunk at byte " + std::to_string(pos) + " (" +
                   std::to_string(chunk_length) + " bytes) runs past the end of the container");
    }
    if (chunk_type == kGlbChunkBin && !has_bin) {
      has_bin = true;
      bin_pos = pos + 8;
      bin_size = chunk_length;
    }
    pos += 8 + size_t(chunk_length);
  }
  if (pos != length) {
    warn(std::to_string(length - pos) + " stray bytes at the end of the GLB container ignored");
  }

  const bool canonical = json_size == json_length && json_length % 4 == 0 &&
                         (has_bin ? (bin_pos == 28 + size_t(json_length) && bin_size >= 4 &&
                                     bin_size % 4 == 0 && bin_pos + bin_size == length)
                                  : length == 20 + size_t(json_length)) &&
                         length == size;
  if (canonical) return file;

  // JSON padded with spaces and BIN with zeros to 4 bytes, as tinygltf insists; an empty BIN
  // chunk is left out (tinygltf rejects it; a buffer that needs it then fails with a message).
  const size_t json_padded = (json_size + 3) / 4 * 4;
  const size_t bin_padded = (bin_size + 3) / 4 * 4;
  const size_t total = 20 + json_padded + (bin_size > 0 ? 8 + bin_padded : 0);
  if (total > UINT_MAX) fail("", "the GLB is larger than 4 GiB");
  std::vector<unsigned char> out(total, 0);
  auto put = [&](size_t at, uint32_t v) { std::memcpy(&out[at], &v, 4); };
  put(0, kGlbMagic);
  put(4, 2);
  put(8, uint32_t(total));
  put(12, uint32_t(json_padded));
  put(16, kGlbChunkJson);
  std::memcpy(&out[20], &file[20], json_size);
  std::fill(out.begin() + 20 + std::ptrdiff_t(json_size),
            out.begin() + 20 + std::ptrdiff_t(json_padded), ' ');
  if (bin_size > 0) {
    put(20 + json_padded, uint32_t(bin_padded));
    put(24 + json_padded, kGlbChunkBin);
    std::memcpy(&out[28 + json_padded], &file[bin_pos], bin_size);
  }
  return out;
}

void Loader::checkJsonNesting(const unsigned char* json, size_t size, bool binary) const {
  if (jsonNesting(json, size, kMaxJsonNesting) > kMaxJsonNesting) {
    fail("", std::string(binary ? "the GLB's JSON" : "the JSON") + " is nested more than " +
                 std::to_string(kMaxJsonNesting) + " levels deep");
  }
}

// tinygltf stops at the first error and does not say where it was. The kind of object it was
// parsing shows in the message, and the objects of that kind parsed so far are in the model, so
// the failing one is the next.
[[noreturn]] void Loader::failParse(const std::string& err, const std::string& warn_text,
                                    const std::string& hint) const {
  std::string what = oneLine(err);
  if (what.empty()) what = oneLine(warn_text);
  if (what.empty()) what = "tinygltf could not parse the file";

  std::string element;
  const bool names_itself = what.find('[') != std::string::npos;
  auto has = [&](const char* s) { return what.find(s) != std::string::npos; };
  if (!names_itself) {
    if (has("BufferView") || has("bufferView") || has("byteStride")) {
      element = indexed("bufferViews", model_.bufferViews.size());
    } else if (has("Buffer") || what.rfind("File ", 0) == 0 || has("'uri' is missing")) {
      element = indexed("buffers", model_.buffers.size());
    } else if (has("ccessor")) {
      element = indexed("accessors", model_.accessors.size());
    } else if (has("amera")) {
      element = indexed("cameras", model_.cameras.size());
    }
  }
  if (what.rfind("File not found : data:", 0) == 0) {
    // Not a data URI tinygltf can decode (it wants base64), so it looked for a file.
    std::string uri = what.substr(17);
    if (uri.size() > 48) uri = uri.substr(0, 48) + "...";
    what = "cannot decode the data URI " + inQuotes(uri) + " (expected base64)";
  } else if (what.rfind("File not found : ", 0) == 0) {
    what = "external file " + inQuotes(what.substr(17)) + " not found next to the glTF";
  } else if (what.rfind("[json.exception.", 0) == 0) {
    const size_t close = what.find("] ");
    what = "invalid JSON: " + (close == std::string::npos ? what : what.substr(close + 2));
  }
  fail(element, what + hint);
}

void Loader::parse() {
  std::vector<unsigned char> data = readWholeFile();
  const bool binary = data.size() >= 4 && readU32(data.data()) == kGlbMagic;
  if (binary) {
    data = readGlb(std::move(data));
    checkJsonNesting(&data[20], readU32(&data[12]), true);
  } else {
    checkJsonNesting(data.data(), data.size(), false);
  }

  std::error_code ec;
  std::filesystem::path dir = std::filesystem::absolute(path_, ec).parent_path();
  if (ec) dir = std::filesystem::path(path_).parent_path();

  tinygltf::TinyGLTF gltf;
  tinygltf::FsCallbacks fs{&fileExistsBesideGltf, &tinygltf::ExpandFilePath,
                           &tinygltf::ReadWholeFile, &tinygltf::WriteWholeFile, nullptr};
  gltf.SetFsCallbacks(fs);
  images_.model = &model_;
  gltf.SetImageLoader(&keepEncodedImage, &images_);

  std::string err, warn_text;
  bool ok = false;
  try {
    if (binary) {
      ok = gltf.LoadBinaryFromMemory(&model_, &err, &warn_text, data.data(),
                                     static_cast<unsigned int>(data.size()), dir.string());
    } else {
      ok = gltf.LoadASCIIFromString(&model_, &err, &warn_text,
                                    reinterpret_cast<const char*>(data.data()),
                                    static_cast<unsigned int>(data.size()), dir.string());
    }
  } catch (const std::bad_alloc&) {
    throw;  // out of memory is ours to report (exit 1), not the file's
  } catch (const std::exception& e) {
    // nlohmann::json and std::vector::at inside tinygltf throw on some malformed input.
    failParse(std::string("malformed glTF: ") + e.what(), "");
  } catch (...) {
    fail("", "malformed glTF (the parser threw an unknown exception)");
  }
  if (!ok) {
    if (!binary && std::filesystem::path(path_).extension() == ".glb") {
      failParse(err, warn_text,
                " (the file is named .glb but does not start with the GLB magic 'glTF')");
    }
    failParse(err, warn_text);
  }
  // On success tinygltf may still leave notes in `err`; both become warnings, one per line.
  for (const std::string* text : {&err, &warn_text}) {
    size_t begin = 0;
    while (begin < text->size()) {
      size_t end = text->find('\n', begin);
      if (end == std::string::npos) end = text->size();
      const std::string line = oneLine(text->substr(begin, end - begin));
      if (!line.empty()) warn(line);
      begin = end + 1;
    }
  }
}

void Loader::checkAssetAndExtensions() {
  const std::string& version = model_.asset.version;
  if (!(version == "2" || version.rfind("2.", 0) == 0)) {
    fail("asset.version", inQuotes(version) + " is not glTF 2.x");
  }
  const std::string& min_version = model_.asset.minVersion;
  if (!min_version.empty() && !(min_version == "2" || min_version.rfind("2.", 0) == 0)) {
    fail("asset.minVersion", "the file needs glTF " + inQuotes(min_version));
  }
  // Extensions that only change appearance degrade gracefully; the others change or encode
  // geometry, and a file that requires them cannot be read correctly without them.
  auto harmless = [](const std::string& e) {
    return e.rfind("KHR_materials_", 0) == 0 || e == "KHR_texture_transform" ||
           e == "KHR_lights_punctual" || e == "KHR_texture_basisu" || e == "EXT_texture_webp" ||
           e == "MSFT_texture_dds" || e == "KHR_xmp_json_ld";
  };
  for (size_t i = 0; i < model_.extensionsRequired.size(); ++i) {
    const std::string& e = model_.extensionsRequired[i];
    if (!harmless(e)) {
      fail(indexed("extensionsRequired", i),
           "the file requires extension " + inQuotes(e) + ", which dayflux does not support");
    }
  }
  for (const std::string& e : model_.extensionsUsed) {
    if (e == "EXT_mesh_gpu_instancing") {
      warn(
          "EXT_mesh_gpu_instancing is not supported: each node's mesh is placed once, by the "
          "node transform");
    }
  }
  if (!model_.lights.empty()) {
    warn(std::to_string(model_.lights.size()) +
         " KHR_lights_punctual lights ignored: light sources are luminous (emissive) surfaces");
  }
}

// --- Node graph ------------------------------------------------------------------------------

void Loader::checkNodeGraph() {
  const size_t n = model_.nodes.size();
  parent_.assign(n, -1);
  for (size_t i = 0; i < n; ++i) {
    for (int c : model_.nodes[i].children) {
      if (c < 0 || size_t(c) >= n) {
        fail(indexed("nodes", i) + ".children",
             "node " + std::to_string(c) + " does not exist (" + std::to_string(n) + " nodes)");
      }
      if (size_t(c) == i) fail(indexed("nodes", i) + ".children", "the node is its own child");
      const int p = parent_[size_t(c)];
      if (p == int(i)) {
        fail(indexed("nodes", i) + ".children", indexed("nodes", size_t(c)) + " is listed twice");
      }
      if (p >= 0) {
        fail(indexed("nodes", size_t(c)), "is a child of both " + indexed("nodes", size_t(p)) +
                                              " and " + indexed("nodes", i) +
                                              " (a glTF node hierarchy must be a tree)");
      }
      parent_[size_t(c)] = int(i);
    }
  }
  // With at most one parent each, walking up from every node either reaches a root or loops.
  std::vector<int> depth(n, -1);  // -1 unknown, -2 on the current walk
  std::vector<size_t> walk;
  for (size_t i = 0; i < n; ++i) {
    walk.clear();
    int cur = int(i);
    while (cur >= 0 && depth[size_t(cur)] == -1) {
      depth[size_t(cur)] = -2;
      walk.push_back(size_t(cur));
      cur = parent_[size_t(cur)];
    }
    if (cur >= 0 && depth[size_t(cur)] == -2) {
      fail(indexed("nodes", size_t(cur)),
           "the node hierarchy has a cycle (the node is its own ancestor)");
    }
    int d = cur >= 0 ? depth[size_t(cur)] : -1;
    for (size_t k = walk.size(); k-- > 0;) {
      depth[walk[k]] = ++d;
      if (d > kMaxDepth) {
        fail(indexed("nodes", walk[k]),
             "the node hierarchy is more than " + std::to_string(kMaxDepth) + " levels deep");
      }
    }
  }
}

std::vector<int> Loader::sceneRoots() {
  std::vector<int> roots;
  std::string element;
  if (model_.defaultScene >= 0 || model_.defaultScene < -1) {
    if (model_.defaultScene < 0 || size_t(model_.defaultScene) >= model_.scenes.size()) {
      fail("scene", "scene " + std::to_string(model_.defaultScene) + " does not exist (" +
                        std::to_string(model_.scenes.size()) + " scenes)");
    }
    roots = model_.scenes[size_t(model_.defaultScene)].nodes;
    element = indexed("scenes", size_t(model_.defaultScene)) + ".nodes";
  } else if (!model_.scenes.empty()) {
    if (model_.scenes.size() > 1) {
      warn("no default scene ('scene' is not set): using scenes[0] of " +
           std::to_string(model_.scenes.size()));
    }
    roots = model_.scenes[0].nodes;
    element = "scenes[0].nodes";
  } else {
    for (size_t i = 0; i < model_.nodes.size(); ++i) {
      if (parent_[i] < 0) roots.push_back(int(i));
    }
    if (!roots.empty()) {
      warn("the file has no scenes: using all " + std::to_string(roots.size()) + " root nodes");
    }
  }
  for (int r : roots) {
    if (r < 0 || size_t(r) >= model_.nodes.size()) {
      fail(element, "node " + std::to_string(r) + " does not exist (" +
                        std::to_string(model_.nodes.size()) + " nodes)");
    }
  }
  return roots;
}

glm::dmat4 Loader::localTransform(int index) const {
  const tinygltf::Node& node = model_.nodes[size_t(index)];
  const std::string element = indexed("nodes", size_t(index));
  auto check = [&](const std::vector<double>& v, size_t n, const char* name) {
    if (v.empty()) return false;
    if (v.size() != n) {
      fail(element + "." + name,
           "expected " + std::to_string(n) + " numbers, got " + std::to_string(v.size()));
    }
    for (double x : v) {
      if (!std::isfinite(x)) fail(element + "." + name, "has a non-finite value");
    }
    return true;
  };
  if (check(node.matrix, 16, "matrix")) {
    glm::dmat4 m(1.0);
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) m[c][r] = node.matrix[size_t(c * 4 + r)];  // column-major
    }
    // glTF requires a TRS-decomposable matrix; a projective one would need a divide per vertex.
    if (std::abs(m[0][3]) > 1e-9 || std::abs(m[1][3]) > 1e-9 || std::abs(m[2][3]) > 1e-9 ||
        std::abs(m[3][3] - 1.0) > 1e-9) {
      fail(element + ".matrix", "not an affine transform (its last row must be 0 0 0 1)");
    }
    m[0][3] = m[1][3] = m[2][3] = 0.0;
    m[3][3] = 1.0;
    return m;
  }
  glm::dmat4 t(1.0), r(1.0), s(1.0);
  if (check(node.translation, 3, "translation")) {
    t[3] = glm::dvec4(node.translation[0], node.translation[1], node.translation[2], 1.0);
  }
  if (check(node.rotation, 4, "rotation")) {
    double x = node.rotation[0], y = node.rotation[1], z = node.rotation[2], w = node.rotation[3];
    const double norm = std::sqrt(x * x + y * y + z * z + w * w);
    if (!(norm > 1e-12)) fail(element + ".rotation", "is a zero quaternion");
    // Exporters round unit quaternions to float; normalising keeps the rotation a rotation.
    x /= norm, y /= norm, z /= norm, w /= norm;
    // r[column][row]
    r[0][0] = 1 - 2 * (y * y + z * z);
    r[0][1] = 2 * (x * y + z * w);
    r[0][2] = 2 * (x * z - y * w);
    r[1][0] = 2 * (x * y - z * w);
    r[1][1] = 1 - 2 * (x * x + z * z);
    r[1][2] = 2 * (y * z + x * w);
    r[2][0] = 2 * (x * z + y * w);
    r[2][1] = 2 * (y * z - x * w);
    r[2][2] = 1 - 2 * (x * x + y * y);
  }
  if (check(node.scale, 3, "scale")) {
    s[0][0] = node.scale[0];
    s[1][1] = node.scale[1];
    s[2][2] = node.scale[2];
  }
  return t * r * s;
}

void Loader::traverse(const std::vector<int>& roots) {
  const size_t n = model_.nodes.size();
  std::vector<glm::dmat4> world(n);
  std::vector<char> has_world(n, 0), instanced(n, 0);
  // World transform of a listed node through its real ancestors (which the scene may not list).
  auto worldOf = [&](int node) {
    std::vector<int> chain;
    for (int c = node; c >= 0 && !has_world[size_t(c)]; c = parent_[size_t(c)]) chain.push_back(c);
    for (size_t k = chain.size(); k-- > 0;) {
      const int c = chain[k];
      const int p = parent_[size_t(c)];
      world[size_t(c)] = (p >= 0 ? world[size_t(p)] : glm::dmat4(1.0)) * localTransform(c);
      has_world[size_t(c)] = 1;
    }
  };
  std::vector<int> stack;
  for (int root : roots) {
    if (instanced[size_t(root)]) continue;
    worldOf(root);
    stack.assign(1, root);
    while (!stack.empty()) {
      const int node = stack.back();
      stack.pop_back();
      if (instanced[size_t(node)]) continue;
      instanced[size_t(node)] = 1;
      if (!has_world[size_t(node)]) {
        world[size_t(node)] = world[size_t(parent_[size_t(node)])] * localTransform(node);
        has_world[size_t(node)] = 1;
      }
      roleFrom(model_.nodes[size_t(node)].extras, indexed("nodes", size_t(node)));
      addMeshInstance(node, world[size_t(node)]);
      addCamera(node, world[size_t(node)]);
      const std::vector<int>& children = model_.nodes[size_t(node)].children;
      for (size_t k = children.size(); k-- > 0;) stack.push_back(children[k]);
    }
  }
}

// --- Accessors -------------------------------------------------------------------------------

const unsigned char* Loader::viewRange(int view, size_t offset, size_t bytes,
                                       const std::string& who) const {
  if (view < 0 || size_t(view) >= model_.bufferViews.size()) {
    fail(who, "bufferView " + std::to_string(view) + " does not exist (" +
                  std::to_string(model_.bufferViews.size()) + " buffer views)");
  }
  const tinygltf::BufferView& bv = model_.bufferViews[size_t(view)];
  const std::string element = indexed("bufferViews", size_t(view));
  if (bv.buffer < 0 || size_t(bv.buffer) >= model_.buffers.size()) {
    fail(element, "buffer " + std::to_string(bv.buffer) + " does not exist (" +
                      std::to_string(model_.buffers.size()) + " buffers)");
  }
  const tinygltf::Buffer& buffer = model_.buffers[size_t(bv.buffer)];
  size_t view_end = 0;
  if (!checkedAdd(bv.byteOffset, bv.byteLength, view_end) || view_end > buffer.data.size()) {
    fail(element, "byteOffset " + std::to_string(bv.byteOffset) + " + byteLength " +
                      std::to_string(bv.byteLength) + " lies outside " +
                      indexed("buffers", size_t(bv.buffer)) + " (" +
                      std::to_string(buffer.data.size()) + " bytes)");
  }
  size_t end = 0;
  if (!checkedAdd(offset, bytes, end) || end > bv.byteLength) {
    fail(who, "its data (" + std::to_string(bytes) + " bytes from byte " + std::to_string(offset) +
                  ") runs past the end of " + element + " (byteLength " +
                  std::to_string(bv.byteLength) + ")");
  }
  return buffer.data.data() + bv.byteOffset + offset;
}

Loader::Elements Loader::locate(int accessor, size_t element_size, const std::string& who) const {
  const tinygltf::Accessor& acc = model_.accessors[size_t(accessor)];
  // Data behind an accessor is bounded by the file's size, but an accessor with no bufferView
  // (zeros) is not: a count limit keeps a tiny file from asking for gigabytes.
  const size_t limit = options_.max_triangles * 3 + 2;
  if (acc.count > limit) {
    fail(who, "count " + std::to_string(acc.count) + " exceeds the limit of " +
                  std::to_string(limit) + " elements (3 x LoadOptions::max_triangles)");
  }
  Elements e;
  e.count = acc.count;
  if (acc.bufferView == -1) return e;
  if (acc.bufferView < 0 || size_t(acc.bufferView) >= model_.bufferViews.size()) {
    fail(who, "bufferView " + std::to_string(acc.bufferView) + " does not exist (" +
                  std::to_string(model_.bufferViews.size()) + " buffer views)");
  }
  const tinygltf::BufferView* bv = &model_.bufferViews[size_t(acc.bufferView)];
  e.stride = bv->byteStride != 0 ? bv->byteStride : element_size;
  if (e.stride < element_size) {
    fail(indexed("bufferViews", size_t(acc.bufferView)),
         "byteStride " + std::to_string(bv->byteStride) + " is smaller than the " +
             std::to_string(element_size) + "-byte elements of " +
             indexed("accessors", size_t(accessor)));
  }
  size_t span = 0;
  if (acc.count > 0) {
    size_t steps = 0;
    if (!checkedMul(e.stride, acc.count - 1, steps) || !checkedAdd(steps, element_size, span)) {
      fail(who, "count " + std::to_string(acc.count) + " overflows the buffer arithmetic");
    }
  }
  size_t end = 0;
  if (!checkedAdd(acc.byteOffset, span, end) || end > bv->byteLength) {
    // Checked separately from viewRange to name the arithmetic that went wrong.
    viewRange(acc.bufferView, 0, 0, who);  // the view itself must lie in its buffer
    fail(who, "byteOffset " + std::to_string(acc.byteOffset) + " + byteStride " +
                  std::to_string(e.stride) + " x (count " + std::to_string(acc.count) + " - 1) + " +
                  std::to_string(element_size) + " bytes runs past the end of " +
                  indexed("bufferViews", size_t(acc.bufferView)) + " (byteLength " +
                  std::to_string(bv->byteLength) + ")");
  }
  e.data = viewRange(acc.bufferView, acc.byteOffset, span, who);
  return e;
}

// Sparse accessors: `count` replacements (index, value) applied over the base data.
template <class Put>
void Loader::applySparse(int accessor, size_t element_size, const std::string& who, Put put) const {
  const tinygltf::Accessor& acc = model_.accessors[size_t(accessor)];
  if (!acc.sparse.isSparse) return;
  const int count = acc.sparse.count;
  if (count < 1 || size_t(count) > acc.count) {
    fail(who, "sparse.count " + std::to_string(count) + " is not within 1.." +
                  std::to_string(acc.count));
  }
  const size_t isize = indexSize(acc.sparse.indices.componentType);
  if (isize == 0) {
    fail(who, std::string("sparse.indices.componentType is ") +
                  componentTypeName(acc.sparse.indices.componentType) +
                  " (expected UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT)");
  }
  if (acc.sparse.indices.byteOffset < 0 || acc.sparse.values.byteOffset < 0) {
    fail(who, "negative sparse byteOffset");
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
      fail(who, "sparse index " + std::to_string(target) + " is out of range (count " +
                    std::to_string(acc.count) + ")");
    }
    put(target, values + k * element_size);
  }
}

std::vector<glm::dvec3> Loader::readPositions(int accessor, const std::string& who) const {
  const tinygltf::Accessor& acc = model_.accessors[size_t(accessor)];
  if (acc.type != TINYGLTF_TYPE_VEC3 || acc.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) {
    fail(who, std::string("POSITION must be VEC3 of FLOAT, not ") + typeName(acc.type) + " of " +
                  componentTypeName(acc.componentType));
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
      fail(who, "position " + std::to_string(i) + " is not finite " + formatVec(out[i]));
    }
  }
  return out;
}

std::vector<uint32_t> Loader::readIndices(int accessor, const std::string& who) const {
  const tinygltf::Accessor& acc = model_.accessors[size_t(accessor)];
  const size_t isize = indexSize(acc.componentType);
  if (acc.type != TINYGLTF_TYPE_SCALAR || isize == 0) {
    fail(who, std::string("indices must be SCALAR of UNSIGNED_BYTE, UNSIGNED_SHORT or "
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

const LocalPrimitive& Loader::localPrimitive(int mesh, int primitive) {
  const auto key = std::make_pair(mesh, primitive);
  auto found = local_.find(key);
  if (found != local_.end()) return found->second;
  LocalPrimitive& lp = local_[key];

  const tinygltf::Mesh& m = model_.meshes[size_t(mesh)];
  const tinygltf::Primitive& prim = m.primitives[size_t(primitive)];
  const std::string element =
      indexed("meshes", size_t(mesh)) + "." + indexed("primitives", size_t(primitive));
  const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
  if (mode < TINYGLTF_MODE_TRIANGLES || mode > TINYGLTF_MODE_TRIANGLE_FAN) {
    static const char* const kNames[] = {"points", "lines", "line loop", "line strip"};
    warn(element + ": mode " + std::to_string(mode) +
         (mode >= 0 && mode < 4 ? std::string(" (") + kNames[mode] + ") is not triangles"
                                : std::string(" is not a glTF primitive mode")) +
         "; skipped");
    ++skipped_primitives_;
    return lp;
  }
  const auto pos_it = prim.attributes.find("POSITION");
  if (pos_it == prim.attributes.end()) {
    warn(element + ": no POSITION attribute; skipped");
    ++skipped_primitives_;
    return lp;
  }
  const int pa = pos_it->second;
  if (pa < 0 || size_t(pa) >= model_.accessors.size()) {
    fail(element + ".attributes.POSITION", "accessor " + std::to_string(pa) + " does not exist (" +
                                               std::to_string(model_.accessors.size()) +
                                               " accessors)");
  }
  lp.position_accessor = pa;
  lp.positions =
      readPositions(pa, indexed("accessors", size_t(pa)) + " (POSITION of " + element + ")");
  if (lp.positions.size() > std::numeric_limits<uint32_t>::max()) {
    fail(element, "more than 2^32 - 1 vertices");
  }

  std::vector<uint32_t> indices;
  const bool indexed_prim = prim.indices >= 0;
  if (prim.indices < -1 || (indexed_prim && size_t(prim.indices) >= model_.accessors.size())) {
    fail(element + ".indices", "accessor " + std::to_string(prim.indices) + " does not exist (" +
                                   std::to_string(model_.accessors.size()) + " accessors)");
  }
  if (indexed_prim) {
    const std::string who =
        indexed("accessors", size_t(prim.indices)) + " (indices of " + element + ")";
    indices = readIndices(prim.indices, who);
    for (size_t i = 0; i < indices.size(); ++i) {
      if (indices[i] >= lp.positions.size()) {
        fail(who, "index " + std::to_string(indices[i]) + " at element " + std::to_string(i) +
                      " is out of range (POSITION has " + std::to_string(lp.positions.size()) +
                      " vertices)");
      }
    }
  }
  const size_t n = indexed_prim ? indices.size() : lp.positions.size();
  auto vertex = [&](size_t i) { return indexed_prim ? indices[i] : uint32_t(i); };

  size_t triangles = 0;
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    triangles = n / 3;
    if (n % 3 != 0) {
      warn(element + ": " + std::to_string(n) + (indexed_prim ? " indices" : " vertices") +
           " is not a multiple of 3; the last " + std::to_string(n % 3) + " ignored");
    }
  } else {
    triangles = n >= 3 ? n - 2 : 0;
  }
  if (triangles > options_.max_triangles) {
    fail(element, std::to_string(triangles) + " triangles exceed the limit of " +
                      std::to_string(options_.max_triangles) + " (LoadOptions::max_triangles)");
  }
  lp.triangles.reserve(triangles);
  for (size_t t = 0; t < triangles; ++t) {
    if (mode == TINYGLTF_MODE_TRIANGLES) {
      lp.triangles.push_back({vertex(3 * t), vertex(3 * t + 1), vertex(3 * t + 2)});
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      // glTF: triangle i is (v_i, v_{i+1+i%2}, v_{i+2-i%2}), keeping every other one CCW.
      const size_t odd = t % 2;
      lp.triangles.push_back({vertex(t), vertex(t + 1 + odd), vertex(t + 2 - odd)});
    } else {
      // glTF: triangle i is (v_{i+1}, v_{i+2}, v_0).
      lp.triangles.push_back({vertex(t + 1), vertex(t + 2), vertex(0)});
    }
  }
  if (!prim.targets.empty()) {
    const bool weighted =
        std::any_of(m.weights.begin(), m.weights.end(), [](double w) { return w != 0.0; });
    if (weighted) warn(element + ": morph targets ignored (the base shape is used)");
  }
  lp.usable = true;
  return lp;
}

// --- Instances -------------------------------------------------------------------------------

std::optional<Role> Loader::roleFrom(const tinygltf::Value& extras,
                                     const std::string& owner) const {
  // tinygltf's Value::Get(key) asserts that the value is an object: test before every Get.
  if (!extras.IsObject() || !extras.Has("dayflux")) return std::nullopt;
  const tinygltf::Value& dayflux = extras.Get("dayflux");
  if (!dayflux.IsObject()) {
    if (dayflux.Type() == tinygltf::NULL_TYPE) return std::nullopt;  // {} or null
    fail(owner + ".extras.dayflux", "expected an object");
  }
  if (!dayflux.Has("role")) return std::nullopt;
  const tinygltf::Value& role = dayflux.Get("role");
  const std::string element = owner + ".extras.dayflux.role";
  if (!role.IsString()) fail(element, "expected a string");
  const std::string& name = role.Get<std::string>();
  const std::optional<Role> r = parseRole(name);
  if (!r) {
    fail(element,
         "unknown role " + inQuotes(name) + " (expected interior, exterior, window or opening)");
  }
  return r;
}

void Loader::addMeshInstance(int node_index, const glm::dmat4& world) {
  const tinygltf::Node& node = model_.nodes[size_t(node_index)];
  const std::string node_element = indexed("nodes", size_t(node_index));
  if (node.mesh == -1) return;
  if (node.mesh < 0 || size_t(node.mesh) >= model_.meshes.size()) {
    fail(node_element + ".mesh", "mesh " + std::to_string(node.mesh) + " does not exist (" +
                                     std::to_string(model_.meshes.size()) + " meshes)");
  }
  if (node.skin >= 0 && !warned_skin_) {
    warned_skin_ = true;
    warn(node_element + ": skins ignored (skinned meshes are placed by their node transform)");
  }
  const tinygltf::Mesh& mesh = model_.meshes[size_t(node.mesh)];
  const std::optional<Role> node_role = roleFrom(node.extras, node_element);
  const std::optional<Role> mesh_role = roleFrom(mesh.extras, indexed("meshes", size_t(node.mesh)));

  const glm::dmat3 linear(world);
  const glm::dvec3 translation(world[3]);
  // glTF: a transform with negative determinant mirrors the mesh, and the front stays the side
  // from which the transformed triangle appears counter-clockwise, so the order is reversed.
  const bool mirrored = glm::determinant(linear) < 0.0;

  for (size_t k = 0; k < mesh.primitives.size(); ++k) {
    const LocalPrimitive& lp = localPrimitive(node.mesh, int(k));
    if (!lp.usable) continue;
    const tinygltf::Primitive& prim = mesh.primitives[k];
    const std::string prim_element =
        indexed("meshes", size_t(node.mesh)) + "." + indexed("primitives", k);

    Surface surface;
    surface.name =
        (node.name.empty() ? "node " + std::to_string(node_index) : "node " + inQuotes(node.name)) +
        (mesh.name.empty() ? " mesh " + std::to_string(node.mesh)
                           : " mesh " + inQuotes(mesh.name)) +
        " primitive " + std::to_string(k);
    int material = -1;
    if (prim.material == -1) {
      material = defaultMaterial();
      if (surfaces_without_material_++ == 0) first_surface_without_material_ = surface.name;
    } else {
      material = sceneMaterial(prim.material, prim_element);
    }
    // Copies: glazedVariant below may grow scene_.materials.
    const std::optional<Role> material_role = scene_.materials[size_t(material)].role;
    const bool glazed = scene_.materials[size_t(material)].glazed;
    surface.role = node_role       ? *node_role
                   : mesh_role     ? *mesh_role
                   : material_role ? *material_role
                   : glazed        ? Role::Window
                                   : Role::Interior;
    if (surface.role == Role::Window && !glazed) {
      const bool first = material_info_[size_t(material)].glazed_variant < 0;
      const std::string name = scene_.materials[size_t(material)].name;
      material = glazedVariant(material);
      if (first) {
        warn(surface.name + ": role window but material " + inQuotes(name) +
             " has no KHR_materials_transmission; using clear glass (transmittance " +
             formatNumber(Glazing{}.normal_transmittance) + ", ior " + formatNumber(Glazing{}.ior) +
             ")");
      }
    }
    MaterialInfo& info = material_info_[size_t(material)];
    if (!isTransition(surface.role) && info.reflectance_clamped && !info.clamp_warned) {
      info.clamp_warned = true;
      warn("material " + inQuotes(scene_.materials[size_t(material)].name) +
           ": base colour reflectance of 1 or more lowered to " + formatNumber(kMaxReflectance) +
           " (radiosity does not converge with lossless surfaces)");
    }
    surface.material = material;

    const std::vector<glm::dvec3>& p = lp.positions;
    std::vector<glm::dvec3> q(p.size());
    for (size_t i = 0; i < p.size(); ++i) {
      q[i] = linear * p[i] + translation;
      if (!finite(q[i])) {
        fail(indexed("accessors", size_t(lp.position_accessor)) + " (POSITION of " + prim_element +
                 ")",
             "position " + std::to_string(i) + " is not finite after the transform of " +
                 node_element + " " + formatVec(q[i]));
      }
    }
    surface.triangles.reserve(lp.triangles.size());
    for (const auto& t : lp.triangles) {
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
        ++scene_.degenerate_triangles;
        continue;
      }
      Triangle tri{{q[t[0]], q[t[1]], q[t[2]]}};
      const double area = 0.5 * glm::length(glm::cross(tri.p[1] - tri.p[0], tri.p[2] - tri.p[0]));
      if (!(area >= kMinTriangleArea)) {
        ++scene_.degenerate_triangles;
        continue;
      }
      if (mirrored) std::swap(tri.p[1], tri.p[2]);
      surface.triangles.push_back(tri);
    }
    if (surface.triangles.empty()) continue;
    scene_.surfaces.push_back(std::move(surface));
    if (scene_.triangleCount() > options_.max_triangles) {
      fail("", "the scene has more than " + std::to_string(options_.max_triangles) +
                   " triangles (LoadOptions::max_triangles)");
    }
  }
}

void Loader::addCamera(int node_index, const glm::dmat4& world) {
  const tinygltf::Node& node = model_.nodes[size_t(node_index)];
  const std::string element = indexed("nodes", size_t(node_index));
  if (node.camera == -1) return;
  if (node.camera < 0 || size_t(node.camera) >= model_.cameras.size()) {
    fail(element + ".camera", "camera " + std::to_string(node.camera) + " does not exist (" +
                                  std::to_string(model_.cameras.size()) + " cameras)");
  }
  const tinygltf::Camera& cam = model_.cameras[size_t(node.camera)];
  const std::string cam_element = indexed("cameras", size_t(node.camera));
  if (cam.type != "perspective") {
    warn(element + ": " + cam.type + " camera " + cam_element +
         " skipped (only perspective cameras are used)");
    return;
  }
  const double yfov = cam.perspective.yfov;
  if (!(yfov > 0.0 && yfov < std::numbers::pi)) {
    warn(element + ": " + cam_element + " skipped: yfov " + formatNumber(yfov) +
         " is not within (0, pi) radians");
    return;
  }
  double aspect = cam.perspective.aspectRatio;
  if (aspect == 0.0) {  // absent: tinygltf leaves 0
    aspect = Camera{}.aspect;
  } else if (!(std::isfinite(aspect) && aspect > 0.0)) {
    warn(element + ": " + cam_element + ": aspectRatio " + formatNumber(aspect) +
         " is not positive; using " + formatNumber(Camera{}.aspect));
    aspect = Camera{}.aspect;
  }
  const glm::dmat3 linear(world);
  glm::dvec3 direction = linear * glm::dvec3(0, 0, -1);
  glm::dvec3 up = linear * glm::dvec3(0, 1, 0);
  const double dl = glm::length(direction);
  if (dl > 1e-12) direction /= dl;
  // A sheared or non-uniformly scaled node leaves up slanted: make it perpendicular to the view.
  up -= glm::dot(up, direction) * direction;
  const double ul = glm::length(up);
  if (ul > 1e-12) up /= ul;
  const glm::dvec3 position(world[3]);
  if (!(dl > 1e-12 && ul > 1e-12) || !finite(direction) || !finite(up) || !finite(position)) {
    warn(element + ": " + cam_element + " skipped: the node transform is degenerate");
    return;
  }
  Camera c;
  c.name = !node.name.empty()  ? printable(node.name)
           : !cam.name.empty() ? printable(cam.name)
                               : cam_element;
  c.position = position;
  c.direction = direction;
  c.up = up;
  c.yfov_degrees = yfov * 180.0 / std::numbers::pi;
  c.aspect = aspect;
  scene_.cameras.push_back(c);
}

// --- Materials -------------------------------------------------------------------------------

std::optional<double> Loader::numberIn(const tinygltf::Value& object, const std::string& key,
                                       const std::string& element) const {
  if (!object.IsObject() || !object.Has(key)) return std::nullopt;
  const tinygltf::Value& v = object.Get(key);
  if (!v.IsNumber()) fail(element, "expected a number");
  return v.GetNumberAsDouble();
}

glm::dvec3 Loader::colourFactor(const std::vector<double>& factor, size_t n,
                                const std::string& element) const {
  if (factor.size() != n) {
    fail(element,
         "expected " + std::to_string(n) + " numbers, got " + std::to_string(factor.size()));
  }
  for (double v : factor) {
    if (!(std::isfinite(v) && v >= 0.0)) {
      fail(element, "component " + formatNumber(v) + " is negative or not finite");
    }
  }
  return glm::dvec3(factor[0], factor[1], factor[2]);
}

std::optional<glm::dvec3> Loader::textureMean(int texture, const std::string& element) {
  if (texture < 0 || size_t(texture) >= model_.textures.size()) {
    fail(element, "texture " + std::to_string(texture) + " does not exist (" +
                      std::to_string(model_.textures.size()) + " textures)");
  }
  const int source = model_.textures[size_t(texture)].source;
  const std::string tex_element = indexed("textures", size_t(texture));
  if (source == -1) {
    warn(element + ": " + tex_element + " has no image in PNG or JPEG; the texture is ignored");
    return std::nullopt;
  }
  if (source < 0 || size_t(source) >= model_.images.size()) {
    fail(tex_element + ".source", "image " + std::to_string(source) + " does not exist (" +
                                      std::to_string(model_.images.size()) + " images)");
  }
  const auto cached = texture_mean_.find(source);
  if (cached != texture_mean_.end()) return cached->second;
  std::optional<glm::dvec3>& mean = texture_mean_[source];

  const std::string image_element = indexed("images", size_t(source));
  auto ignore = [&](const std::string& why) {
    warn(element + ": " + image_element + " " + why + "; the texture is ignored");
  };
  static const std::vector<unsigned char> kNone;
  const std::vector<unsigned char>& bytes =
      size_t(source) < images_.encoded.size() ? images_.encoded[size_t(source)] : kNone;
  if (bytes.empty()) {
    ignore("could not be loaded");
    return mean;
  }
  if (bytes.size() > size_t(INT_MAX)) {
    ignore("is larger than 2 GiB");
    return mean;
  }
  if (const auto size = peekImageSize(bytes)) {
    if (uint64_t(size->first) * size->second > kMaxTexturePixels) {
      ignore("is " + std::to_string(size->first) + " x " + std::to_string(size->second) +
             " pixels, too large to average");
      return mean;
    }
  }
  tinygltf::Image image;
  std::string err, warn_text;
  if (!tinygltf::LoadImageData(&image, source, &err, &warn_text, 0, 0, bytes.data(),
                               int(bytes.size()), nullptr) ||
      image.image.empty()) {
    ignore("cannot be decoded");
    return mean;
  }
  const size_t pixels = size_t(image.width) * size_t(image.height);
  const size_t channels = size_t(image.component);
  const size_t bytes_per = image.bits == 16 ? 2 : 1;
  if (image.width <= 0 || image.height <= 0 || channels < 1 || channels > 4 ||
      (image.bits != 8 && image.bits != 16) ||
      image.image.size() != pixels * channels * bytes_per) {
    ignore("decoded to an unexpected pixel layout");
    return mean;
  }
  // Base colour and emissive textures are sRGB-encoded: decode each texel, then average.
  static const std::array<double, 256> kLinear8 = [] {
    std::array<double, 256> t{};
    for (int i = 0; i < 256; ++i) t[size_t(i)] = srgbToLinear(i / 255.0);
    return t;
  }();
  auto texel = [&](size_t i, size_t c) -> double {
    const unsigned char* p = &image.image[(i * channels + c) * bytes_per];
    if (bytes_per == 1) return kLinear8[*p];
    uint16_t v;
    std::memcpy(&v, p, 2);
    return srgbToLinear(v / 65535.0);
  };
  glm::dvec3 sum(0.0);
  for (size_t i = 0; i < pixels; ++i) {
    if (channels >= 3) {
      sum += glm::dvec3(texel(i, 0), texel(i, 1), texel(i, 2));
    } else {
      sum += glm::dvec3(texel(i, 0));  // grey (+ alpha)
    }
  }
  mean = sum / double(pixels);
  return mean;
}

int Loader::sceneMaterial(int gltf_material, const std::string& user) {
  if (gltf_material < 0 || size_t(gltf_material) >= model_.materials.size()) {
    fail(user + ".material", "material " + std::to_string(gltf_material) + " does not exist (" +
                                 std::to_string(model_.materials.size()) + " materials)");
  }
  const auto found = material_index_.find(gltf_material);
  if (found != material_index_.end()) return found->second;

  const tinygltf::Material& gm = model_.materials[size_t(gltf_material)];
  const std::string el = indexed("materials", size_t(gltf_material));
  Material m;
  m.name = gm.name.empty() ? el : printable(gm.name);
  MaterialInfo info;

  const std::vector<double>& bcf = gm.pbrMetallicRoughness.baseColorFactor;
  glm::dvec3 base = colourFactor(bcf, 4, el + ".pbrMetallicRoughness.baseColorFactor");
  if (!std::isfinite(bcf[3])) {
    fail(el + ".pbrMetallicRoughness.baseColorFactor", "alpha is not finite");
  }
  if (gm.pbrMetallicRoughness.baseColorTexture.index >= 0) {
    if (const auto mean = textureMean(gm.pbrMetallicRoughness.baseColorTexture.index,
                                      el + ".pbrMetallicRoughness.baseColorTexture")) {
      base *= *mean;
    }
  }
  m.reflectance = base;
  for (int c = 0; c < 3; ++c) {
    if (m.reflectance[c] >= 1.0) {
      m.reflectance[c] = kMaxReflectance;
      info.reflectance_clamped = true;
    }
  }

  glm::dvec3 emissive = colourFactor(gm.emissiveFactor, 3, el + ".emissiveFactor");
  if (gm.emissiveTexture.index >= 0 && emissive != glm::dvec3(0.0)) {
    if (const auto mean = textureMean(gm.emissiveTexture.index, el + ".emissiveTexture")) {
      emissive *= *mean;
    }
  }
  double strength = 1.0;
  const auto strength_ext = gm.extensions.find("KHR_materials_emissive_strength");
  if (strength_ext != gm.extensions.end()) {
    const std::string e = el + ".extensions.KHR_materials_emissive_strength.emissiveStrength";
    strength = numberIn(strength_ext->second, "emissiveStrength", e).value_or(1.0);
    if (!(std::isfinite(strength) && strength >= 0.0)) {
      fail(e, formatNumber(strength) + " is negative or not finite");
    }
  }
  m.luminance = emissive * strength;

  const auto transmission_ext = gm.extensions.find("KHR_materials_transmission");
  if (transmission_ext != gm.extensions.end()) {
    const std::string e = el + ".extensions.KHR_materials_transmission";
    const std::optional<double> factor =
        numberIn(transmission_ext->second, "transmissionFactor", e + ".transmissionFactor");
    double tn = factor.value_or(0.0);  // the extension's default
    if (!factor) {
      warn(e +
           ": no transmissionFactor; the glazing transmits nothing (the extension's default "
           "of 0)");
    }
    if (!(tn >= 0.0 && tn <= 1.0)) {
      fail(e + ".transmissionFactor", formatNumber(tn) + " is not within [0, 1]");
    }
    if (transmission_ext->second.IsObject() &&
        transmission_ext->second.Has("transmissionTexture")) {
      warn(e + ": transmissionTexture ignored (transmissionFactor alone is used)");
    }
    double ior = 1.5;
    const auto ior_ext = gm.extensions.find("KHR_materials_ior");
    if (ior_ext != gm.extensions.end()) {
      const std::string ie = el + ".extensions.KHR_materials_ior.ior";
      ior = numberIn(ior_ext->second, "ior", ie).value_or(1.5);
      if (!(std::isfinite(ior) && ior >= 1.0)) {
        fail(ie, formatNumber(ior) + " is not a finite index of refraction of at least 1");
      }
    }
    const double max_tn = maxNormalTransmittance(ior);
    if (tn > max_tn) {
      warn(e + ".transmissionFactor " + formatNumber(tn) + " is more than a pane of ior " +
           formatNumber(ior) + " can transmit; using " + formatNumber(max_tn));
      tn = max_tn;
    }
    m.glazed = true;
    m.glazing.normal_transmittance = tn;
    m.glazing.ior = ior;
    m.glazing.tint = tintFrom(base, tn);
  }
  m.double_sided = gm.doubleSided;
  m.role = roleFrom(gm.extras, el);

  const int index = int(scene_.materials.size());
  scene_.materials.push_back(std::move(m));
  material_info_.push_back(info);
  material_index_[gltf_material] = index;
  return index;
}

int Loader::defaultMaterial() {
  if (default_material_ < 0) {
    Material m;
    m.name = "default grey";
    m.reflectance = glm::dvec3(0.5);
    default_material_ = int(scene_.materials.size());
    scene_.materials.push_back(m);
    material_info_.push_back({});
  }
  return default_material_;
}

int Loader::glazedVariant(int scene_material) {
  if (material_info_[size_t(scene_material)].glazed_variant < 0) {
    Material m = scene_.materials[size_t(scene_material)];
    m.name += " (default glazing)";
    m.glazed = true;
    m.glazing = Glazing{};
    const int index = int(scene_.materials.size());
    scene_.materials.push_back(std::move(m));
    MaterialInfo info = material_info_[size_t(scene_material)];
    info.glazed_variant = index;  // its own variant is itself
    material_info_.push_back(info);
    material_info_[size_t(scene_material)].glazed_variant = index;
  }
  return material_info_[size_t(scene_material)].glazed_variant;
}

// --- Top level -------------------------------------------------------------------------------

Scene Loader::load() {
  scene_.file = path_;
  parse();
  checkAssetAndExtensions();
  checkNodeGraph();
  traverse(sceneRoots());

  if (surfaces_without_material_ > 0) {
    warn(std::to_string(surfaces_without_material_) +
         (surfaces_without_material_ == 1 ? " surface has" : " surfaces have") +
         " no material (first: " + first_surface_without_material_ +
         "); using grey, reflectance 0.5");
  }
  if (scene_.degenerate_triangles > 0) {
    warn(std::to_string(scene_.degenerate_triangles) +
         " degenerate triangles (area below 1e-12 m2 or a repeated vertex) skipped");
  }
  if (scene_.surfaces.empty()) {
    std::string why;
    if (scene_.degenerate_triangles > 0 || skipped_primitives_ > 0) {
      std::string skipped;
      if (scene_.degenerate_triangles > 0) {
        skipped = std::to_string(scene_.degenerate_triangles) + " degenerate triangles";
      }
      if (skipped_primitives_ > 0) {
        skipped += (skipped.empty() ? "" : ", ") + std::to_string(skipped_primitives_) +
                   " primitives without triangles";
      }
      why = " (skipped: " + skipped + ")";
    } else if (model_.nodes.empty() && !model_.meshes.empty()) {
      why = " (it has meshes but no nodes placing them)";
    }
    fail("", "the scene has no triangles" + why);
  }
  return std::move(scene_);
}

}  // namespace

Scene loadGltf(const std::string& path, const LoadOptions& options) {
  return Loader(path, options).load();
}

}  // namespace dayflux
