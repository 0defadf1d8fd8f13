#pragma once
// The scene frame (glTF: +Y up; by default +X east and -Z true north) against the sky's
// east-north-up frame. `north_degrees` is --north: true north lies that many degrees clockwise,
// seen from above, from -Z.
#include <cmath>

#include <glm/glm.hpp>

#include "sky/direction.h"

namespace dayflux {

class Orientation {
 public:
  explicit Orientation(double north_degrees = 0) {
    const double t = north_degrees * sky::kDeg;
    north_ = {std::sin(t), 0, -std::cos(t)};
    east_ = {std::cos(t), 0, std::sin(t)};
  }
  sky::Enu toEnu(const glm::dvec3& d) const { return {glm::dot(d, east_), glm::dot(d, north_), d.y}; }
  glm::dvec3 toScene(const sky::Enu& d) const { return d.x * east_ + d.y * north_ + glm::dvec3(0, d.z, 0); }

 private:
  glm::dvec3 north_, east_;
};

}  // namespace dayflux
