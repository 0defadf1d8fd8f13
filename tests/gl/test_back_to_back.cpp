// Two surfaces in one plane facing opposite ways: a storey's floor on the ceiling below it, the
// two faces of a wall between rooms, a wall's outer skin on its inner face. Every multi-storey
// model has them. The item buffers must show the face whose front faces the eye; a back face
// that wins the depth tie swallows the light (and a sensor above it reads low). Each case is
// compared with its twin whose parts are 2 mm apart, where no tie can happen.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "daylight/pipeline.h"
#include "escape_check.h"
#include "gl_fixture.h"
#include "scene_builder.h"
#include "validation_log.h"

using namespace dayflux;

namespace {
const test::ValidationCase kTwins{
    "Back-to-back surfaces", "storeys and rooms back to back against their twins 2 mm apart",
    "sensors in two storeys whose floor lies on the ceiling below, and in two rooms sharing a wall, with and without outer skins on the walls",
    "the same building with its parts 2 mm apart, where no two faces coincide"};
}  // namespace

namespace {

struct Materials {
  int floor, wall, ceiling, glass, skin;
};

Materials addMaterials(test::SceneBuilder& sb) {
  return {sb.material(glm::dvec3(0.3)), sb.material(glm::dvec3(0.6)), sb.material(glm::dvec3(0.8)),
          sb.glass(0.8, 1.52), sb.material(glm::dvec3(0.35))};
}

// A rectangle split into nx x ny rectangles: the same plane triangulated differently from a
// neighbour's single rectangle, as exported models are.
void splitRectangle(test::SceneBuilder& sb, const glm::dvec3& o, const glm::dvec3& u,
                    const glm::dvec3& v, int nx, int ny, int material, Role role = Role::Interior) {
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      sb.rectangle(o + u * (double(i) / nx) + v * (double(j) / ny), u / double(nx), v / double(ny),
                   material, role);
    }
  }
}

// A room [x0, x0 + 4] x [y0, y0 + 3] x [0, 3] (south is +z) with a 2 x 1.5 m window in the south
// wall at sill 0.9 m. `split_floor` triangulates the floor as 3 x 2 pieces; `skins` adds the
// outside of the walls and the roof as exterior surfaces lying on the inner faces.
void room(test::SceneBuilder& sb, const Materials& m, double x0, double y0, bool split_floor,
          bool skins, bool west_wall = true, bool east_wall = true) {
  const double w = 4, h = 3, d = 3;
  const glm::dvec3 o(x0, y0, 0), X(w, 0, 0), Y(0, h, 0), Z(0, 0, d);
  if (split_floor) {
    splitRectangle(sb, o, Z, X, 2, 3, m.floor);
  } else {
    sb.rectangle(o, Z, X, m.floor);
  }
  sb.rectangle(o + Y, X, Z, m.ceiling);
  if (west_wall) sb.rectangle(o, Y, Z, m.wall);
  if (east_wall) sb.rectangle(o + X, Z, Y, m.wall);
  sb.rectangle(o, X, Y, m.wall);  // north, z = 0, faces +z
  // South wall z = 3 faces -z, with the window hole.
  const double a0 = 1 / w, a1 = 3 / w, b0 = 0.9 / h, b1 = 2.4 / h;
  sb.rectangleWithHole(o + Z + X, -X, Y, 1 - a1, 1 - a0, b0, b1, m.wall);
  sb.rectangle(o + Z + glm::dvec3(3, 0.9, 0), glm::dvec3(-2, 0, 0), glm::dvec3(0, 1.5, 0), m.glass,
               Role::Window, "window");
  if (skins) {
    // Outer faces: north faces -z, south +z (with the hole), west -x, east +x, roof +y.
    sb.rectangle(o, Y, X, m.skin, Role::Exterior);
    sb.rectangleWithHole(o + Z, X, Y, a0, a1, b0, b1, m.skin, Role::Exterior);
    if (west_wall) sb.rectangle(o, Z, Y, m.skin, Role::Exterior);
    if (east_wall) sb.rectangle(o + X, Y, Z, m.skin, Role::Exterior);
    sb.rectangle(o + Y, Z, X, m.skin, Role::Exterior);
  }
}

