#pragma once
// EN 17037's exposure to sunlight in a model: per window, the hours of a chosen day (1 February to
// 21 March) during which the sun, above the standard's minimum altitude, is seen from the window's
// reference point; per room (Surface::room) for its windows together, and for all the windows
// together (their hours joined, not added where they overlap). docs/standards.md, section 3, says what of the standard's rules is not confirmed.
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "annual/en17037.h"
#include "annual/epw.h"
#include "scene/scene.h"

namespace dayflux::annual {

struct WindowSunlight {
  std::string window;          // the surface's name
  glm::dvec3 reference_point;  // scene frame
  double hours = 0;
  en17037::Recommendation level = en17037::Recommendation::NotMet;
};

// A room's windows together (their hours joined).
struct RoomSunlight {
  std::string room;            // Surface::room; empty: windows the model puts in no room
  std::vector<size_t> windows;  // indices into SunlightExposure::windows
  double hours = 0;
  en17037::Recommendation level = en17037::Recommendation::NotMet;
};

struct SunlightExposure {
  int year = 0, month = 3, day = 21;
  double minimum_altitude_deg = 0;
  std::vector<WindowSunlight> windows;
  // Per room, in the order of their first window; one entry (room "") where the model has no
  // rooms, the whole model being one room then.
  std::vector<RoomSunlight> rooms;
  double hours = 0;  // any window
  en17037::Recommendation level = en17037::Recommendation::NotMet;
};

// The reference point of window surface `s` (scene frame, +Y up): in the plane of its inside face,
// halfway across its width, 1.2 m above the floor in front of it and at least 0.3 m above its sill
// (kept inside the window when that is higher than its head).
glm::dvec3 sunlightReferencePoint(const Scene& scene, size_t s);

// Whether the sun is seen through a window, by rays against the scene's opaque triangles (each
// surface's box first: most rays pass most surfaces by).
class SunTracer {
 public:
  explicit SunTracer(const Scene& scene);
  // The sun along `to_sun` (scene frame) from `point` through window surface `s`: it lies outside
  // the window and no opaque triangle blocks the ray.
  bool seen(size_t s, const glm::dvec3& point, const glm::dvec3& to_sun) const;

 private:
  struct Box {
    glm::dvec3 lo{1e300}, hi{-1e300};
    bool crossedBy(const glm::dvec3& origin, const glm::dvec3& direction) const;
  };
  const Scene& scene_;
  std::vector<glm::dvec3> normals_;
  std::vector<Box> boxes_;
};

// Every window or opening of the scene facing within 60 degrees of horizontal (roof lights are
// not in the standard's method), on the day given. `north`: --north in degrees.
SunlightExposure sunlightExposure(const Scene& scene, const EpwLocation& location, double north, int year,
                                  int month, int day, double minimum_altitude_deg);

}  // namespace dayflux::annual
