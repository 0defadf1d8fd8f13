#include "viewer/result_files.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/math.h"
#include "daylight/outside_luminance.h"
#include "render/scene_renderer.h"
#include "scene/gltf_accessors.h"
#include "scene/gltf_container.h"
#include "scene/orientation.h"
#include "sky/sky_model.h"

namespace dayflux::viewer {

namespace fs = std::filesystem;

namespace {

// A FLOAT accessor of `components` per vertex, tightly packed or strided, every byte checked
// against its buffer view and buffer before it is read (mesh.glb never writes sparse ones).
std::vector<float> readFloats(const tinygltf::Model& model, const gltf::Diagnostics& diag,
                              int index, int components, size_t count, const std::string& who) {
  if (index < 0 || size_t(index) >= model.accessors.size()) diag.fail(who, "accessor missing");
  const tinygltf::Accessor& a = model.accessors[size_t(index)];
  const int type = components == 1 ? TINYGLTF_TYPE_SCALAR : components == 3 ? TINYGLTF_TYPE_VEC3 : -1;
  if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || a.type != type) {
    diag.fail(who, "expected FLOAT with " + std::to_string(components) + " component(s)");
  }
  if (a.count != count) {
    diag.fail(who, std::to_string(a.count) + " values for " + std::to_string(count) + " vertices");
  }
  if (a.sparse.isSparse) diag.fail(who, "sparse accessors are not part of a dayflux mesh.glb");
  if (a.bufferView < 0 || size_t(a.bufferView) >= model.bufferViews.size()) diag.fail(who, "no buffer view");
  const tinygltf::BufferView& v = model.bufferViews[size_t(a.bufferView)];
  if (v.buffer < 0 || size_t(v.buffer) >= model.buffers.size()) diag.fail(who, "no buffer");
  const auto& buffer = model.buffers[size_t(v.buffer)].data;
  const size_t element = size_t(components) * 4;
  const size_t stride = v.byteStride ? v.byteStride : element;
  const size_t need = count == 0 ? 0 : a.byteOffset + stride * (count - 1) + element;
  if (stride < element || need > v.byteLength || v.byteOffset + v.byteLength > buffer.size()) {
    diag.fail(who, "reaches past its buffer view or buffer");
  }
  std::vector<float> out(count * size_t(components));
  const unsigned char* base = buffer.data() + v.byteOffset + a.byteOffset;
  for (size_t i = 0; i < count; ++i) {
    std::memcpy(&out[i * size_t(components)], base + i * stride, element);
  }
  return out;
}

std::string stringAt(const tinygltf::Value& v, const char* a, const char* b) {
  if (!v.IsObject() || !v.Has(a)) return {};
  const tinygltf::Value& x = v.Get(a);
  if (!x.IsObject() || !x.Has(b) || !x.Get(b).IsString()) return {};
  return x.Get(b).Get<std::string>();
}

void readGlb(const std::string& path, ResultFiles& r) {
  std::vector<std::string> warnings;
  gltf::Diagnostics diag(path, warnings);
  gltf::GltfFile file;
  gltf::readGltfFile(diag, file);
  const tinygltf::Model& model = file.model;
  const gltf::AccessorReader reader(model, diag, 50'000'000);
  const tinygltf::Value& extras = model.asset.extras;
  if (extras.IsObject() && extras.Has("dayflux") && extras.Get("dayflux").Has("exposure")) {
    const tinygltf::Value& e = extras.Get("dayflux").Get("exposure");
    if (e.IsNumber()) r.exposure = e.GetNumberAsDouble();
  }
  if (!(r.exposure > 0) || !std::isfinite(r.exposure)) r.exposure = 1;
  if (model.meshes.empty()) diag.fail("", "no mesh: not a dayflux mesh.glb (see README.md, Results)");

  DisplayMesh& d = r.mesh;
  // Opaque primitives first (one index range), then windows; openings are holes.
  struct Part {
    std::vector<glm::dvec3> positions;
    std::vector<float> colour, illuminance, exitance;
    std::vector<uint32_t> indices;
    Role role;
  };
  std::vector<Part> parts;
  for (size_t m = 0; m < model.meshes.size(); ++m) {
    for (size_t p = 0; p < model.meshes[m].primitives.size(); ++p) {
      const tinygltf::Primitive& prim = model.meshes[m].primitives[p];
      const std::string who = "meshes[" + std::to_string(m) + "].primitives[" + std::to_string(p) + "]";
      std::string role_name = stringAt(prim.extras, "dayflux", "role");
      if (role_name.empty() && prim.material >= 0 && size_t(prim.material) < model.materials.size()) {
        role_name = stringAt(model.materials[size_t(prim.material)].extras, "dayflux", "role");
      }
      const auto role = parseRole(role_name);
      if (!role) diag.fail(who, "no extras.dayflux.role: not a dayflux mesh.glb");
      if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) diag.fail(who, "not TRIANGLES");
      auto attribute = [&](const char* name) {
        const auto it = prim.attributes.find(name);
        if (it == prim.attributes.end()) diag.fail(who, std::string("no ") + name + " attribute");
        return it->second;
      };
      Part part;
      part.role = *role;
      part.positions = reader.positions(attribute("POSITION"), who + " POSITION");
      const size_t n = part.positions.size();
      part.illuminance = readFloats(model, diag, attribute("_ILLUMINANCE"), 1, n, who + " _ILLUMINANCE");
      part.exitance = readFloats(model, diag, attribute("_EXITANCE"), 1, n, who + " _EXITANCE");
      if (prim.attributes.count("COLOR_0")) {
        part.colour = readFloats(model, diag, attribute("COLOR_0"), 3, n, who + " COLOR_0");
      }
      if (prim.indices < 0) diag.fail(who, "no indices");
      part.indices = reader.indices(prim.indices, who + " indices");
      if (part.indices.size() % 3 != 0) diag.fail(who, "index count is not a multiple of 3");
      for (uint32_t i : part.indices) {
        if (i >= n) diag.fail(who, "index " + std::to_string(i) + " past " + std::to_string(n) + " vertices");
      }
      parts.push_back(std::move(part));
    }
  }
  auto append = [&](const Part& part) {
    const uint32_t base = uint32_t(d.positions.size());
    for (size_t i = 0; i < part.positions.size(); ++i) {
      d.positions.push_back(part.positions[i]);
      const float lum = std::max(0.0f, part.exitance[i]) / float(kPiValue);
      glm::vec3 rgb(lum);
      if (!part.colour.empty()) {
        // COLOR_0 is the exposed and clamped RGB: it keeps the chromaticity, _EXITANCE the level.
        const glm::vec3 c(part.colour[3 * i], part.colour[3 * i + 1], part.colour[3 * i + 2]);
        const float y = float(photopic(glm::dvec3(c)));
        if (y > 1e-6f) rgb = c * (lum / y);
      }
      r.values.luminance.push_back(rgb);
      r.values.illuminance.push_back(part.illuminance[i]);
    }
    for (uint32_t i : part.indices) d.indices.push_back(base + i);
    for (size_t t = 0; t < part.indices.size() / 3; ++t) {
      d.triangle_element.push_back(kNoElement);
      d.triangle_role.push_back(part.role);
    }
  };
  for (const Part& part : parts) {
    if (!isTransition(part.role)) append(part);
  }
  d.opaque_count = uint32_t(d.indices.size());
  d.culled_first = d.opaque_count;
  d.culled_count = 0;
  for (const Part& part : parts) {
    if (part.role != Role::Window) continue;
    GlassRange g;
    g.first = uint32_t(d.indices.size());
    append(part);
    g.count = uint32_t(d.indices.size()) - g.first;
    // mesh.glb does not carry the glazing: a default pane (0.88 at normal incidence).
    g.transmittance = glassTable(Glazing{}, true);
    d.glass.push_back(std::move(g));
  }
}

