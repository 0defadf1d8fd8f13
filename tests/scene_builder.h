#pragma once
// Builds scenes in code for the tests: rectangles and boxes with given optics and roles.
#include <string>

#include "scene/scene.h"

namespace dayflux::test {

class SceneBuilder {
 public:
  SceneBuilder();
  // A material; returns its index.
  int material(const glm::dvec3& reflectance, const glm::dvec3& luminance = glm::dvec3(0),
               bool double_sided = false);
  int glass(double normal_transmittance, double ior = 1.5);
  // Rectangle with corners origin, origin + u, origin + u + v, origin + v; its front faces
  // u x v.
  SceneBuilder& rectangle(const glm::dvec3& origin, const glm::dvec3& u, const glm::dvec3& v,
                          int material, Role role = Role::Interior, const std::string& name = "");
  // The rectangle origin + [0,1]u + [0,1]v (front u x v) less the hole [a0,a1] x [b0,b1] (in
  // fractions of u and v), as up to eight rectangles; the hole itself is not added.
  SceneBuilder& rectangleWithHole(const glm::dvec3& origin, const glm::dvec3& u,
                                  const glm::dvec3& v, double a0, double a1, double b0, double b1,
                                  int material, Role role = Role::Interior);
  // Axis-aligned box [lo, hi] with its faces' fronts facing inwards.
  SceneBuilder& boxInside(const glm::dvec3& lo, const glm::dvec3& hi, int material,
                          Role role = Role::Interior);
  Scene build() const { return scene_; }
  Scene& scene() { return scene_; }

 private:
  Scene scene_;
};

}  // namespace dayflux::test
