// mesh.glb: the solved mesh written as a glTF 2.0 binary, read back by an independent reader
// here (header, chunks, JSON, accessors) and by our own loader.
//
// DAYFLUX_TEST_GLB_OUT=DIR keeps the files checked (room.glb, room-interior.glb, black.glb,
// empty.glb) in DIR, for scripts/validate-gltf.sh.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/math.h"
#include "daylight/pipeline.h"
#include "gl_fixture.h"
#include "io/mesh_glb.h"
#include "scene/gltf_loader.h"
#include "scene_builder.h"
#include "support.h"

using namespace dayflux;

namespace {

// ---- a small GLB reader of our own, independent of the writer and of the loader ----

uint32_t u32At(const std::string& s, size_t offset) {
  REQUIRE(offset + 4 <= s.size());
  uint32_t v = 0;
  for (int k = 3; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(s[offset + size_t(k)]);
  return v;
}

struct Glb {
  nlohmann::json json;
  std::string bin;
};

Glb readGlb(const std::string& bytes) {
  Glb g;
  REQUIRE(bytes.size() >= 20);
  CHECK(u32At(bytes, 0) == 0x46546C67u);  // "glTF"
  CHECK(u32At(bytes, 4) == 2u);
  CHECK(u32At(bytes, 8) == bytes.size());
  const uint32_t json_length = u32At(bytes, 12);
  CHECK(u32At(bytes, 16) == 0x4E4F534Au);  // "JSON"
  CHECK(json_length % 4 == 0);
  REQUIRE(20 + size_t(json_length) <= bytes.size());
  const std::string text = bytes.substr(20, json_length);
  // Padding is spaces, which JSON ignores.
  g.json = nlohmann::json::parse(text);
  size_t at = 20 + json_length;
  if (at < bytes.size()) {
    const uint32_t bin_length = u32At(bytes, at);
    CHECK(u32At(bytes, at + 4) == 0x004E4942u);  // "BIN\0"
    CHECK(bin_length % 4 == 0);
    REQUIRE(at + 8 + bin_length == bytes.size());
    g.bin = bytes.substr(at + 8, bin_length);
  }
  return g;
}

size_t componentSize(int type) {
  switch (type) {
    case 5120: case 5121: return 1;
    case 5122: case 5123: return 2;
    case 5125: case 5126: return 4;
  }
  FAIL("componentType " << type);
  return 0;
}
size_t componentCount(const std::string& type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4") return 4;
  FAIL("type " << type);
  return 0;
}

// The raw bytes of accessor `index`, checked against the spec's layout rules.
struct AccessorData {
  int component_type = 0;
  size_t count = 0, components = 0;
  std::string bytes;  // tightly packed
};

AccessorData accessorBytes(const Glb& g, int index) {
  const auto& a = g.json.at("accessors").at(size_t(index));
  AccessorData d;
  d.component_type = a.at("componentType").get<int>();
  d.count = a.at("count").get<size_t>();
  d.components = componentCount(a.at("type").get<std::string>());
  CHECK(d.count >= 1);
  const size_t csize = componentSize(d.component_type), esize = csize * d.components;
  const auto& view = g.json.at("bufferViews").at(a.at("bufferView").get<size_t>());
  REQUIRE(view.at("buffer").get<int>() == 0);
  const size_t buffer_length = g.json.at("buffers").at(0).at("byteLength").get<size_t>();
  CHECK(buffer_length <= g.bin.size());
  CHECK(g.bin.size() - buffer_length < 4);
  const size_t view_offset = view.value("byteOffset", size_t(0));
  const size_t view_length = view.at("byteLength").get<size_t>();
  const size_t offset = a.value("byteOffset", size_t(0));
  const size_t stride = view.value("byteStride", esize);
  CHECK(stride >= esize);
  CHECK(stride % csize == 0);
  CHECK(offset % csize == 0);
  CHECK((view_offset + offset) % csize == 0);
  REQUIRE(view_offset + view_length <= buffer_length);
  REQUIRE(offset + stride * (d.count - 1) + esize <= view_length);
  for (size_t i = 0; i < d.count; ++i) {
    d.bytes += g.bin.substr(view_offset + offset + i * stride, esize);
  }
  return d;
}

std::vector<float> floatsOf(const Glb& g, int index, size_t components) {
  const AccessorData d = accessorBytes(g, index);
  REQUIRE(d.component_type == 5126);
  REQUIRE(d.components == components);
  std::vector<float> out(d.count * d.components);
  for (size_t i = 0; i < out.size(); ++i) {
    const uint32_t u = u32At(d.bytes, 4 * i);
    std::memcpy(&out[i], &u, 4);
  }
  const auto& a = g.json.at("accessors").at(size_t(index));
  if (a.contains("min")) {  // when given, min/max must be the data's
    for (size_t c = 0; c < components; ++c) {
      float lo = out[c], hi = out[c];
      for (size_t i = 0; i < d.count; ++i) {
        lo = std::min(lo, out[i * components + c]);
        hi = std::max(hi, out[i * components + c]);
      }
      CHECK(a.at("min").at(c).get<double>() == double(lo));
      CHECK(a.at("max").at(c).get<double>() == double(hi));
    }
  }
  return out;
}

std::vector<uint32_t> indicesOf(const Glb& g, int index) {
  const AccessorData d = accessorBytes(g, index);
  REQUIRE(d.component_type == 5125);
  REQUIRE(d.components == 1);
  std::vector<uint32_t> out(d.count);
  for (size_t i = 0; i < d.count; ++i) out[i] = u32At(d.bytes, 4 * i);
  return out;
}

// Writes `bytes` as DIR/name when DAYFLUX_TEST_GLB_OUT=DIR is set.
void keep(const std::string& name, const std::string& bytes) {
  if (const char* dir = std::getenv("DAYFLUX_TEST_GLB_OUT")) {
    test::writeFile(std::filesystem::path(dir) / name, bytes);
  }
}

bool nearFloat(double stored, double exact) {
  return std::abs(stored - exact) <= 2e-7 * std::abs(exact) + 1e-30;
}

// ---- the scene: every role, triangles and parallelograms, a double-sided surface ----

// A grey 4 x 3 x 4 m room (x, y, z) with a 2 x 1 m window in the south wall (z = 4), a 1 x 1 m
// opening in the ceiling, a double-sided partition, a triangular luminous panel, and an exterior
// ground outside.
Scene glbRoom() {
  test::SceneBuilder sb;
  const int grey = sb.material(glm::dvec3(0.5, 0.45, 0.4));
  const int white = sb.material(glm::dvec3(0.8));
  const int both = sb.material(glm::dvec3(0.6), glm::dvec3(0), true);
  const int lamp = sb.material(glm::dvec3(0.5), glm::dvec3(200, 180, 150));
  const int ground = sb.material(glm::dvec3(0.2));
  const int pane = sb.glass(0.8, 1.52);
  sb.rectangle({0, 0, 0}, {0, 0, 4}, {4, 0, 0}, grey, Role::Interior, "floor");
  sb.rectangleWithHole({0, 3, 0}, {4, 0, 0}, {0, 0, 4}, 0.375, 0.625, 0.375, 0.625, white);
  sb.rectangle({1.5, 3, 1.5}, {1, 0, 0}, {0, 0, 1}, grey, Role::Opening, "roof opening");
  sb.rectangle({0, 0, 0}, {0, 3, 0}, {0, 0, 4}, grey);
  sb.rectangle({4, 0, 0}, {0, 0, 4}, {0, 3, 0}, grey);
  sb.rectangle({0, 0, 0}, {4, 0, 0}, {0, 3, 0}, grey);
  sb.rectangleWithHole({0, 0, 4}, {0, 3, 0}, {4, 0, 0}, 1 / 3.0, 2 / 3.0, 0.25, 0.75, grey);
  sb.rectangle({1, 1, 4}, {0, 1, 0}, {2, 0, 0}, pane, Role::Window, "window");
  sb.rectangle({2, 0, 0.5}, {0, 1.5, 0}, {0, 0, 1.5}, both, Role::Interior, "partition");
  Surface panel;
  panel.name = "lamp";
  panel.role = Role::Interior;
  panel.material = lamp;
  panel.triangles.push_back({{{0.5, 2.9, 0.5}, {1.2, 2.9, 0.5}, {0.5, 2.9, 1.1}}});
  sb.scene().surfaces.push_back(panel);
  sb.rectangle({-6, -0.01, -6}, {0, 0, 16}, {16, 0, 0}, ground, Role::Exterior, "ground");
  return sb.build();
}

const SolveResult& solved() {
  static const SolveResult result = [] {
    SolveRequest r;
    r.scene_path = "<test>";
    r.daylight.sky = "cie-overcast";
    r.daylight.sky_given = true;
    r.daylight.diffuse_horizontal_lux = 10000;
    r.mesh.element_size = 0.4;
    r.mesh.exterior_element_size = 2;
    r.backend = test::testBackend();
    Progress quiet(true);
    return solveScene(glbRoom(), r, quiet);
  }();
  return result;
}

// What the file should hold for one role, computed from the result as the header documents.
struct Expected {
  std::vector<uint32_t> vertices;  // mesh display vertex of each primitive vertex
  std::vector<uint32_t> indices;
};
std::map<Role, Expected> expectedPrimitives(const Mesh& mesh, bool include_exterior) {
  std::map<Role, Expected> out;
  std::map<Role, std::map<uint32_t, uint32_t>> local;
  for (const Element& e : mesh.elements) {
    if (e.role == Role::Exterior && !include_exterior) continue;
    Expected& x = out[e.role];
    auto& l = local[e.role];
    uint32_t v[4];
    for (int k = 0; k < e.corners; ++k) {
      auto [it, inserted] = l.try_emplace(e.vertex[k], uint32_t(x.vertices.size()));
      if (inserted) x.vertices.push_back(e.vertex[k]);
      v[k] = it->second;
    }
    x.indices.insert(x.indices.end(), {v[0], v[1], v[2]});
    if (e.corners == 4) x.indices.insert(x.indices.end(), {v[0], v[2], v[3]});
  }
  return out;
}

// Checks the whole file against the result; returns the triangles per role found in it.
std::map<Role, size_t> checkGlb(const std::string& bytes, const SolveResult& r, const GlbInfo& info,
                                bool include_exterior) {
  const Glb g = readGlb(bytes);
  const auto& j = g.json;
  CHECK(j.at("asset").at("version") == "2.0");
  const auto& meta = j.at("asset").at("extras").at("dayflux");
  CHECK(meta.at("version") == DAYFLUX_VERSION);
  CHECK(meta.at("exposure").get<double>() == info.exposure);
  CHECK(meta.at("units").at("_ILLUMINANCE").get<std::string>().find("lx") == 0);
  CHECK(meta.at("sky").at("description") == r.daylight.description);
  CHECK(j.at("extensionsUsed") == nlohmann::json::array({"KHR_materials_unlit"}));
  CHECK(!j.contains("extensionsRequired"));
  REQUIRE(j.at("scenes").at(j.at("scene").get<size_t>()).at("nodes").size() == 1);
  REQUIRE(j.at("meshes").size() == 1);
  CHECK(j.at("nodes").at(0).at("mesh") == 0);

  const std::vector<glm::dvec3> exitance = interpolateToVertices(r.mesh, r.exitance);
  const std::vector<glm::dvec3> irradiance = interpolateToVertices(r.mesh, r.irradiance);
  const std::map<Role, Expected> expected = expectedPrimitives(r.mesh, include_exterior);
  const auto& primitives = j.at("meshes").at(0).at("primitives");
  REQUIRE(primitives.size() == expected.size());
  CHECK(j.at("materials").size() == primitives.size());
  std::map<Role, size_t> triangles;
  size_t vertices = 0, unclamped = 0, clamped = 0;
  auto x = expected.begin();
  for (const auto& p : primitives) {
    const Role role = x->first;
    const Expected& want = (x++)->second;
    CAPTURE(roleName(role));
    CHECK(p.at("mode") == 4);
    const auto& m = j.at("materials").at(p.at("material").get<size_t>());
    CHECK(m.at("extensions").contains("KHR_materials_unlit"));
    CHECK(m.at("extras").at("dayflux").at("role") == roleName(role));
    CHECK(m.value("alphaMode", "OPAQUE") == (isTransition(role) ? "BLEND" : "OPAQUE"));
    const auto& at = p.at("attributes");
    CHECK(at.contains("COLOR_0") == !isTransition(role));
    for (const auto& attribute : at.items()) {
      CAPTURE(attribute.key());
      const size_t index = attribute.value().get<size_t>();
      CHECK(j.at("accessors").at(index).at("count") == want.vertices.size());
    }
    CHECK(j.at("accessors").at(at.at("POSITION").get<size_t>()).contains("min"));
    const std::vector<uint32_t> indices = indicesOf(g, p.at("indices").get<int>());
    CHECK(indices == want.indices);
    const size_t n = want.vertices.size();
    const std::vector<float> position = floatsOf(g, at.at("POSITION").get<int>(), 3);
    const std::vector<float> normal = floatsOf(g, at.at("NORMAL").get<int>(), 3);
    const std::vector<float> lux = floatsOf(g, at.at("_ILLUMINANCE").get<int>(), 1);
    const std::vector<float> lm = floatsOf(g, at.at("_EXITANCE").get<int>(), 1);
    std::vector<float> colour;
    if (at.contains("COLOR_0")) colour = floatsOf(g, at.at("COLOR_0").get<int>(), 3);
    for (size_t v = 0; v < n; ++v) {
      const uint32_t mv = want.vertices[v];
      for (int c = 0; c < 3; ++c) {
        CHECK(position[3 * v + size_t(c)] == float(r.mesh.vertices[mv][c]));
      }
      const double len = std::hypot(normal[3 * v], normal[3 * v + 1], normal[3 * v + 2]);
      CHECK(std::abs(len - 1) < 1e-6);
      CHECK(nearFloat(lux[v], photopic(irradiance[mv])));
      CHECK(nearFloat(lm[v], photopic(exitance[mv])));
      if (colour.empty()) continue;
      for (int c = 0; c < 3; ++c) {
        const double luminance = exitance[mv][c] / kPiValue;
        const double stored = colour[3 * v + size_t(c)];
        CHECK(stored >= 0);
        CHECK(stored <= 1);
        if (stored < 1) {
          ++unclamped;
          CHECK(nearFloat(stored / info.exposure, luminance));
        } else {
          ++clamped;
          CHECK(info.exposure * luminance >= 1 - 1e-6);
        }
      }
    }
    vertices += n;
    triangles[role] = indices.size() / 3;
  }
  CHECK(vertices == info.vertices);
  size_t total = 0;
  for (const auto& [role, t] : triangles) total += t;
  CHECK(total == info.triangles);
  CHECK(unclamped > 0);
  return triangles;
}

}  // namespace

TEST_CASE("mesh glb: a solved room reads back exactly, loads, and is deterministic") {
  const SolveResult& r = solved();
  GlbInfo info;
  const std::string bytes = meshGlb(r, GlbOptions{}, &info);
  keep("room.glb", bytes);
  REQUIRE(std::isfinite(info.exposure));
  REQUIRE(info.exposure > 0);
  const std::map<Role, size_t> triangles = checkGlb(bytes, r, info, true);
  CHECK(triangles.size() == 4);  // all four roles present

  SUBCASE("determinism") { CHECK(meshGlb(r, GlbOptions{}) == bytes); }

  SUBCASE("our loader reads it back with the same triangles and roles") {
    test::TempDir dir("mesh_glb");
    const auto path = dir.path() / "mesh.glb";
    test::writeFile(path, bytes);
    Scene s;
    REQUIRE_NOTHROW(s = loadGltf(path.string()));
    CHECK(s.triangleCount() == info.triangles);
    for (const auto& [role, count] : triangles) {
      CAPTURE(roleName(role));
      CHECK(s.triangleCount(role) == count);
    }
  }

  SUBCASE("the automatic exposure maps the interior's area-weighted 95th percentile to 0.9") {
    double total = 0, at_most = 0, below = 0;
    for (size_t e = 0; e < r.mesh.elements.size(); ++e) {
      const Element& el = r.mesh.elements[e];
      if (el.role != Role::Interior) continue;
      const double display = info.exposure * photopic(r.exitance[e]) / kPiValue;
      total += el.area;
      if (display <= 0.9 * (1 + 1e-9)) at_most += el.area;
      if (display < 0.9 * (1 - 1e-9)) below += el.area;
    }
    CHECK(at_most >= 0.95 * total * (1 - 1e-12));
    CHECK(below < 0.95 * total);
  }
}

TEST_CASE("mesh glb: a given exposure, and the exterior left out") {
  const SolveResult& r = solved();
  GlbOptions options;
  options.exposure = 0.004;
  options.include_exterior = false;
  GlbInfo info;
  const std::string bytes = meshGlb(r, options, &info);
  keep("room-interior.glb", bytes);
  CHECK(info.exposure == 0.004);
  const std::map<Role, size_t> triangles = checkGlb(bytes, r, info, false);
  CHECK(triangles.count(Role::Exterior) == 0);
  CHECK(triangles.size() == 3);
}

TEST_CASE("mesh glb: black and empty scenes get exposure 1 and a valid file") {
  const SolveResult& solved_room = solved();
  SolveResult black = solved_room;
  for (auto& e : black.exitance) e = glm::dvec3(0);
  GlbInfo info;
  const std::string black_bytes = meshGlb(black, GlbOptions{}, &info);
  keep("black.glb", black_bytes);
  checkGlb(black_bytes, black, info, true);
  CHECK(info.exposure == 1);

  // No interior: the exterior decides.
  SolveResult outdoors = solved_room;
  for (auto& e : outdoors.mesh.elements) {
    if (e.role == Role::Interior) e.role = Role::Exterior;
  }
  const double exposure = automaticExposure(outdoors.mesh, outdoors.exitance);
  CHECK(std::isfinite(exposure));
  CHECK(exposure > 0);
  CHECK(exposure != 1);

  SolveResult empty;
  const std::string bytes = meshGlb(empty, GlbOptions{}, &info);
  keep("empty.glb", bytes);
  CHECK(info.exposure == 1);
  CHECK(info.vertices == 0);
  CHECK(info.triangles == 0);
  const Glb g = readGlb(bytes);
  CHECK(g.bin.empty());
  CHECK(!g.json.contains("meshes"));
  CHECK(!g.json.contains("buffers"));
  CHECK(g.json.at("asset").at("extras").at("dayflux").at("exposure") == 1.0);
}