double numberOr(const nlohmann::json& j, const char* a, const char* b, double fallback) {
  if (!j.contains(a) || !j[a].is_object() || !j[a].contains(b) || !j[a][b].is_number()) return fallback;
  return j[a][b].get<double>();
}

// The sky and ground of the solve as summary.json describes them, for the view through the
// windows: the sky model by name at the solved sun position and level, the ground uniform.
Background backgroundOf(const nlohmann::json& summary) {
  const std::string model = summary.contains("sky") && summary["sky"].contains("model") &&
                                    summary["sky"]["model"].is_string()
                                ? summary["sky"]["model"].get<std::string>()
                                : "none";
  sky::DaylightConditions daylight;
  const double deg = kPiValue / 180;
  const double altitude = numberOr(summary, "sun", "altitude_deg", 0) * deg;
  const double azimuth = numberOr(summary, "sun", "azimuth_deg", 0) * deg;
  const double diffuse = numberOr(summary, "sky", "diffuse_horizontal_lux", 0);
  if (model != "none" && diffuse > 0) {
    std::shared_ptr<const sky::SkyModel> m;
    try {
      m = sky::makeSkyModel(model, altitude, azimuth);
    } catch (const InputError&) {
      m = sky::makeSkyModel("uniform", 0, 0);  // perez is made from irradiances, not by name
    }
    daylight.sky = std::make_shared<sky::Sky>(m, diffuse);
  }
  daylight.ground_luminance = numberOr(summary, "sky", "ground_luminance_cd_m2", 0);
  const Orientation orientation(numberOr(summary, "settings", "north_deg", 0));
  const OutsideLuminance outside(daylight, orientation);
  Background b;
  b.width = 128;
  b.height = 64;
  b.rgb = outsideTable(outside, b.width, b.height);
  return b;
}

}  // namespace

