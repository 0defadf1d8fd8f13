#include "scene/scene.h"

namespace dayflux {

const char* roleName(Role r) {
  switch (r) {
    case Role::Interior: return "interior";
    case Role::Exterior: return "exterior";
    case Role::Window: return "window";
    case Role::Opening: return "opening";
  }
  return "?";
}

std::optional<Role> parseRole(const std::string& s) {
  if (s == "interior") return Role::Interior;
  if (s == "exterior") return Role::Exterior;
  if (s == "window") return Role::Window;
  if (s == "opening") return Role::Opening;
  return std::nullopt;
}

size_t Scene::triangleCount() const {
  size_t n = 0;
  for (const auto& s : surfaces) n += s.triangles.size();
  return n;
}

size_t Scene::triangleCount(Role r) const {
  size_t n = 0;
  for (const auto& s : surfaces) {
    if (s.role == r) n += s.triangles.size();
  }
  return n;
}

int Scene::shadeGroupIndex(const ShadeGroup& shade) {
  for (size_t g = 0; g < shade_groups.size(); ++g) {
    const ShadeGroup& known = shade_groups[g];
    if (known.identifier != shade.identifier) continue;
    const bool same = known.transmittance == shade.transmittance && known.reflectance == shade.reflectance &&
                      known.operable == shade.operable && known.closed_glazing == shade.closed_glazing;
    return same ? int(g) : -1;
  }
  shade_groups.push_back(shade);
  return int(shade_groups.size() - 1);
}

}  // namespace dayflux
