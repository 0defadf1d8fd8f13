#include "scene/honeybee_loader.h"

#include <algorithm>

#include <cmath>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "scene/gltf_diagnostics.h"
#include "scene/honeybee_modifiers.h"
#include "scene/material_rules.h"
#include "scene/polygon.h"

namespace dayflux {

namespace {

using nlohmann::json;
using honeybee::FaceType;
using honeybee::ModifierSet;
using honeybee::Modifiers;

std::string at(const std::string& path, const char* key) { return path + "." + key; }
std::string at(const std::string& path, const char* key, size_t i) {
  return path + "." + key + "[" + std::to_string(i) + "]";
}

std::string named(const std::string& s) { return gltf::inQuotes(s); }

const json* member(const json& j, const char* key) {
  if (!j.is_object() || !j.contains(key) || j[key].is_null()) return nullptr;
  return &j[key];
}

std::vector<Triangle> flipped(std::vector<Triangle> tris) {
  for (Triangle& t : tris) std::swap(t.p[1], t.p[2]);
  return tris;
}

double unitsOf(const std::string& file, const json& model) {
  const json* u = member(model, "units");
  if (!u) return 1;  // honeybee-schema's default
  if (!u->is_string()) throw InputError(file, "units", "is not a string");
  static const std::map<std::string, double> units = {
      {"Meters", 1}, {"Millimeters", 0.001}, {"Centimeters", 0.01}, {"Feet", 0.3048}, {"Inches", 0.0254}};
  const auto it = units.find(u->get<std::string>());
  if (it == units.end()) {
    throw InputError(file, "units", named(u->get<std::string>()) +
                                        " is not a Honeybee unit (Meters, Millimeters, Centimeters, Feet, Inches)");
  }
  return it->second;
}

struct Polygon3 {
  std::vector<glm::dvec3> boundary;
  std::vector<std::vector<glm::dvec3>> holes;
};

class HoneybeeReader {
 public:
  HoneybeeReader(const std::string& file, const json& model)
      : file_(file), model_(model), mods_(file, radianceOf(model)) {}

  Scene read();

 private:
  static const json* radianceOf(const json& model) {
    const json* p = member(model, "properties");
    return p ? member(*p, "radiance") : nullptr;
  }

  glm::dvec3 point(const json& j, const std::string& path) const;
  std::vector<glm::dvec3> loop(const json& j, const std::string& path) const;
  Polygon3 face3d(const json& object, const std::string& path) const;
  std::vector<Triangle> cut(const Polygon3& polygon, const std::string& path) const;
  static std::string stringOr(const json& j, const char* key, const std::string& fallback);
  std::string ownModifier(const json& object, const std::string& path) const;

  int material(const std::string& modifier, bool double_sided, bool opaque, const std::string& path);
  size_t addSurface(const std::string& name, const std::string& node, Role role, int material,
                    std::vector<Triangle> triangles);
  void noteDynamic(const json& object, size_t surface, bool double_sided, bool opaque,
                   const std::string& path);

  void readRoom(const json& room, const std::string& path);
  void readFace(const json& face, const ModifierSet& set, const std::string& room, const std::string& path);
  // Returns the subface's outline, the hole it makes in its face.
  std::vector<glm::dvec3> readSubface(const json& sub, bool is_door, FaceType parent,
                                      const ModifierSet& set, const std::string& path);
  void readShades(const json& parent, const ModifierSet* set, const std::string& path);
  void readShade(const json& shade, bool indoor, const ModifierSet* set, const std::string& path);
  void readOrphans();
  void readGridsAndViews();
  void operateApertureGroups();