std::vector<Sensor> gridIn(double x0, double y0) {
  std::vector<Sensor> s;
  for (double x : {0.7, 2.1, 3.3}) {
    for (double z : {0.6, 1.7, 2.55}) s.push_back({{x0 + x, y0 + 0.85, z}, {0, 1, 0}});
  }
  return s;
}

SolveRequest request() {
  SolveRequest r;
  r.scene_path = "<test>";
  r.daylight.sky = "uniform";
  r.daylight.sky_given = true;
  r.daylight.diffuse_horizontal_lux = 10000;
  r.daylight.ground_reflectance = 0.2;
  r.mesh.element_size = 0.25;
  r.solver.tolerance = 1e-4;
  r.backend = test::testBackend();
  return r;
}

struct Outcome {
  std::vector<double> lux;
};

Outcome solveAndCheckEscape(const Scene& scene, const std::vector<Sensor>& sensors,
                            const char* name) {
  Progress quiet(true);
  const SolveRequest req = request();
  const SolveResult r = solveScene(scene, req, quiet, sensors);
  Outcome out;
  for (const auto& reading : r.readings) {
    CHECK_FALSE(reading.inside_geometry);
    out.lux.push_back(reading.illuminance);
  }
  test::checkEscapeIsThroughTransitions(r, req, name);
  return out;
}

void checkTwins(const Outcome& touching, const Outcome& apart, const std::string& what) {
  REQUIRE(touching.lux.size() == apart.lux.size());
  for (size_t i = 0; i < touching.lux.size(); ++i) {
    CAPTURE(i);
    CHECK_VALIDATION(kTwins, what + ", sensor " + std::to_string(i), touching.lux[i], apart.lux[i], 0.005);
  }
}

Scene storeys(double gap, bool skins) {
  test::SceneBuilder sb;
  const Materials m = addMaterials(sb);
  room(sb, m, 0, 0, false, skins);
  room(sb, m, 0, 3 + gap, true, skins);
  return sb.build();
}

Scene sideBySide(double gap, bool skins) {
  test::SceneBuilder sb;
  const Materials m = addMaterials(sb);
  room(sb, m, 0, 0, false, skins);
  room(sb, m, 4 + gap, 0, true, skins);
  return sb.build();
}

}  // namespace

TEST_CASE("back to back: two storeys, a floor on the ceiling below, equal their twin 2 mm apart") {
  for (bool skins : {false, true}) {
    CAPTURE(skins);
    std::vector<Sensor> sensors = gridIn(0, 0), upper = gridIn(0, 3);
    sensors.insert(sensors.end(), upper.begin(), upper.end());
    std::vector<Sensor> sensors_apart = gridIn(0, 0), upper_apart = gridIn(0, 3.002);
    sensors_apart.insert(sensors_apart.end(), upper_apart.begin(), upper_apart.end());
    const Outcome touching = solveAndCheckEscape(storeys(0, skins), sensors, "storeys touching");
    const Outcome apart = solveAndCheckEscape(storeys(0.002, skins), sensors_apart, "storeys apart");
    checkTwins(touching, apart, skins ? "storeys, with skins" : "storeys");
  }
}

TEST_CASE("back to back: two rooms sharing a wall equal their twin 2 mm apart") {
  for (bool skins : {false, true}) {
    CAPTURE(skins);
    std::vector<Sensor> sensors = gridIn(0, 0), right = gridIn(4, 0);
    sensors.insert(sensors.end(), right.begin(), right.end());
    std::vector<Sensor> sensors_apart = gridIn(0, 0), right_apart = gridIn(4.002, 0);
    sensors_apart.insert(sensors_apart.end(), right_apart.begin(), right_apart.end());
    const Outcome touching = solveAndCheckEscape(sideBySide(0, skins), sensors, "rooms touching");
    const Outcome apart = solveAndCheckEscape(sideBySide(0.002, skins), sensors_apart, "rooms apart");
    checkTwins(touching, apart, skins ? "shared wall, with skins" : "shared wall");
  }
}