std::vector<SensorValue> readSensorsCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot be read");
  std::string line;
  std::getline(in, line);
  if (line.rfind("x,y,z,dx,dy,dz,illuminance_lux", 0) != 0) {
    throw InputError(path, "line 1", "not a dayflux sensors.csv header");
  }
  std::vector<SensorValue> out;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::stringstream s(line);
    for (std::string x; std::getline(s, x, ',');) f.push_back(x);
    if (!line.empty() && line.back() == ',') f.push_back("");
    // A flagged sensor (trailing status other than "ok") has no reading to show.
    if (f.size() > 8 && f[8] != "ok") continue;
    auto value = [&](size_t i) {
      char* end = nullptr;
      const double v = i < f.size() ? std::strtod(f[i].c_str(), &end) : 0;
      if (i >= f.size() || f[i].empty() || *end != '\0' || !std::isfinite(v)) {
        throw InputError(path, "line " + std::to_string(number), "field " + std::to_string(i + 1) + " is not a number");
      }
      return v;
    };
    SensorValue v;
    v.position = {value(0), value(1), value(2)};
    v.direction = {value(3), value(4), value(5)};
    v.illuminance = value(6);
    if (f.size() > 7 && !f[7].empty()) v.daylight_factor = value(7);
    out.push_back(v);
  }
  return out;
}

ResultFiles loadResult(const std::string& path) {
  ResultFiles r;
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    r.directory = path;
    r.glb_path = (fs::path(path) / "mesh.glb").string();
    if (!fs::exists(r.glb_path, ec)) {
      throw InputError(path, "", "no mesh.glb here: not a dayflux solve's --out directory");
    }
  } else if (fs::exists(path, ec)) {
    r.glb_path = path;
    r.directory = fs::path(path).parent_path().string();
    if (r.directory.empty()) r.directory = ".";
  } else {
    throw InputError(path, "", "no such file or directory");
  }
  readGlb(r.glb_path, r);
  const fs::path summary = fs::path(r.directory) / "summary.json";
  if (fs::exists(summary, ec)) {
    std::ifstream in(summary);
    const auto j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_discarded() || !j.is_object()) throw InputError(summary.string(), "", "is not valid JSON");
    if (j.contains("scene") && j["scene"].is_string()) r.scene_path = j["scene"].get<std::string>();
    if (j.contains("sky") && j["sky"].contains("description") && j["sky"]["description"].is_string()) {
      r.sky_description = j["sky"]["description"].get<std::string>();
    }
    r.background = backgroundOf(j);
  }
  const fs::path sensors = fs::path(r.directory) / "sensors.csv";
  if (fs::exists(sensors, ec)) r.sensors = readSensorsCsv(sensors.string());
  return r;
}

}  // namespace dayflux::viewer
