#include "io/mesh_glb.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <utility>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/math.h"

#ifndef DAYFLUX_VERSION
#define DAYFLUX_VERSION "unknown"
#endif

namespace dayflux {

namespace {

using Json = nlohmann::ordered_json;

constexpr uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr uint32_t kChunkJson = 0x4E4F534A;  // "JSON"
constexpr uint32_t kChunkBin = 0x004E4942;   // "BIN\0"
constexpr int kFloat = 5126, kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;
constexpr int kTriangles = 4;

constexpr double kExposurePercentile = 0.95;  // of the area
constexpr double kExposureTarget = 0.9;       // display value the percentile maps to

// JSON has no NaN or infinity; metadata that is not finite is written as null.
Json number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

// Area-weighted percentile of `values` (value, area); 0 when there is no area.
double weightedPercentile(std::vector<std::pair<double, double>> values, double fraction) {
  double total = 0;
  for (const auto& [v, a] : values) total += a;
  if (!(total > 0)) return 0;
  std::sort(values.begin(), values.end());
  double cumulative = 0;
  for (const auto& [v, a] : values) {
    cumulative += a;
    if (cumulative >= fraction * total) return v;
  }
  return values.back().first;
}

void appendBytes(std::string& out, const void* data, size_t n) {
  out.append(static_cast<const char*>(data), n);
}
void appendU32(std::string& out, uint32_t v) {
  const unsigned char b[4] = {static_cast<unsigned char>(v), static_cast<unsigned char>(v >> 8),
                              static_cast<unsigned char>(v >> 16),
                              static_cast<unsigned char>(v >> 24)};
  appendBytes(out, b, 4);
}
// Little-endian float (glTF's byte order) whatever the host's.
void appendF32(std::string& out, float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  appendU32(out, u);
}

// Accumulates the BIN chunk and the bufferViews/accessors that describe it.
class Binary {
 public:
  // A float accessor of `type` ("SCALAR", "VEC3") with `components` per element; with_bounds
  // adds min/max (computed from the float values written, as the spec requires them exact).
  int floats(const std::vector<float>& data, int components, const char* type, bool with_bounds) {
    const size_t count = data.size() / size_t(components);
    const int view = view_(data.size() * 4, kArrayBuffer);
    for (float f : data) appendF32(bin_, f);
    Json a;
    a["bufferView"] = view;
    a["componentType"] = kFloat;
    a["count"] = count;
    a["type"] = type;
    if (with_bounds && count > 0) {
      std::vector<float> lo(size_t(components), std::numeric_limits<float>::infinity());
      std::vector<float> hi(size_t(components), -std::numeric_limits<float>::infinity());
      for (size_t i = 0; i < count; ++i) {
        for (size_t c = 0; c < size_t(components); ++c) {
          lo[c] = std::min(lo[c], data[i * size_t(components) + c]);
          hi[c] = std::max(hi[c], data[i * size_t(components) + c]);
        }
      }
      a["min"] = Json::array();
      a["max"] = Json::array();
      for (size_t c = 0; c < size_t(components); ++c) {
        a["min"].push_back(double(lo[c]));
        a["max"].push_back(double(hi[c]));
      }
    }
    accessors_.push_back(a);
    return int(accessors_.size() - 1);
  }

  int indices(const std::vector<uint32_t>& data) {
    const int view = view_(data.size() * 4, kElementArrayBuffer);
    for (uint32_t i : data) appendU32(bin_, i);
    Json a;
    a["bufferView"] = view;
    a["componentType"] = kUnsignedInt;
    a["count"] = data.size();
    a["type"] = "SCALAR";
    accessors_.push_back(a);
    return int(accessors_.size() - 1);
  }

  const std::string& bytes() const { return bin_; }
  const Json& views() const { return views_; }
  const Json& accessors() const { return accessors_; }

 private:
  // Every component is 4 bytes, so each view starts 4-byte aligned without padding.
  int view_(size_t length, int target) {
    Json v;
    v["buffer"] = 0;
    v["byteOffset"] = bin_.size();
    v["byteLength"] = length;
    v["target"] = target;
    views_.push_back(v);
    return int(views_.size() - 1);
  }

