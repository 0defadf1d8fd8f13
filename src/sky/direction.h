#pragma once
// Directions in the sky code are unit vectors in a local east-north-up frame (x east, y north,
// z up). The scene frame (glTF, +Y up, -Z north by default) is converted to it in one place,
// scene/orientation.h, so the sky models never see scene conventions.
#include <cmath>
#include <glm/glm.hpp>

namespace dayflux::sky {

using Enu = glm::dvec3;

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDeg = kPi / 180.0;

// altitude above the horizon and compass azimuth (0 north, pi/2 east), radians.
inline Enu enuFromAltAz(double altitude, double azimuth) {
  const double c = std::cos(altitude);
  return {c * std::sin(azimuth), c * std::cos(azimuth), std::sin(altitude)};
}
inline double altitudeOf(const Enu& d) { return std::asin(glm::clamp(d.z, -1.0, 1.0)); }
// Compass azimuth in [0, 2 pi).
inline double azimuthOf(const Enu& d) {
  double a = std::atan2(d.x, d.y);
  return a < 0 ? a + 2 * kPi : a;
}

}  // namespace dayflux::sky
