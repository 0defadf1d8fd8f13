#include "scene/transition_check.h"

#include <cmath>

#include "core/math.h"

namespace dayflux {

namespace {

// Distance along the ray to the nearest triangle of another surface, and that surface's role
// (Möller-Trumbore); false when nothing is hit.
bool firstHit(const Scene& scene, size_t skip, const glm::dvec3& o, const glm::dvec3& d, Role& role) {
  double best = 1e300;
  bool hit = false;
  for (size_t s = 0; s < scene.surfaces.size(); ++s) {
    if (s == skip) continue;
    for (const Triangle& t : scene.surfaces[s].triangles) {
      const glm::dvec3 e1 = t.p[1] - t.p[0], e2 = t.p[2] - t.p[0];
      const glm::dvec3 p = glm::cross(d, e2);
      const double det = glm::dot(e1, p);
      if (std::abs(det) < 1e-14) continue;
      const glm::dvec3 q = o - t.p[0];
      const double u = glm::dot(q, p) / det;
      if (u < 0 || u > 1) continue;
      const glm::dvec3 r = glm::cross(q, e1);
      const double v = glm::dot(d, r) / det;
      if (v < 0 || u + v > 1) continue;
      const double dist = glm::dot(e2, r) / det;
      if (dist > 1e-6 && dist < best) {
        best = dist;
        role = scene.surfaces[s].role;
        hit = true;
      }
    }
  }
  return hit;
}

}  // namespace

std::vector<std::string> orientTransitions(Scene& scene) {
  std::vector<std::string> warnings;
  for (size_t s = 0; s < scene.surfaces.size(); ++s) {
    Surface& surface = scene.surfaces[s];
    if (!isTransition(surface.role) || surface.triangles.empty()) continue;
    // The surface's largest triangle gives the normal and the point to look from.
    const Triangle* big = &surface.triangles[0];
    double big_area = 0;
    for (const Triangle& t : surface.triangles) {
      const double a = glm::length(glm::cross(t.p[1] - t.p[0], t.p[2] - t.p[0]));
      if (a > big_area) {
        big_area = a;
        big = &t;
      }
    }
    const glm::dvec3 n = glm::normalize(glm::cross(big->p[1] - big->p[0], big->p[2] - big->p[0]));
    const glm::dvec3 c = (big->p[0] + big->p[1] + big->p[2]) / 3.0;
    const Frame f = Frame::fromNormal(n);
    // 1 + 3 x 8 directions in a cone of 60 degrees about each side's normal.
    int front = 0, back = 0;
    for (int side = 0; side < 2; ++side) {
      const double sign = side == 0 ? 1 : -1;
      for (int ring = 0; ring < 4; ++ring) {
        const double polar = ring * 20 * kPiValue / 180;
        for (int k = 0; k < (ring == 0 ? 1 : 8); ++k) {
          const double az = k * kPiValue / 4;
          const glm::dvec3 d = sign * std::cos(polar) * f.n +
                               std::sin(polar) * (std::cos(az) * f.t1 + std::sin(az) * f.t2);
          Role role = Role::Exterior;
          if (firstHit(scene, s, c, glm::normalize(d), role) && role == Role::Interior) {
            (side == 0 ? front : back) += 1;
          }
        }
      }
    }
    if (back > front + 4) {
      for (Triangle& t : surface.triangles) std::swap(t.p[1], t.p[2]);
      warnings.push_back(surface.name + ": this " + roleName(surface.role) +
                         "'s front faced away from the room (a transition surface's front must "
                         "face the interior); turned it round");
    }
  }
  return warnings;
}

}  // namespace dayflux