  std::string bin_;
  Json views_ = Json::array();
  Json accessors_ = Json::array();
};

Json material(Role role) {
  Json m;
  m["name"] = std::string("dayflux ") + roleName(role);
  Json pbr;
  if (role == Role::Window) {
    pbr["baseColorFactor"] = Json::array({0.55, 0.65, 0.75, 0.3});
  } else if (role == Role::Opening) {
    pbr["baseColorFactor"] = Json::array({0.55, 0.65, 0.75, 0.15});
  } else {
    pbr["baseColorFactor"] = Json::array({1.0, 1.0, 1.0, 1.0});
  }
  pbr["metallicFactor"] = 0.0;
  pbr["roughnessFactor"] = 1.0;
  m["pbrMetallicRoughness"] = pbr;
  if (isTransition(role)) {
    m["alphaMode"] = "BLEND";
    m["doubleSided"] = true;
  }
  m["extensions"]["KHR_materials_unlit"] = Json::object();
  m["extras"]["dayflux"]["role"] = roleName(role);
  return m;
}

Json metadata(const SolveResult& r, double exposure, const GlbInfo& info) {
  Json d;
  d["version"] = DAYFLUX_VERSION;
  d["exposure"] = number(exposure);
  d["exposure_meaning"] = "COLOR_0 = clamp(exposure * luminance, 0, 1), luminance in cd/m2";
  Json units;
  units["POSITION"] = "m";
  units["COLOR_0"] = "linear display value, exposure * luminance (cd/m2)";
  units["_ILLUMINANCE"] = "lx (photopic)";
  units["_EXITANCE"] = "lm/m2 (photopic)";
  d["units"] = units;
  Json sky;
  sky["model"] = r.daylight.sky ? r.daylight.sky->model().name() : "none";
  sky["description"] = r.daylight.description;
  sky["diffuse_horizontal_lux"] = number(r.daylight.diffuse_horizontal);
  sky["global_horizontal_lux"] = number(r.daylight.global_horizontal);
  sky["ground_reflectance"] = number(r.daylight.ground_reflectance);
  d["sky"] = sky;
  Json sun;
  sun["present"] = r.daylight.sun.up;
  sun["altitude_deg"] = number(r.daylight.sun.altitude * 180 / kPiValue);
  sun["azimuth_deg"] = number(r.daylight.sun.azimuth * 180 / kPiValue);
  sun["direct_normal_lux"] = number(r.daylight.sun.up ? r.daylight.sun.direct_normal : 0.0);
  d["sun"] = sun;
  d["elements"] = r.mesh.elements.size();
  d["vertices"] = info.vertices;
  d["triangles"] = info.triangles;
  return d;
}

void appendChunk(std::string& out, uint32_t type, std::string data, char pad) {
  while (data.size() % 4 != 0) data.push_back(pad);
  appendU32(out, uint32_t(data.size()));
  appendU32(out, type);
  out += data;
}

}  // namespace

double automaticExposure(const Mesh& mesh, const std::vector<glm::dvec3>& exitance) {
  DAYFLUX_CHECK_EQ(exitance.size(), mesh.elements.size());
  std::vector<std::pair<double, double>> interior, opaque;
  for (size_t j = 0; j < mesh.elements.size(); ++j) {
    const Element& e = mesh.elements[j];
    const double l = photopic(exitance[j]) / kPiValue;
    if (isTransition(e.role) || !(e.area > 0) || !std::isfinite(l)) continue;
    opaque.emplace_back(l, e.area);
    if (e.role == Role::Interior) interior.emplace_back(l, e.area);
  }
  for (const auto* set : {&interior, &opaque}) {
    const double l95 = weightedPercentile(*set, kExposurePercentile);
    const double exposure = kExposureTarget / l95;
    if (l95 > 0 && std::isfinite(exposure) && exposure > 0) return exposure;
  }
  return 1;
}

std::string meshGlb(const SolveResult& result, const GlbOptions& options, GlbInfo* info) {
  const Mesh& mesh = result.mesh;
  DAYFLUX_CHECK_EQ(result.exitance.size(), mesh.elements.size());
  DAYFLUX_CHECK_EQ(result.irradiance.size(), mesh.elements.size());
  const double exposure = options.exposure > 0 && std::isfinite(options.exposure)
                              ? options.exposure
                              : automaticExposure(mesh, result.exitance);
  const std::vector<glm::dvec3> exitance = interpolateToVertices(mesh, result.exitance);
  const std::vector<glm::dvec3> irradiance = interpolateToVertices(mesh, result.irradiance);

  Binary bin;
  Json primitives = Json::array();
  Json materials = Json::array();
  GlbInfo out;
  out.exposure = exposure;
  constexpr uint32_t kUnused = std::numeric_limits<uint32_t>::max();
  std::vector<uint32_t> local(mesh.vertices.size(), kUnused);
  for (int ri = 0; ri < kRoleCount; ++ri) {
    const Role role = Role(ri);
    if (role == Role::Exterior && !options.include_exterior) continue;
    std::vector<uint32_t> used;  // mesh vertex of each primitive vertex
    std::vector<uint32_t> indices;
    size_t elements = 0;
    double area = 0;
    for (const Element& e : mesh.elements) {
      if (e.role != role) continue;
      ++elements;
      area += e.area;
      uint32_t v[4];
      for (int k = 0; k < e.corners; ++k) {
        uint32_t& l = local[e.vertex[k]];
        if (l == kUnused) {
          l = uint32_t(used.size());
          used.push_back(e.vertex[k]);
        }
        v[k] = l;
      }
      indices.insert(indices.end(), {v[0], v[1], v[2]});
      if (e.corners == 4) indices.insert(indices.end(), {v[0], v[2], v[3]});
    }
    for (uint32_t m : used) local[m] = kUnused;
    if (indices.empty()) continue;

    const bool colours = !isTransition(role);
    std::vector<float> position, normal, colour, lux, lm;
    position.reserve(used.size() * 3);
    normal.reserve(used.size() * 3);
    for (uint32_t m : used) {
      const glm::dvec3& p = mesh.vertices[m];
      position.insert(position.end(), {float(p.x), float(p.y), float(p.z)});
      glm::dvec3 n = mesh.vertex_normals[m];
      const double len = glm::length(n);
      n = len > 0 ? n / len : glm::dvec3(0, 1, 0);
      normal.insert(normal.end(), {float(n.x), float(n.y), float(n.z)});
      if (colours) {
        for (int c = 0; c < 3; ++c) {
          const double value = exposure * exitance[m][c] / kPiValue;
          colour.push_back(float(std::isfinite(value) ? std::clamp(value, 0.0, 1.0) : 0.0));
        }
      }
      lux.push_back(float(photopic(irradiance[m])));
      lm.push_back(float(photopic(exitance[m])));
    }

    Json attributes;
    attributes["POSITION"] = bin.floats(position, 3, "VEC3", true);
    attributes["NORMAL"] = bin.floats(normal, 3, "VEC3", false);
    if (colours) attributes["COLOR_0"] = bin.floats(colour, 3, "VEC3", false);
    attributes["_ILLUMINANCE"] = bin.floats(lux, 1, "SCALAR", true);
    attributes["_EXITANCE"] = bin.floats(lm, 1, "SCALAR", true);
    Json prim;
    prim["attributes"] = attributes;
    prim["indices"] = bin.indices(indices);
    prim["material"] = materials.size();
    prim["mode"] = kTriangles;
    prim["extras"]["dayflux"]["role"] = roleName(role);
    prim["extras"]["dayflux"]["elements"] = elements;
    prim["extras"]["dayflux"]["area_m2"] = number(area);
    materials.push_back(material(role));
    primitives.push_back(prim);
    out.vertices += used.size();
    out.triangles += indices.size() / 3;
  }

  Json gltf;
  gltf["asset"]["version"] = "2.0";
  gltf["asset"]["generator"] = "dayflux " DAYFLUX_VERSION;
  gltf["asset"]["extras"]["dayflux"] = metadata(result, exposure, out);
  // Arrays that would be empty are left out: glTF requires the ones present to have an item.
  if (!primitives.empty()) {
    gltf["extensionsUsed"] = Json::array({"KHR_materials_unlit"});
  }
  Json scene;
  scene["name"] = "dayflux result";
  if (!primitives.empty()) scene["nodes"] = Json::array({0});
  gltf["scene"] = 0;
  gltf["scenes"] = Json::array({scene});
  if (!primitives.empty()) {
    Json node, gmesh, buffer;
    node["name"] = "dayflux result";
    node["mesh"] = 0;
    gmesh["name"] = "dayflux result";
    gmesh["primitives"] = primitives;
    buffer["byteLength"] = bin.bytes().size();
    gltf["nodes"] = Json::array({node});
    gltf["meshes"] = Json::array({gmesh});
    gltf["materials"] = materials;
    gltf["accessors"] = bin.accessors();
    gltf["bufferViews"] = bin.views();
    gltf["buffers"] = Json::array({buffer});
  }

  std::string json = gltf.dump();
  std::string glb;
  const size_t json_chunk = 8 + (json.size() + 3) / 4 * 4;
  const size_t bin_chunk = bin.bytes().empty() ? 0 : 8 + (bin.bytes().size() + 3) / 4 * 4;
  const size_t total = 12 + json_chunk + bin_chunk;
  if (total > std::numeric_limits<uint32_t>::max()) {
    throw InternalError("mesh.glb would be larger than 4 GiB (" + std::to_string(total) +
                        " bytes); use a larger --element-size");
  }
  glb.reserve(total);
  appendU32(glb, kGlbMagic);
  appendU32(glb, 2);
  appendU32(glb, uint32_t(total));
  appendChunk(glb, kChunkJson, std::move(json), ' ');
  if (bin_chunk > 0) appendChunk(glb, kChunkBin, bin.bytes(), '\0');
  DAYFLUX_CHECK_EQ(glb.size(), total);
  if (info) *info = out;
  return glb;
}

}  // namespace dayflux
