#pragma once
// The scene model: what a glTF file says about the room once node transforms are applied and
// materials are turned into optics (docs/scene-conventions.md). Everything in metres, in the
// scene frame (+Y up).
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
  std::string name;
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
  Role role = Role::Interior;
  int material = -1;  // index into Scene::materials (a default grey one exists for "none")
  std::vector<Triangle> triangles;
};

struct Camera {
  std::string name;
  glm::dvec3 position{0};
  glm::dvec3 direction{0, 0, -1};
  glm::dvec3 up{0, 1, 0};
  double yfov_degrees = 60;
  double aspect = 1.5;
};

struct Scene {
  std::string file;
  std::vector<Material> materials;
  std::vector<Surface> surfaces;
  std::vector<Camera> cameras;
  std::vector<std::string> warnings;
  size_t degenerate_triangles = 0;  // skipped (zero area or repeated vertices)

  size_t triangleCount() const;
  // Counts of surfaces' triangles per role.
  size_t triangleCount(Role r) const;
};

}  // namespace dayflux
