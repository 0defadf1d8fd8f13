// The glTF file as tinygltf parses it (see gltf_container.h).
//
// tinygltf 2.7 has a few holes that a malformed file can reach before we see the model: its GLB
// reader (see readGlb) and its image decoder (see keepEncodedImage). Those steps are done here
// in its place; the rest of the parse is left to it and its errors are reworded (failParse).
#include "scene/gltf_container.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <memory>
#include <new>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "scene/gltf_binary.h"

namespace dayflux::gltf {

namespace {

// tinygltf turns `extras`/`extensions` into its Value type recursively; JSON nested deeper than
// this would overflow the stack there, so it is refused before tinygltf sees it.
constexpr int kMaxJsonNesting = 512;
constexpr uint32_t kGlbMagic = 0x46546C67;      // "glTF"
constexpr uint32_t kGlbChunkJson = 0x4E4F534A;  // "JSON"
constexpr uint32_t kGlbChunkBin = 0x004E4942;   // "BIN\0"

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
  std::vector<std::vector<unsigned char>>* encoded = nullptr;  // GltfFile::images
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
    if (!viewInsideBuffer(view, buffer)) {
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
  std::vector<std::vector<unsigned char>>& encoded = *store->encoded;
  if (encoded.size() <= size_t(image_index)) encoded.resize(size_t(image_index) + 1);
  if (bytes != nullptr && size > 0) encoded[size_t(image_index)].assign(bytes, bytes + size);
  return true;
}

std::vector<unsigned char> readWholeFile(const Diagnostics& diag) {
  std::error_code ec;
  if (std::filesystem::is_directory(diag.path(), ec)) {
    diag.fail("", "is a directory, not a glTF file");
  }
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(diag.path().c_str(), "rb"),
                                                    &std::fclose);
  if (!f) diag.fail("", std::string("cannot open: ") + std::strerror(errno));
  std::vector<unsigned char> data;
  unsigned char chunk[1 << 16];
  for (;;) {
    const size_t n = std::fread(chunk, 1, sizeof chunk, f.get());
    data.insert(data.end(), chunk, chunk + n);
    if (n < sizeof chunk) break;
    // tinygltf takes the length as an unsigned int.
    if (data.size() > UINT_MAX) diag.fail("", "the file is larger than 4 GiB");
  }
  if (std::ferror(f.get())) diag.fail("", std::string("cannot read: ") + std::strerror(errno));
  if (data.empty()) diag.fail("", "the file is empty");
  return data;
}

// Checks the GLB container (header, chunk lengths) ourselves and hands tinygltf a canonical
// copy. tinygltf's own check of the BIN chunk forgets the 8-byte chunk header, so a chunk
// length that runs to the very end of the file made it read 8 bytes past the data; it also
// rejects files the spec allows (unknown chunk types, which must be ignored; JSON padded with
// NULs by some old exporters).
std::vector<unsigned char> readGlb(Diagnostics& diag, std::vector<unsigned char> file) {
  const size_t size = file.size();
  if (size < 12) {
    diag.fail("",
              "truncated GLB: " + std::to_string(size) + " bytes, less than the 12-byte header");
  }
  const uint32_t version = readU32(&file[4]);
  const uint32_t length = readU32(&file[8]);
  if (version != 2) {
    diag.fail("", "GLB container version " + std::to_string(version) + " (expected 2)");
  }
  if (length > size) {
    diag.fail("", "truncated GLB: the header says " + std::to_string(length) +
                      " bytes, the file has " + std::to_string(size));
  }
  if (length < size) {
    diag.warn(std::to_string(size - length) + " bytes after the end of the GLB container ignored");
  }
  if (length < 20) diag.fail("", "truncated GLB: no room for the JSON chunk");
  const uint32_t json_length = readU32(&file[12]);
  if (readU32(&file[16]) != kGlbChunkJson) diag.fail("", "the first GLB chunk is not JSON");
  if (json_length == 0) diag.fail("", "the GLB JSON chunk is empty");
  if (json_length > length - 20) {
    diag.fail("", "truncated GLB: the JSON chunk (" + std::to_string(json_length) +
                      " bytes) runs past the end of the container");
  }
  size_t json_size = json_length;
  while (json_size > 0 && file[20 + json_size - 1] == 0) --json_size;  // NUL padding
  if (json_size == 0) diag.fail("", "the GLB JSON chunk is empty");

  // Chunks after JSON: the first BIN chunk is the binary buffer, others are ignored.
  size_t pos = 20 + size_t(json_length);
  size_t bin_pos = 0, bin_size = 0;
  bool has_bin = false;
  while (length - pos >= 8) {
    const uint32_t chunk_length = readU32(&file[pos]);
    const uint32_t chunk_type = readU32(&file[pos + 4]);
    if (chunk_length > length - pos - 8) {
      diag.fail("", "truncated GLB: the chunk at byte " + std::to_string(pos) + " (" +
                        std::to_string(chunk_length) +
                        " bytes) runs past the end of the container");
    }
    if (chunk_type == kGlbChunkBin && !has_bin) {
      has_bin = true;
      bin_pos = pos + 8;
      bin_size = chunk_length;
    }
    pos += 8 + size_t(chunk_length);
  }
  if (pos != length) {
    diag.warn(std::to_string(length - pos) +
              " stray bytes at the end of the GLB container ignored");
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
  if (total > UINT_MAX) diag.fail("", "the GLB is larger than 4 GiB");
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

void checkJsonNesting(const Diagnostics& diag, const unsigned char* json, size_t size,
                      bool binary) {
  if (jsonNesting(json, size, kMaxJsonNesting) > kMaxJsonNesting) {
    diag.fail("", std::string(binary ? "the GLB's JSON" : "the JSON") + " is nested more than " +
                      std::to_string(kMaxJsonNesting) + " levels deep");
  }
}

// tinygltf stops at the first error and does not say where it was. The kind of object it was
// parsing shows in the message, and the objects of that kind parsed so far are in the model, so
// the failing one is the next.
[[noreturn]] void failParse(const Diagnostics& diag, const tinygltf::Model& model,
                            const std::string& err, const std::string& warn_text,
                            const std::string& hint = "") {
  std::string what = oneLine(err);
  if (what.empty()) what = oneLine(warn_text);
  if (what.empty()) what = "tinygltf could not parse the file";

  std::string element;
  const bool names_itself = what.find('[') != std::string::npos;
  auto has = [&](const char* s) { return what.find(s) != std::string::npos; };
  if (!names_itself) {
    if (has("BufferView") || has("bufferView") || has("byteStride")) {
      element = indexed("bufferViews", model.bufferViews.size());
    } else if (has("Buffer") || what.rfind("File ", 0) == 0 || has("'uri' is missing")) {
      element = indexed("buffers", model.buffers.size());
    } else if (has("ccessor")) {
      element = indexed("accessors", model.accessors.size());
    } else if (has("amera")) {
      element = indexed("cameras", model.cameras.size());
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
  diag.fail(element, what + hint);
}

void parse(Diagnostics& diag, GltfFile& file) {
  std::vector<unsigned char> data = readWholeFile(diag);
  const bool binary = data.size() >= 4 && readU32(data.data()) == kGlbMagic;
  if (binary) {
    data = readGlb(diag, std::move(data));
    checkJsonNesting(diag, &data[20], readU32(&data[12]), true);
  } else {
    checkJsonNesting(diag, data.data(), data.size(), false);
  }

  std::error_code ec;
  std::filesystem::path dir = std::filesystem::absolute(diag.path(), ec).parent_path();
  if (ec) dir = std::filesystem::path(diag.path()).parent_path();

  tinygltf::TinyGLTF gltf;
  tinygltf::FsCallbacks fs{&fileExistsBesideGltf, &tinygltf::ExpandFilePath,
                           &tinygltf::ReadWholeFile, &tinygltf::WriteWholeFile, nullptr};
  gltf.SetFsCallbacks(fs);
  ImageStore images{&file.model, &file.images};
  gltf.SetImageLoader(&keepEncodedImage, &images);

  std::string err, warn_text;
  bool ok = false;
  try {
    if (binary) {
      ok = gltf.LoadBinaryFromMemory(&file.model, &err, &warn_text, data.data(),
                                     static_cast<unsigned int>(data.size()), dir.string());
    } else {
      ok = gltf.LoadASCIIFromString(&file.model, &err, &warn_text,
                                    reinterpret_cast<const char*>(data.data()),
                                    static_cast<unsigned int>(data.size()), dir.string());
    }
  } catch (const std::bad_alloc&) {
    throw;  // out of memory is ours to report (exit 1), not the file's
  } catch (const std::exception& e) {
    // nlohmann::json and std::vector::at inside tinygltf throw on some malformed input.
    failParse(diag, file.model, std::string("malformed glTF: ") + e.what(), "");
  } catch (...) {
    diag.fail("", "malformed glTF (the parser threw an unknown exception)");
  }
  if (!ok) {
    if (!binary && std::filesystem::path(diag.path()).extension() == ".glb") {
      failParse(diag, file.model, err, warn_text,
                " (the file is named .glb but does not start with the GLB magic 'glTF')");
    }
    failParse(diag, file.model, err, warn_text);
  }
  // On success tinygltf may still leave notes in `err`; both become warnings, one per line.
  for (const std::string* text : {&err, &warn_text}) {
    size_t begin = 0;
    while (begin < text->size()) {
      size_t end = text->find('\n', begin);
      if (end == std::string::npos) end = text->size();
      const std::string line = oneLine(text->substr(begin, end - begin));
      if (!line.empty()) diag.warn(line);
      begin = end + 1;
    }
  }
}

void checkAssetAndExtensions(Diagnostics& diag, const tinygltf::Model& model) {
  const std::string& version = model.asset.version;
  if (!(version == "2" || version.rfind("2.", 0) == 0)) {
    diag.fail("asset.version", inQuotes(version) + " is not glTF 2.x");
  }
  const std::string& min_version = model.asset.minVersion;
  if (!min_version.empty() && !(min_version == "2" || min_version.rfind("2.", 0) == 0)) {
    diag.fail("asset.minVersion", "the file needs glTF " + inQuotes(min_version));
  }
  // Extensions that only change appearance degrade gracefully; the others change or encode
  // geometry, and a file that requires them cannot be read correctly without them.
  auto harmless = [](const std::string& e) {
    return e.rfind("KHR_materials_", 0) == 0 || e == "KHR_texture_transform" ||
           e == "KHR_lights_punctual" || e == "KHR_texture_basisu" || e == "EXT_texture_webp" ||
           e == "MSFT_texture_dds" || e == "KHR_xmp_json_ld";
  };
  for (size_t i = 0; i < model.extensionsRequired.size(); ++i) {
    const std::string& e = model.extensionsRequired[i];
    if (!harmless(e)) {
      diag.fail(indexed("extensionsRequired", i),
                "the file requires extension " + inQuotes(e) + ", which dayflux does not support");
    }
  }
  for (const std::string& e : model.extensionsUsed) {
    if (e == "EXT_mesh_gpu_instancing") {
      diag.warn(
          "EXT_mesh_gpu_instancing is not supported: each node's mesh is placed once, by the "
          "node transform");
    }
  }
  if (!model.lights.empty()) {
    diag.warn(
        std::to_string(model.lights.size()) +
        " KHR_lights_punctual lights ignored: light sources are luminous (emissive) surfaces");
  }
}

}  // namespace

void readGltfFile(Diagnostics& diag, GltfFile& file) {
  parse(diag, file);
  checkAssetAndExtensions(diag, file.model);
}

}  // namespace dayflux::gltf
