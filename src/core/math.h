#pragma once
#include <algorithm>
#include <cmath>
#include <optional>

#include <glm/glm.hpp>

namespace dayflux {

inline constexpr double kPiValue = 3.14159265358979323846;

// The unit vector along a direction given by a user, or nullopt where it is zero (below 1e-12)
// or not finite. Scaled by its largest component first: the length of (1, 0, 1e308) overflows to
// infinity, and dividing by it would give a zero "unit" vector.
inline std::optional<glm::dvec3> unitDirection(const glm::dvec3& d) {
  const double largest = std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)});
  if (!(largest > 1e-12) || !std::isfinite(largest)) return std::nullopt;
  const glm::dvec3 scaled = d / largest;
  return scaled / glm::length(scaled);
}

// An orthonormal frame (t1, t2, n) with t1 x t2 = n: the local axes of a hemicube.
struct Frame {
  glm::dvec3 t1{1, 0, 0}, t2{0, 1, 0}, n{0, 0, 1};

  static Frame fromNormal(const glm::dvec3& normal) {
    Frame f;
    f.n = glm::normalize(normal);
    // Pick the world axis least aligned with n, so the frame is well conditioned; fixed rules
    // keep it deterministic.
    const glm::dvec3 a = std::abs(f.n.x) < 0.6 ? glm::dvec3(1, 0, 0)
                         : std::abs(f.n.y) < 0.6 ? glm::dvec3(0, 1, 0)
                                                 : glm::dvec3(0, 0, 1);
    f.t1 = glm::normalize(glm::cross(a, f.n));
    f.t2 = glm::cross(f.n, f.t1);
    return f;
  }
  glm::dvec3 toWorld(const glm::dvec3& local) const { return local.x * t1 + local.y * t2 + local.z * n; }
  glm::dvec3 toLocal(const glm::dvec3& world) const {
    return {glm::dot(world, t1), glm::dot(world, t2), glm::dot(world, n)};
  }
};

}  // namespace dayflux