  std::string file_;
  const json& model_;
  Modifiers mods_;
  Scene scene_;
  std::map<std::pair<std::string, int>, int> materials_;  // (modifier, sidedness|opaque) -> index
  std::set<std::string> warned_;
  std::map<std::string, size_t> dynamic_;  // group identifier -> index in scene_.dynamic_groups
  size_t air_boundaries_ = 0;
  std::string room_;  // the room being read: what its surfaces bound
  std::vector<std::string> interior_glass_;  // apertures between rooms made opaque
};

glm::dvec3 HoneybeeReader::point(const json& j, const std::string& path) const {
  if (!j.is_array() || j.size() != 3) throw InputError(file_, path, "a point must be an array of three numbers");
  glm::dvec3 p;
  for (int k = 0; k < 3; ++k) {
    if (!j[size_t(k)].is_number()) throw InputError(file_, path, "a point must be an array of three numbers");
    p[k] = j[size_t(k)].get<double>();
    if (!std::isfinite(p[k])) throw InputError(file_, path, "coordinate is not a finite number");
  }
  return p;
}

std::vector<glm::dvec3> HoneybeeReader::loop(const json& j, const std::string& path) const {
  if (!j.is_array()) throw InputError(file_, path, "is not an array of points");
  std::vector<glm::dvec3> out;
  for (size_t i = 0; i < j.size(); ++i) out.push_back(point(j[i], path + "[" + std::to_string(i) + "]"));
  return out;
}

Polygon3 HoneybeeReader::face3d(const json& object, const std::string& path) const {
  const json* g = member(object, "geometry");
  if (!g || !g->is_object()) throw InputError(file_, at(path, "geometry"), "missing");
  const std::string gpath = at(path, "geometry");
  const json* b = member(*g, "boundary");
  if (!b) throw InputError(file_, at(gpath, "boundary"), "missing");
  Polygon3 poly;
  poly.boundary = loop(*b, at(gpath, "boundary"));
  if (const json* h = member(*g, "holes")) {
    if (!h->is_array()) throw InputError(file_, at(gpath, "holes"), "is not an array");
    for (size_t i = 0; i < h->size(); ++i) poly.holes.push_back(loop((*h)[i], at(gpath, "holes", i)));
  }
  return poly;
}

std::vector<Triangle> HoneybeeReader::cut(const Polygon3& polygon, const std::string& path) const {
  PolygonTriangles t = triangulatePolygon(polygon.boundary, polygon.holes);
  if (!t.error.empty()) throw InputError(file_, at(path, "geometry"), t.error);
  return t.triangles;
}

std::string HoneybeeReader::stringOr(const json& j, const char* key, const std::string& fallback) {
  const json* v = member(j, key);
  return v && v->is_string() ? v->get<std::string>() : fallback;
}

// properties.radiance.modifier, "" when the object leaves it to its room's modifier set.
std::string HoneybeeReader::ownModifier(const json& object, const std::string& path) const {
  const json* p = member(object, "properties");
  const json* r = p ? member(*p, "radiance") : nullptr;
  const json* m = r ? member(*r, "modifier") : nullptr;
  if (!m) return {};
  if (!m->is_string()) throw InputError(file_, at(path, "properties.radiance.modifier"), "is not a string");
  return m->get<std::string>();
}

int HoneybeeReader::material(const std::string& modifier, bool double_sided, bool opaque,
                             const std::string& path) {
  const auto key = std::make_pair(modifier, int(double_sided) | (int(opaque) << 1));
  if (const auto it = materials_.find(key); it != materials_.end()) return it->second;
  const auto m = mods_.find(modifier);
  if (!m) {
    throw InputError(file_, path, "modifier " + named(modifier) +
                                      " is neither in the model's modifiers nor among honeybee-radiance's defaults");
  }
  RadianceOptics optics = radianceOptics(*m);
  if (!optics.error.empty()) throw InputError(file_, path, optics.error);
  if (warned_.insert(modifier).second) {
    for (const auto& w : optics.warnings) scene_.warnings.push_back(w);
  }
  Material mat = optics.material;
  mat.double_sided = double_sided;
  if (opaque && mat.glazed) {
    // Glass on something dayflux cannot make a window: light reaching it is not passed on.
    mat.glazed = false;
    mat.reflectance = glm::dvec3(0);
    mat.name += " (opaque)";
  }
  scene_.materials.push_back(mat);
  const int index = int(scene_.materials.size() - 1);
  materials_[key] = index;
  return index;
}

size_t HoneybeeReader::addSurface(const std::string& name, const std::string& node, Role role,
                                  int material, std::vector<Triangle> triangles) {
  Surface s;
  s.name = name;
  s.node = node;
  s.role = role;
  s.material = material;
  s.triangles = std::move(triangles);
  s.room = room_;
  scene_.surfaces.push_back(std::move(s));
  return scene_.surfaces.size() - 1;
}

// Dynamic groups (honeybee-radiance's aperture groups and dynamic shades) are kept with their
// states' optics and geometry; the surface is solved as modelled.
void HoneybeeReader::noteDynamic(const json& object, size_t surface, bool double_sided, bool opaque,
                                 const std::string& path) {
  const json* p = member(object, "properties");
  const json* r = p ? member(*p, "radiance") : nullptr;
  const json* id = r ? member(*r, "dynamic_group_identifier") : nullptr;
  if (!id) return;
  if (!id->is_string()) throw InputError(file_, at(path, "properties.radiance.dynamic_group_identifier"), "is not a string");
  auto [it, fresh] = dynamic_.try_emplace(id->get<std::string>(), scene_.dynamic_groups.size());
  if (fresh) scene_.dynamic_groups.push_back({id->get<std::string>(), {}, {}});
  DynamicGroup& group = scene_.dynamic_groups[it->second];
  group.surfaces.push_back(surface);
  const json* states = member(*r, "states");
  if (!fresh || !states) return;
  if (!states->is_array()) throw InputError(file_, at(path, "properties.radiance.states"), "is not an array");
  for (size_t i = 0; i < states->size(); ++i) {
    const std::string spath = at(path, "properties.radiance.states", i);
    const json& s = (*states)[i];
    DynamicState state;
    state.name = stringOr(s, "modifier", "");
    if (!state.name.empty()) state.material = material(state.name, double_sided, opaque, spath);
    if (const json* shades = member(s, "shades")) {
      if (!shades->is_array()) throw InputError(file_, at(spath, "shades"), "is not an array");
      for (size_t k = 0; k < shades->size(); ++k) {
        const auto tris = cut(face3d((*shades)[k], at(spath, "shades", k)), at(spath, "shades", k));
        state.shades.insert(state.shades.end(), tris.begin(), tris.end());
      }
    }
    group.states.push_back(std::move(state));
  }
}

// An aperture group with glazed states becomes an operable group of switched glazing (scene.h's
// ShadeGroup): its first state is the windows' open state and its second their closed one (our
// reading: Pollination's LEED recipe adds a blind state of its own instead). What the operable
// group cannot carry is said: further states, state geometry (an awning), states not glass.
void HoneybeeReader::operateApertureGroups() {
  for (const DynamicGroup& group : scene_.dynamic_groups) {
    const bool apertures = !group.surfaces.empty() &&
                           std::all_of(group.surfaces.begin(), group.surfaces.end(),
                                       [&](size_t s) { return scene_.surfaces[s].role == Role::Window; });
    if (!apertures || group.states.size() < 2) continue;
    const std::string name = "aperture group " + named(group.identifier);
    auto glazed = [&](const DynamicState& st) {
      return st.material >= 0 && scene_.materials[size_t(st.material)].glazed;
    };
    if (!glazed(group.states[0]) || !glazed(group.states[1])) {
      scene_.warnings.push_back(name + ": its first two states are not both glass modifiers, so it is not operated "
                                "(the windows keep their own modifier)");
      continue;
    }
    ShadeGroup shade;
    shade.identifier = group.identifier;
    shade.operable = true;
    shade.defined_by = "Honeybee " + name;
    shade.closed_glazing = group.states[1].material;
    const int g = scene_.shadeGroupIndex(shade);
    DAYFLUX_CHECK_GE(g, 0);
    for (size_t s : group.surfaces) {
      scene_.surfaces[s].material = group.states[0].material;
      scene_.surfaces[s].shade_group = g;
    }
    if (group.states.size() > 2) {
      scene_.warnings.push_back(name + ": " + std::to_string(group.states.size()) + " states; LM-83's rule operates "
                                "the first (" + named(group.states[0].name) + ", open) and the second (" +
                                named(group.states[1].name) + ", closed), the others are left out");
    }
    const bool geometry = std::any_of(group.states.begin(), group.states.begin() + 2,
                                      [](const DynamicState& st) { return !st.shades.empty(); });
    if (geometry) {
      scene_.warnings.push_back(name + ": the shade geometry its open or closed state adds is left out: a state "
                                "changes the windows' glazing only");
    }
  }
}

FaceType faceTypeOf(const std::string& file, const json& face, const std::string& path) {
  const std::string t = face.contains("face_type") && face["face_type"].is_string() ? face["face_type"].get<std::string>() : "";
  if (t == "Wall") return FaceType::Wall;
  if (t == "Floor") return FaceType::Floor;
  if (t == "RoofCeiling") return FaceType::RoofCeiling;
  if (t == "AirBoundary") return FaceType::AirBoundary;
  throw InputError(file, at(path, "face_type"), (t.empty() ? std::string("missing") : named(t) + " is not") +
                                                    " a face type (Wall, Floor, RoofCeiling, AirBoundary)");
}

std::string boundaryCondition(const json& object) {
  const json* bc = member(object, "boundary_condition");
  const json* t = bc ? member(*bc, "type") : nullptr;
  return t && t->is_string() ? t->get<std::string>() : "Outdoors";
}

std::vector<glm::dvec3> HoneybeeReader::readSubface(const json& sub, bool is_door, FaceType parent,
                                                    const ModifierSet& set, const std::string& path) {
  const std::string id = stringOr(sub, "identifier", path);
  const std::string bc = boundaryCondition(sub);
  const bool glass = is_door ? sub.value("is_glass", false) : true;
  std::string mod = ownModifier(sub, path);
  if (mod.empty()) {
    mod = is_door ? Modifiers::door(set, bc, glass, parent)
                  : Modifiers::aperture(set, bc, sub.value("is_operable", false), parent);
  }
  const Polygon3 outline = face3d(sub, path);
  const auto tris = cut(outline, path);
  const std::string kind = is_door ? "door" : "aperture";
  const auto found = mods_.find(mod);
  const bool glazed = found && found->type == "glass";
  if (glazed && bc == "Outdoors") {
    const size_t s = addSurface(kind + " " + named(id), id, Role::Window, material(mod, false, false, path), flipped(tris));
    noteDynamic(sub, s, false, false, path);
  } else {
    if (glazed) interior_glass_.push_back(id);
    const int m = material(mod, false, true, path);
    const size_t s = addSurface(kind + " " + named(id), id, Role::Interior, m, flipped(tris));
    if (bc == "Outdoors" || bc == "Adiabatic") addSurface(kind + " " + named(id) + " (outer side)", id, Role::Exterior, m, tris);
    noteDynamic(sub, s, false, true, path);
  }
  readShades(sub, &set, path);
  return outline.boundary;
}

void HoneybeeReader::readFace(const json& face, const ModifierSet& set, const std::string& room,
                              const std::string& path) {
  const std::string id = stringOr(face, "identifier", path);
  const FaceType type = faceTypeOf(file_, face, path);
  const std::string bc = boundaryCondition(face);
  Polygon3 poly = face3d(face, path);
  // Apertures and doors are drawn in their face's plane: cut them out of it.
  for (const char* kind : {"apertures", "doors"}) {
    const json* subs = member(face, kind);
    if (!subs) continue;
    if (!subs->is_array()) throw InputError(file_, at(path, kind), "is not an array");
    for (size_t i = 0; i < subs->size(); ++i) {
      poly.holes.push_back(readSubface((*subs)[i], kind[0] == 'd', type, set, at(path, kind, i)));
    }
  }
  readShades(face, &set, path);
  if (type == FaceType::AirBoundary) {
    ++air_boundaries_;
    return;
  }
  std::string mod = ownModifier(face, path);
  if (mod.empty()) mod = Modifiers::face(set, type, bc);
  const int m = material(mod, false, true, path);
  const auto tris = cut(poly, path);
  const std::string name = "face " + named(id) + " of room " + named(room);
  addSurface(name, id, Role::Interior, m, flipped(tris));
  // The outside of the building is seen from the windows; below ground nothing sees it.
  if (bc == "Outdoors" || bc == "Adiabatic") addSurface(name + " (outer side)", id, Role::Exterior, m, tris);
}

void HoneybeeReader::readShade(const json& shade, bool indoor, const ModifierSet* set, const std::string& path) {
  const std::string id = stringOr(shade, "identifier", path);
  std::string mod = ownModifier(shade, path);
  if (mod.empty()) mod = set ? Modifiers::shade(*set, indoor) : Modifiers::kOrphanedShade;
  std::vector<Triangle> tris;
  const json* g = member(shade, "geometry");
  if (g && stringOr(*g, "type", "") == "Mesh3D") {
    const auto vertices = loop(g->value("vertices", json::array()), at(path, "geometry.vertices"));
    const json* faces = member(*g, "faces");
    if (!faces || !faces->is_array()) throw InputError(file_, at(path, "geometry.faces"), "missing or not an array");
    for (size_t i = 0; i < faces->size(); ++i) {
      std::vector<glm::dvec3> corners;
      for (const json& k : (*faces)[i]) {
        if (!k.is_number_integer() || k.get<long long>() < 0 || size_t(k.get<long long>()) >= vertices.size()) {
          throw InputError(file_, at(path, "geometry.faces", i), "vertex index out of range (" +
                                                                   std::to_string(vertices.size()) + " vertices)");
        }
        corners.push_back(vertices[size_t(k.get<long long>())]);
      }
      const auto part = cut({corners, {}}, at(path, "geometry.faces", i));
      tris.insert(tris.end(), part.begin(), part.end());
    }
  } else {
    tris = cut(face3d(shade, path), path);
  }
  const size_t s = addSurface(std::string(indoor ? "indoor" : "outdoor") + " shade " + named(id), id,
                              indoor ? Role::Interior : Role::Exterior, material(mod, true, true, path), tris);
  noteDynamic(shade, s, true, true, path);
}

void HoneybeeReader::readShades(const json& parent, const ModifierSet* set, const std::string& path) {
  for (const char* kind : {"outdoor_shades", "indoor_shades"}) {
    const json* list = member(parent, kind);
    if (!list) continue;
    if (!list->is_array()) throw InputError(file_, at(path, kind), "is not an array");
    for (size_t i = 0; i < list->size(); ++i) readShade((*list)[i], kind[0] == 'i', set, at(path, kind, i));
  }
}

void HoneybeeReader::readRoom(const json& room, const std::string& path) {
  const std::string id = stringOr(room, "identifier", path);
  const json* p = member(room, "properties");
  const json* r = p ? member(*p, "radiance") : nullptr;
  const ModifierSet set = mods_.set(r ? stringOr(*r, "modifier_set", "") : "", at(path, "properties.radiance.modifier_set"));
  const json* faces = member(room, "faces");
  if (!faces || !faces->is_array()) throw InputError(file_, at(path, "faces"), "missing or not an array");
  room_ = id;
  for (size_t i = 0; i < faces->size(); ++i) readFace((*faces)[i], set, id, at(path, "faces", i));
  readShades(room, &set, path);
  room_.clear();
}

void HoneybeeReader::readOrphans() {
  if (const json* shades = member(model_, "orphaned_shades")) {
    if (!shades->is_array()) throw InputError(file_, "orphaned_shades", "is not an array");
    for (size_t i = 0; i < shades->size(); ++i) readShade((*shades)[i], false, nullptr, at("", "orphaned_shades", i).substr(1));
  }
  if (const json* meshes = member(model_, "shade_meshes")) {
    if (!meshes->is_array()) throw InputError(file_, "shade_meshes", "is not an array");
    for (size_t i = 0; i < meshes->size(); ++i) readShade((*meshes)[i], false, nullptr, at("", "shade_meshes", i).substr(1));
  }
  // A face with no room is context: a neighbouring building, seen from both sides.
  if (const json* faces = member(model_, "orphaned_faces")) {
    if (!faces->is_array()) throw InputError(file_, "orphaned_faces", "is not an array");
    const ModifierSet generic = mods_.set("", "");
    for (size_t i = 0; i < faces->size(); ++i) {
      const std::string path = at("", "orphaned_faces", i).substr(1);
      const json& f = (*faces)[i];
      std::string mod = ownModifier(f, path);
      if (mod.empty()) mod = Modifiers::face(generic, faceTypeOf(file_, f, path), "Outdoors");
      addSurface("orphaned face " + named(stringOr(f, "identifier", path)), stringOr(f, "identifier", path),
                 Role::Exterior, material(mod, true, true, path), cut(face3d(f, path), path));
    }
  }
  for (const char* kind : {"orphaned_apertures", "orphaned_doors"}) {
    const json* list = member(model_, kind);
    if (list && list->is_array() && !list->empty()) {
      scene_.warnings.push_back(std::to_string(list->size()) + " " + kind +
                                " left out: an aperture or door that belongs to no room lets light into nothing");
    }
  }
}

void HoneybeeReader::readGridsAndViews() {
  const json* radiance = radianceOf(model_);
  if (!radiance) return;
  if (const json* grids = member(*radiance, "sensor_grids")) {
    if (!grids->is_array()) throw InputError(file_, "properties.radiance.sensor_grids", "is not an array");
    for (size_t i = 0; i < grids->size(); ++i) {
      const std::string path = at("properties.radiance", "sensor_grids", i);
      const json& g = (*grids)[i];
      SensorGrid grid;
      grid.identifier = stringOr(g, "identifier", "grid " + std::to_string(i + 1));
      grid.display_name = stringOr(g, "display_name", grid.identifier);
      grid.room = stringOr(g, "room_identifier", "");
      const json* sensors = member(g, "sensors");
      if (!sensors || !sensors->is_array()) throw InputError(file_, at(path, "sensors"), "missing or not an array");
      for (size_t k = 0; k < sensors->size(); ++k) {
        const std::string spath = at(path, "sensors", k);
        const json& s = (*sensors)[k];
        if (!member(s, "pos") || !member(s, "dir")) throw InputError(file_, spath, "a sensor needs pos and dir");
        const glm::dvec3 dir = point(s["dir"], at(spath, "dir"));
        if (!(glm::length(dir) > 0)) throw InputError(file_, at(spath, "dir"), "a sensor's direction must not be zero");
        grid.positions.push_back(point(s["pos"], at(spath, "pos")));
        grid.directions.push_back(glm::normalize(dir));
      }
      scene_.sensor_grids.push_back(std::move(grid));
    }
  }
  if (const json* views = member(*radiance, "views")) {
    if (!views->is_array()) throw InputError(file_, "properties.radiance.views", "is not an array");
    for (size_t i = 0; i < views->size(); ++i) {
      const std::string path = at("properties.radiance", "views", i);
      const json& v = (*views)[i];
      const std::string id = stringOr(v, "identifier", "view " + std::to_string(i + 1));
      const std::string type = stringOr(v, "view_type", "v");
      if (type != "v") {
        scene_.warnings.push_back("view " + named(id) + " is of Radiance type -vt" + type +
                                  "; only perspective views (-vtv) are rendered, it is left out");
        continue;
      }
      Camera c;
      c.name = id;
      c.position = point(v.value("position", json()), at(path, "position"));
      c.direction = glm::normalize(point(v.value("direction", json()), at(path, "direction")));
      c.up = point(v.value("up_vector", json::array({0, 0, 1})), at(path, "up_vector"));
      const double h = v.value("h_size", 60.0), vv = v.value("v_size", 60.0);
      if (!(h > 0 && h < 180 && vv > 0 && vv < 180)) {
        throw InputError(file_, path, "a perspective view's h_size and v_size must be between 0 and 180 degrees");
      }
      c.yfov_degrees = vv;
      c.aspect = std::tan(h * M_PI / 360) / std::tan(vv * M_PI / 360);
      scene_.cameras.push_back(c);
    }
  }
}

Scene HoneybeeReader::read() {
  scene_.file = file_;
  scene_.format = "Honeybee";
  scene_.units_to_metres = unitsOf(file_, model_);
  scene_.up_axis = 'z';
  if (const json* rooms = member(model_, "rooms")) {
    if (!rooms->is_array()) throw InputError(file_, "rooms", "is not an array");
    for (size_t i = 0; i < rooms->size(); ++i) readRoom((*rooms)[i], at("", "rooms", i).substr(1));
  }
  readOrphans();
  readGridsAndViews();
  operateApertureGroups();
  if (air_boundaries_ > 0) {
    scene_.warnings.push_back(std::to_string(air_boundaries_) +
                              " air boundary face(s) left open: the rooms on either side are one space");
  }
  if (!interior_glass_.empty()) {
    scene_.warnings.push_back(std::to_string(interior_glass_.size()) + " glazed aperture(s) or door(s) between rooms, e.g. " +
                              named(interior_glass_.front()) +
                              ", are opaque and black: dayflux passes daylight only from outside to inside");
  }
  if (scene_.surfaces.empty()) throw InputError(file_, "", "the Honeybee model has no rooms, faces or shades");
  return std::move(scene_);
}

}  // namespace

Scene loadHoneybee(const std::string& path, const std::string& text) {
  const json model = parseJsonFile(path, text, "a Honeybee model");
  if (!model.is_object() || !model.contains("type") || model["type"] != "Model") {
    throw InputError(path, "type", "a Honeybee model's type must be \"Model\"");
  }
  try {
    return HoneybeeReader(path, model).read();
  } catch (const json::exception& e) {
    // A member of the wrong JSON type where the reader used a default.
    throw InputError(path, "", std::string("malformed Honeybee model: ") + gltf::printable(e.what()));
  }
}

}  // namespace dayflux
