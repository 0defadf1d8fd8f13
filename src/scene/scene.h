#pragma once
// The scene model: what a model file (glTF, Honeybee, OBJ, Radiance) says about the room once
// transforms are applied and materials are turned into optics (docs/scene-conventions.md). As
// loaded it is in the file's own units and frame (`units_to_metres`, `up_axis`); toSceneFrame
// (daylight/model_input.h) brings it into metres with +Y up before anything else sees it.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "daylight/glazing.h"

namespace dayflux {

enum class Role : uint8_t { Interior = 0, Exterior = 1, Window = 2, Opening = 3 };
inline constexpr int kRoleCount = 4;

const char* roleName(Role r);
// "interior", "exterior", "window", "opening"; nullopt otherwise.
std::optional<Role> parseRole(const std::string& s);
inline bool isTransition(Role r) { return r == Role::Window || r == Role::Opening; }

// Photopic value of a linear RGB triple (Rec. 709 / sRGB primaries).
inline double photopic(const glm::dvec3& c) { return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z; }

struct Material {
  std::string name;  // as the file names it: what --materials rules match
  glm::dvec3 reflectance{0.5, 0.5, 0.5};  // diffuse, linear RGB
  glm::dvec3 luminance{0, 0, 0};          // cd/m2 emitted (Lambertian), linear RGB
  bool double_sided = false;
  bool glazed = false;                    // has KHR_materials_transmission
  Glazing glazing;                        // used when glazed
  std::optional<Role> role;               // material extras.dayflux.role
};

struct Triangle {
  glm::dvec3 p[3];
};

// One glTF primitive instance: its triangles in the scene frame and what they are.
struct Surface {
  std::string name;  // "node 'Wall' mesh 'Wall' primitive 0": names it in messages
  // The name the file gives the object (glTF node, Honeybee identifier, OBJ group, Radiance
  // surface identifier): what --materials rules match besides the material's name.
  std::string node;
  Role role = Role::Interior;
  int material = -1;  // index into Scene::materials (a default grey one exists for "none")
  std::vector<Triangle> triangles;
  int shade_group = -1;  // a window's shade: index into Scene::shade_groups, -1 for none
  std::string room;      // the room it bounds, where the model says (a Honeybee room's identifier)
};

struct Camera {
  std::string name;
  glm::dvec3 position{0};
  glm::dvec3 direction{0, 0, -1};
  glm::dvec3 up{0, 1, 0};
  double yfov_degrees = 60;
  double aspect = 1.5;
};

// A set of sensor points the model itself defines (a Honeybee sensor grid), in the model's frame
// until toSceneFrame; solved, and reported, grid by grid when no sensors are given otherwise.
struct SensorGrid {
  std::string identifier;
  std::string display_name;
  std::string room;  // the room it belongs to, where the model says
  std::vector<glm::dvec3> positions;
  std::vector<glm::dvec3> directions;  // unit
};

// Objects whose optics (or geometry) change between states: a Honeybee dynamic aperture group
// (electrochromic glass, blinds drawn) or dynamic shade. Kept for operable shading; the solve
// uses the surfaces as modelled.
struct DynamicState {
  std::string name;            // the state's modifier, as the model names it
  int material = -1;           // index into Scene::materials; -1: the surfaces' own
  std::vector<Triangle> shades;  // geometry the state adds (a drawn awning), model frame
};
struct DynamicGroup {
  std::string identifier;
  std::vector<size_t> surfaces;  // indices into Scene::surfaces
  std::vector<DynamicState> states;
};

// A diffusing shade over a group of windows (a roller blind, a translucent screen). Drawn, it
// turns all that comes through the glazing, beam sunlight included, into Lambertian light (tau
// of it) and sends rho of the room's light back in; the rest it absorbs. An operable group is
// drawn or not hour by hour (LM-83's rule); a fixed one is always drawn.
//
// Or, where `closed_glazing` names a glazed material, switched glazing (an electrochromic pane, a
// Honeybee aperture group's shaded state): closed, its windows are glass of that material, which
// passes light along its direction as any glazing does; transmittance and reflectance are unused.
struct ShadeGroup {
  std::string identifier;
  double transmittance = 0;  // photopic, diffuse
  double reflectance = 0;    // photopic, its room side
  bool operable = true;
  std::string defined_by;    // where: "--materials rules[2]", for messages
  int closed_glazing = -1;   // index into Scene::materials; -1: a diffusing shade
  bool diffusing() const { return closed_glazing < 0; }
};

struct Scene {
  std::string file;
  std::string format = "glTF";  // the format it was read from, for messages and reports
  // The frame the coordinates are in as loaded: metres per unit and which axis is up ('y' or
  // 'z'). A loader sets what its format says (Honeybee states its units and is Z-up); options
  // override it.
  double units_to_metres = 1;
  char up_axis = 'y';
  std::vector<Material> materials;
  std::vector<Surface> surfaces;
  std::vector<Camera> cameras;
  std::vector<SensorGrid> sensor_grids;
  std::vector<DynamicGroup> dynamic_groups;
  std::vector<ShadeGroup> shade_groups;
  std::vector<std::string> warnings;
  size_t degenerate_triangles = 0;  // skipped (zero area or repeated vertices)

  size_t triangleCount() const;
  // Counts of surfaces' triangles per role.
  size_t triangleCount(Role r) const;
  // The index of the shade group named as `shade` is, added if new; -1 when a group of that name
  // exists with other optics (the caller names both places).
  int shadeGroupIndex(const ShadeGroup& shade);
};

}  // namespace dayflux
