#pragma once
#include <glm/glm.hpp>

namespace dayflux {

inline constexpr double kPiValue = 3.14159265358979323846;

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
