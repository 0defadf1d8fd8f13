#pragma once
// Closed forms the tests compare against, written independently of the code under test.
#include <cmath>
#include <vector>

#include <glm/glm.hpp>

namespace dayflux::test {

// Configuration factor from a differential area at `p` with unit normal `n` to a planar polygon
// (vertices in order), by Lambert's contour integral: F = 1/(2 pi) sum_k gamma_k n . (R_k x
// R_k+1)/|R_k x R_k+1|, with R_k the vectors to the vertices and gamma_k the angle between
// consecutive ones. The polygon must lie wholly in front of the element; its winding does not
// matter (the magnitude is returned).
inline double pointToPolygon(const glm::dvec3& p, const glm::dvec3& n,
                             const std::vector<glm::dvec3>& polygon) {
  double sum = 0;
  for (size_t k = 0; k < polygon.size(); ++k) {
    const glm::dvec3 a = polygon[k] - p, b = polygon[(k + 1) % polygon.size()] - p;
    const glm::dvec3 c = glm::cross(a, b);
    const double len = glm::length(c);
    if (len <= 0) continue;
    const double gamma = std::atan2(len, glm::dot(a, b));
    sum += gamma * glm::dot(n, c) / len;
  }
  return std::abs(sum) / (2 * 3.14159265358979323846);
}

}  // namespace dayflux::test
