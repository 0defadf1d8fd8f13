// EN 17037's exposure to sunlight in a model: the reference point of a window, the sun traced
// from it through the window against the model, hours against the day length's closed form.
#include <doctest/doctest.h>

#include <cmath>

#include "annual/sunlight_exposure.h"
#include "scene_builder.h"

using namespace dayflux;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A 4 x 3 x 5 m room (y up, -Z north): a 2 x 1.2 m window at sill 0.9 m in its south wall (z = 5)
// or, with `north`, in its north wall (z = 0).
Scene room(bool north = false) {
  test::SceneBuilder sb;
  const int grey = sb.material(glm::dvec3(0.5));
  sb.boxInside({0, 0, 0}, {4, 3, 5}, grey);
  const size_t wall = north ? 4 : 5;  // boxInside's "wall z-" and "wall z+"
  sb.scene().surfaces.erase(sb.scene().surfaces.begin() + std::ptrdiff_t(wall));
  if (north) {
    sb.rectangleWithHole({0, 0, 0}, {4, 0, 0}, {0, 3, 0}, 0.25, 0.75, 0.3, 0.7, grey);
    sb.rectangle({1, 0.9, 0}, {2, 0, 0}, {0, 1.2, 0}, sb.glass(0.8), Role::Window, "north window");
  } else {
    sb.rectangleWithHole({0, 0, 5}, {0, 3, 0}, {4, 0, 0}, 0.3, 0.7, 0.25, 0.75, grey);
    sb.rectangle({1, 0.9, 5}, {0, 1.2, 0}, {2, 0, 0}, sb.glass(0.8), Role::Window, "south window");
  }
  return sb.build();
}

annual::EpwLocation at52North() {
  annual::EpwLocation l;
  l.latitude = 52;
  l.longitude = 0;
  l.time_zone = 0;
  return l;
}

// Hours of the day with the sun at least `h_min` up at latitude `lat` (degrees): cos H =
// (sin h_min - sin lat sin d) / (cos lat cos d), the declination d at noon from Spencer's (1971)
// Fourier series (within 0.04 degrees; the day's change of d, 0.4 degrees, is left out).
double dayAbove(double lat, int day_of_year, double h_min) {
  const double g = 2 * kPi * (day_of_year - 0.5) / 365;
  const double d = 0.006918 - 0.399912 * std::cos(g) + 0.070257 * std::sin(g) - 0.006758 * std::cos(2 * g) +
                   0.000907 * std::sin(2 * g) - 0.002697 * std::cos(3 * g) + 0.00148 * std::sin(3 * g);
  const double phi = lat * kPi / 180, h = h_min * kPi / 180;
  const double c = (std::sin(h) - std::sin(phi) * std::sin(d)) / (std::cos(phi) * std::cos(d));
  return 2 * std::acos(c) * 180 / kPi / 15;
}

}  // namespace

TEST_CASE("sunlight: the reference point is on the window's inside face, halfway across, 1.2 m up") {
  const Scene s = room();
  const glm::dvec3 p = annual::sunlightReferencePoint(s, s.surfaces.size() - 1);
  CHECK(p.x == doctest::Approx(2.0));
  CHECK(p.y == doctest::Approx(1.2));  // max(floor + 1.2, sill + 0.3) = max(1.2, 1.2)
  CHECK(p.z == doctest::Approx(5.0));
}

TEST_CASE("sunlight: an open south window sees the sun for the day above the minimum altitude; a north one never") {
  // 21 March 2023 (day 80) at 52 degrees north, 12 degrees minimum altitude: the equinox sun is
  // south of the east-west line whenever it is up, so a south window in the open sees all of it.
  const auto south = annual::sunlightExposure(room(), at52North(), 0, 2023, 3, 21, 12);
  REQUIRE(south.windows.size() == 1);
  CHECK(south.windows[0].hours == doctest::Approx(dayAbove(52, 80, 12)).epsilon(0.005));  // 3 minutes
  CHECK(south.hours == doctest::Approx(south.windows[0].hours));
  CHECK(south.level == annual::en17037::Recommendation::High);  // > 4 h
  const auto north = annual::sunlightExposure(room(true), at52North(), 0, 2023, 3, 21, 12);
  REQUIRE(north.windows.size() == 1);
  CHECK(north.windows[0].hours == 0);
  CHECK(north.level == annual::en17037::Recommendation::NotMet);
  // Turning the model: with --north 180 the "south" window faces north.
  CHECK(annual::sunlightExposure(room(), at52North(), 180, 2023, 3, 21, 12).hours == 0);
}

TEST_CASE("sunlight: a building across the street takes the sun away; the minimum altitude shortens the day") {
  Scene s = room();
  test::SceneBuilder sb;
  // 15 m high, 6 m south of the window, 60 m wide: from 1.2 m up it stands 54 degrees high, above
  // the equinox sun's 38 degrees at noon.
  sb.rectangle({-30, 0, 11}, {60, 0, 0}, {0, 15, 0}, sb.material(glm::dvec3(0.3)), Role::Exterior, "block");
  for (const Surface& b : sb.build().surfaces) {
    Surface copy = b;
    copy.material = 0;
    s.surfaces.push_back(copy);
  }
  CHECK(annual::sunlightExposure(s, at52North(), 0, 2023, 3, 21, 12).hours == 0);
  const double low = annual::sunlightExposure(room(), at52North(), 0, 2023, 3, 21, 5).hours;
  const double high = annual::sunlightExposure(room(), at52North(), 0, 2023, 3, 21, 20).hours;
  CHECK(low > high);
  CHECK(high == doctest::Approx(dayAbove(52, 80, 20)).epsilon(0.005));
}

TEST_CASE("sunlight: each room's windows together: a south room meets a level, a north room of the same model none") {
  // Two rooms side by side (x 0..4 and 4..8): the first with a south window, the second with a
  // north one.
  Scene s = room();
  for (Surface& surface : s.surfaces) surface.room = "south room";
  Scene north = room(true);
  for (Surface& surface : north.surfaces) {
    for (Triangle& t : surface.triangles) {
      for (glm::dvec3& p : t.p) p.x += 4;
    }
    surface.room = "north room";
  }
  s.surfaces.insert(s.surfaces.end(), north.surfaces.begin(), north.surfaces.end());  // the same materials
  const auto r = annual::sunlightExposure(s, at52North(), 0, 2023, 3, 21, 12);
  REQUIRE(r.rooms.size() == 2);
  CHECK(r.rooms[0].room == "south room");
  CHECK(r.rooms[1].room == "north room");
  REQUIRE(r.rooms[0].windows.size() == 1);
  REQUIRE(r.rooms[1].windows.size() == 1);
  const double south_alone = annual::sunlightExposure(room(), at52North(), 0, 2023, 3, 21, 12).hours;
  CHECK(south_alone > 4);
  CHECK(r.rooms[0].hours == doctest::Approx(south_alone));  // the neighbour lies beside it, not in front
  CHECK(r.rooms[0].level == annual::en17037::Recommendation::High);
  CHECK(r.rooms[1].hours == 0);
  CHECK(r.rooms[1].level == annual::en17037::Recommendation::NotMet);
  CHECK(r.hours == doctest::Approx(r.rooms[0].hours));  // the model together: the union
  // Without rooms the whole model is one.
  const auto plain = annual::sunlightExposure(room(), at52North(), 0, 2023, 3, 21, 12);
  REQUIRE(plain.rooms.size() == 1);
  CHECK(plain.rooms[0].room.empty());
  CHECK(plain.rooms[0].hours == plain.hours);
}
