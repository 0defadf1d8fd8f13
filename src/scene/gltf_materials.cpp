// glTF materials as Scene::materials (see gltf_materials.h).
#include "scene/gltf_materials.h"

#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "daylight/glazing.h"
#include "scene/gltf_extras.h"

namespace dayflux::gltf {

namespace {

// A texture is only averaged; one larger than 8192 x 8192 would cost gigabytes to decode.
constexpr uint64_t kMaxTexturePixels = uint64_t(1) << 26;
// Reflectance is kept below 1 or radiosity never converges.
constexpr double kMaxReflectance = 0.99;

uint32_t readBigEndian(const unsigned char* p, int bytes) {
  uint32_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | p[i];
  return v;
}

double srgbToLinear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

bool isPng(const std::vector<unsigned char>& b) {
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  return b.size() >= 8 && std::memcmp(b.data(), kPng, 8) == 0;
}

// Width and height from a PNG or JPEG header without decoding, so that a texture too large to be
// worth averaging is refused before stb allocates it. nullopt: not recognised (stb still tries).
std::optional<std::pair<uint32_t, uint32_t>> peekImageSize(const std::vector<unsigned char>& b) {
  if (b.size() >= 24 && isPng(b) &&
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

// Whether every chunk of a PNG lies within its bytes (up to IEND). stb_image grows its buffer to
// an IDAT chunk's declared length before reading it, so a 76-byte file declaring 2 GiB would make
// it reserve that much (tests/data/regressions/png-idat-length-past-end-allocates-2gb.gltf).
bool pngChunksFit(const std::vector<unsigned char>& b) {
  size_t pos = 8;
  while (pos + 8 <= b.size()) {
    const uint64_t length = readBigEndian(&b[pos], 4);
    if (length > b.size() - pos - 8 || b.size() - pos - 8 - length < 4) return false;  // + CRC
    const bool end = std::memcmp(&b[pos + 4], "IEND", 4) == 0;
    pos += 12 + size_t(length);
    if (end) return true;
  }
  return false;
}

}  // namespace

std::optional<double> MaterialTable::numberIn(const tinygltf::Value& object, const std::string& key,
                                              const std::string& element) const {
  if (!object.IsObject() || !object.Has(key)) return std::nullopt;
  const tinygltf::Value& v = object.Get(key);
  if (!v.IsNumber()) diag_.fail(element, "expected a number");
  return v.GetNumberAsDouble();
}

glm::dvec3 MaterialTable::colourFactor(const std::vector<double>& factor, size_t n,
                                       const std::string& element) const {
  if (factor.size() != n) {
    diag_.fail(element,
               "expected " + std::to_string(n) + " numbers, got " + std::to_string(factor.size()));
  }
  for (double v : factor) {
    if (!(std::isfinite(v) && v >= 0.0)) {
      diag_.fail(element, "component " + formatNumber(v) + " is negative or not finite");
    }
  }
  return glm::dvec3(factor[0], factor[1], factor[2]);
}

std::optional<glm::dvec3> MaterialTable::textureMean(int texture, const std::string& element) {
  if (texture < 0 || size_t(texture) >= model_.textures.size()) {
    diag_.fail(element, doesNotExist("texture", texture, model_.textures.size(), "textures"));
  }
  const int source = model_.textures[size_t(texture)].source;
  const std::string tex_element = indexed("textures", size_t(texture));
  if (source == -1) {
    diag_.warn(element + ": " + tex_element +
               " has no image in PNG or JPEG; the texture is ignored");
    return std::nullopt;
  }
  if (source < 0 || size_t(source) >= model_.images.size()) {
    diag_.fail(tex_element + ".source",
               doesNotExist("image", source, model_.images.size(), "images"));
  }
  const auto cached = texture_mean_.find(source);
  if (cached != texture_mean_.end()) return cached->second;
  std::optional<glm::dvec3>& mean = texture_mean_[source];

  const std::string image_element = indexed("images", size_t(source));
  auto ignore = [&](const std::string& why) {
    diag_.warn(element + ": " + image_element + " " + why + "; the texture is ignored");
  };
  static const std::vector<unsigned char> kNone;
  const std::vector<unsigned char>& bytes =
      size_t(source) < images_.size() ? images_[size_t(source)] : kNone;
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
  if (isPng(bytes) && !pngChunksFit(bytes)) {
    ignore("is a PNG with a chunk that runs past the end of its data");
    return mean;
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

int MaterialTable::sceneMaterial(int gltf_material, const std::string& user) {
  if (gltf_material < 0 || size_t(gltf_material) >= model_.materials.size()) {
    diag_.fail(user + ".material",
               doesNotExist("material", gltf_material, model_.materials.size(), "materials"));
  }
  const auto found = index_.find(gltf_material);
  if (found != index_.end()) return found->second;

  const tinygltf::Material& gm = model_.materials[size_t(gltf_material)];
  const std::string el = indexed("materials", size_t(gltf_material));
  Material m;
  m.name = gm.name.empty() ? el : printable(gm.name);
  Info info;

  const std::vector<double>& bcf = gm.pbrMetallicRoughness.baseColorFactor;
  glm::dvec3 base = colourFactor(bcf, 4, el + ".pbrMetallicRoughness.baseColorFactor");
  if (!std::isfinite(bcf[3])) {
    diag_.fail(el + ".pbrMetallicRoughness.baseColorFactor", "alpha is not finite");
  }
  // glTF limits the factors to [0, 1]; a reflectance above 1 would create light.
  for (size_t c = 0; c < 4; ++c) {
    if (bcf[c] > 1.0) {
      diag_.fail(el + ".pbrMetallicRoughness.baseColorFactor",
                 "material " + inQuotes(m.name) + ": component " + std::to_string(c) + " is " +
                     formatNumber(bcf[c]) +
                     ", above 1 (glTF allows 0 to 1; a diffuse reflectance above 1 creates light)");
    }
  }
  // What radiosity cannot model is treated as matte, and said so.
  const double metallic = gm.pbrMetallicRoughness.metallicFactor;
  const double roughness = gm.pbrMetallicRoughness.roughnessFactor;
  const bool glazing = gm.extensions.find("KHR_materials_transmission") != gm.extensions.end();
  // glTF's defaults are metallicFactor 1 and roughnessFactor 1: a material that gives neither is a
  // rough metal by the format's rules, and is said to be one. Glazing is not a surface here.
  if (glazing) {
  } else if (metallic >= 0.5) {
    diag_.warn("material " + inQuotes(m.name) + ": metallic (metallicFactor " +
               formatNumber(metallic) +
               "); treated as a matte (Lambertian) surface of its base colour");
  } else if (roughness < 0.3) {
    diag_.warn("material " + inQuotes(m.name) + ": glossy (roughnessFactor " +
               formatNumber(roughness) +
               "); treated as matte (Lambertian): its specular reflection is not modelled");
  }
  if (gm.alphaMode == "BLEND" && gm.extensions.find("KHR_materials_transmission") == gm.extensions.end()) {
    diag_.warn("material " + inQuotes(m.name) +
               ": alphaMode BLEND without KHR_materials_transmission; treated as opaque (give the "
               "material KHR_materials_transmission, or the role window, to make it glazing)");
  }
  if (gm.pbrMetallicRoughness.baseColorTexture.index >= 0) {
    if (const auto mean = textureMean(gm.pbrMetallicRoughness.baseColorTexture.index,
                                      el + ".pbrMetallicRoughness.baseColorTexture")) {
      base *= *mean;
      diag_.warn("material " + inQuotes(m.name) +
                 ": base colour texture averaged to its mean linear colour (" +
                 formatNumber(photopic(base)) + " photopic reflectance); the pattern is not modelled");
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
      diag_.fail(e, formatNumber(strength) + " is negative or not finite");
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
      diag_.warn(e +
                 ": no transmissionFactor; the glazing transmits nothing (the extension's default "
                 "of 0)");
    }
    if (!(tn >= 0.0 && tn <= 1.0)) {
      diag_.fail(e + ".transmissionFactor", formatNumber(tn) + " is not within [0, 1]");
    }
    if (transmission_ext->second.IsObject() &&
        transmission_ext->second.Has("transmissionTexture")) {
      diag_.warn(e + ": transmissionTexture ignored (transmissionFactor alone is used)");
    }
    double ior = 1.5;
    const auto ior_ext = gm.extensions.find("KHR_materials_ior");
    if (ior_ext != gm.extensions.end()) {
      const std::string ie = el + ".extensions.KHR_materials_ior.ior";
      ior = numberIn(ior_ext->second, "ior", ie).value_or(1.5);
      if (!(std::isfinite(ior) && ior >= 1.0)) {
        diag_.fail(ie, formatNumber(ior) + " is not a finite index of refraction of at least 1");
      }
    }
    const double max_tn = maxNormalTransmittance(ior);
    if (tn > max_tn) {
      diag_.warn(e + ".transmissionFactor " + formatNumber(tn) + " is more than a pane of ior " +
                 formatNumber(ior) + " can transmit; using " + formatNumber(max_tn));
      tn = max_tn;
    }
    m.glazed = true;
    m.glazing.normal_transmittance = tn;
    m.glazing.ior = ior;
    m.glazing.tint = tintFrom(base, tn);
  }
  m.double_sided = gm.doubleSided;
  m.role = roleFrom(gm.extras, el, diag_);

  const int index = int(materials_.size());
  materials_.push_back(std::move(m));
  info_.push_back(info);
  index_[gltf_material] = index;
  return index;
}

int MaterialTable::defaultMaterial() {
  if (default_material_ < 0) {
    Material m;
    m.name = "default grey";
    m.reflectance = glm::dvec3(0.5);
    default_material_ = int(materials_.size());
    materials_.push_back(m);
    info_.push_back({});
  }
  return default_material_;
}

int MaterialTable::glazedVariant(int scene_material) {
  if (info_[size_t(scene_material)].glazed_variant < 0) {
    Material m = materials_[size_t(scene_material)];
    m.name += " (default glazing)";
    m.glazed = true;
    m.glazing = Glazing{};
    const int index = int(materials_.size());
    materials_.push_back(std::move(m));
    Info info = info_[size_t(scene_material)];
    info.glazed_variant = index;  // its own variant is itself
    info_.push_back(info);
    info_[size_t(scene_material)].glazed_variant = index;
  }
  return info_[size_t(scene_material)].glazed_variant;
}

int MaterialTable::forRole(int material, Role role, const std::string& surface) {
  if (role == Role::Window && !materials_[size_t(material)].glazed) {
    const bool first = info_[size_t(material)].glazed_variant < 0;
    const std::string name = materials_[size_t(material)].name;
    material = glazedVariant(material);
    if (first) {
      diag_.warn(surface + ": role window but material " + inQuotes(name) +
                 " has no KHR_materials_transmission; using clear glass (transmittance " +
                 formatNumber(Glazing{}.normal_transmittance) + ", ior " +
                 formatNumber(Glazing{}.ior) + ")");
    }
  }
  Info& info = info_[size_t(material)];
  if (!isTransition(role) && info.reflectance_clamped && !info.clamp_warned) {
    info.clamp_warned = true;
    diag_.warn("material " + inQuotes(materials_[size_t(material)].name) +
               ": base colour reflectance of 1 or more lowered to " +
               formatNumber(kMaxReflectance) +
               " (radiosity does not converge with lossless surfaces)");
  }
  return material;
}

}  // namespace dayflux::gltf
