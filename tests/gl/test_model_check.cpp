// The model check on the mistakes real models have: a room exported inside out (all of it, or
// some faces), a roof left out, a wall short of the ceiling. Each scene is built here; the
// answers are compared with the correctly built room's, and the messages are checked.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"
#include "daylight/pipeline.h"
#include "gl_fixture.h"
#include "scene/model_check.h"
#include "scene_builder.h"
#include "support.h"

using namespace dayflux;

namespace {

// A 4 x 3 x 5 m room, every face's front inwards: walls in two bands (a 1 m sill band and the
// band above it), the upper band of the x = 4 wall glazed. Every edge is shared by exactly two
// faces, so the room is a closed shell. `roof` false leaves the ceiling out; `short_wall` stops
// the upper band of the z = 5 wall 0.2 m below the ceiling.
Scene room(bool roof = true, bool short_wall = false) {
  test::SceneBuilder sb;
  const int wall = sb.material(glm::dvec3(0.5));
  const int floor = sb.material(glm::dvec3(0.2));
  const int ceiling = sb.material(glm::dvec3(0.7));
  const int glass = sb.glass(0.8);
  const double sill = 1, height = 3, top = short_wall ? 2.8 : height;
  sb.rectangle({0, 0, 0}, {0, 0, 5}, {4, 0, 0}, floor, Role::Interior, "floor");
  if (roof) sb.rectangle({0, height, 0}, {4, 0, 0}, {0, 0, 5}, ceiling, Role::Interior, "ceiling");
  for (const auto& [lo, hi] : {std::pair{0.0, sill}, std::pair{sill, height}}) {
    const glm::dvec3 up(0, hi - lo, 0);
    const std::string band = lo == 0 ? " sill" : " upper";
    sb.rectangle({0, lo, 0}, up, {0, 0, 5}, wall, Role::Interior, "west" + band);
    sb.rectangle({0, lo, 0}, {4, 0, 0}, up, wall, Role::Interior, "north" + band);
    if (lo == 0) {
      sb.rectangle({4, lo, 0}, {0, 0, 5}, up, wall, Role::Interior, "east sill");
    } else {
      sb.rectangle({4, lo, 0}, {0, 0, 5}, up, glass, Role::Window, "east window");
    }
    const glm::dvec3 south_up(0, (lo == 0 ? hi : top) - lo, 0);
    sb.rectangle({0, lo, 5}, south_up, {4, 0, 0}, wall, Role::Interior, "south" + band);
  }
  return sb.build();
}

void turnRound(Surface& s) {
  for (Triangle& t : s.triangles) std::swap(t.p[1], t.p[2]);
}

SolveRequest overcastRequest() {
  SolveRequest req;
  req.scene_path = "<test>";
  req.daylight.sky = "cie-overcast";
  req.daylight.sky_given = true;
  req.daylight.diffuse_horizontal_lux = 10000;
  req.mesh.element_size = 0.5;
  req.grid = GridSpec{0.85, 0.8};
  req.backend = test::testBackend();
  return req;
}

bool anyProblemHas(const ModelReport& r, const std::string& text) {
  return std::any_of(r.problems.begin(), r.problems.end(),
                     [&](const ModelProblem& p) { return p.message.find(text) != std::string::npos; });
}

size_t flaggedCount(const SolveResult& r) {
  return size_t(std::count_if(r.readings.begin(), r.readings.end(),
                              [](const SensorReading& s) { return s.flagged(); }));
}

void checkSameReadings(const SolveResult& right, const SolveResult& fixed) {
  REQUIRE(right.readings.size() == fixed.readings.size());
  REQUIRE(right.readings.size() > 10);
  for (size_t i = 0; i < right.readings.size(); ++i) {
    CAPTURE(i);
    CHECK(fixed.sensors[i].position.y == doctest::Approx(right.sensors[i].position.y).scale(0));
    CHECK_FALSE(fixed.readings[i].flagged());
    CHECK(fixed.readings[i].illuminance ==
          doctest::Approx(right.readings[i].illuminance).epsilon(0.005).scale(0));
  }
}

}  // namespace

TEST_CASE("model check: the correctly built room has no problem and no flagged sensor") {
  test::testContext();  // ends the test as skipped or failed where the back-end cannot run
  Progress quiet(true);
  const SolveResult r = solveScene(room(), overcastRequest(), quiet);
  CHECK(r.model.rooms == 1);
  CHECK(r.model.windows == 1);
  for (const auto& p : r.model.problems) CHECK_MESSAGE(false, p.message);
  CHECK(flaggedCount(r) == 0);
  // The grid stands on the floor, lit through the window.
  for (const Sensor& s : r.sensors) CHECK(s.position.y == doctest::Approx(0.85).scale(0));
  for (const SensorReading& s : r.readings) CHECK(s.illuminance > 50);
}

TEST_CASE("model check: a room exported inside out is turned round and solved as the right one") {
  test::testContext();  // ends the test as skipped or failed where the back-end cannot run
  Progress quiet(true);
  const SolveResult right = solveScene(room(), overcastRequest(), quiet);
  Scene inside_out = room();
  for (Surface& s : inside_out.surfaces) turnRound(s);
  const SolveResult fixed = solveScene(inside_out, overcastRequest(), quiet);
  CHECK(anyProblemHas(fixed.model, "a closed room (floor, ceiling, west sill and 7 more, 20 triangles"));
  CHECK(anyProblemHas(fixed.model, "turned round"));
  checkSameReadings(right, fixed);
}

TEST_CASE("model check: faces of a room turned the wrong way are made to agree with the rest") {
  test::testContext();  // ends the test as skipped or failed where the back-end cannot run
  Progress quiet(true);
  const SolveResult right = solveScene(room(), overcastRequest(), quiet);
  Scene mixed = room();
  for (Surface& s : mixed.surfaces) {
    if (s.name == "ceiling" || s.name == "west upper") turnRound(s);
  }
  const SolveResult fixed = solveScene(mixed, overcastRequest(), quiet);
  CHECK(anyProblemHas(fixed.model, "4 triangle(s) of ceiling, west upper faced the other way"));
  checkSameReadings(right, fixed);
}

TEST_CASE("model check: a room without its roof is reported where the gap is, and its sensors flagged") {
  test::testContext();  // ends the test as skipped or failed where the back-end cannot run
  Progress quiet(true);
  const SolveResult r = solveScene(room(false), overcastRequest(), quiet);
  CHECK(anyProblemHas(r.model, "a gap to the outside"));
  // The longest edge left open runs along the top of a 5 m wall, at the height of the roof.
  CHECK(anyProblemHas(r.model, "4 edge(s), 18.00 m in all"));
  CHECK((anyProblemHas(r.model, "from (0.00, 3.00, 0.00) to (0.00, 3.00, 5.00)") ||
         anyProblemHas(r.model, "from (4.00, 3.00, 5.00) to (4.00, 3.00, 0.00)") ||
         anyProblemHas(r.model, "from (0.00, 3.00, 5.00) to (0.00, 3.00, 0.00)") ||
         anyProblemHas(r.model, "from (4.00, 3.00, 0.00) to (4.00, 3.00, 5.00)")));
  // Every point under the open roof sees the sky straight above.
  CHECK(flaggedCount(r) == r.readings.size());
  const bool warned = std::any_of(r.warnings.begin(), r.warnings.end(), [](const std::string& w) {
    return w.find("sensor(s)") != std::string::npos &&
           w.find("left out of every statistic") != std::string::npos;
  });
  CHECK(warned);

  SolveRequest strict = overcastRequest();
  strict.strict = true;
  CHECK_THROWS_AS(solveScene(room(false), strict, quiet), InputError);
  try {
    solveScene(room(false), strict, quiet);
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("a gap to the outside") != std::string::npos);
  }
}

TEST_CASE("model check: a wall short of the ceiling is a gap along its top") {
  test::testContext();  // ends the test as skipped or failed where the back-end cannot run
  Progress quiet(true);
  const SolveResult r = solveScene(room(true, true), overcastRequest(), quiet);
  CHECK(anyProblemHas(r.model, "a gap to the outside"));
  CHECK((anyProblemHas(r.model, "from (0.00, 2.80, 5.00) to (4.00, 2.80, 5.00)") ||
         anyProblemHas(r.model, "from (4.00, 2.80, 5.00) to (0.00, 2.80, 5.00)") ||
         anyProblemHas(r.model, "from (0.00, 3.00, 5.00) to (4.00, 3.00, 5.00)") ||
         anyProblemHas(r.model, "from (4.00, 3.00, 5.00) to (0.00, 3.00, 5.00)")));
  // The points nearest the slot see its sky; none of them is counted as a clean reading.
  size_t near_slot = 0, flagged_near_slot = 0;
  for (size_t i = 0; i < r.sensors.size(); ++i) {
    if (r.sensors[i].position.z < 4) continue;
    ++near_slot;
    flagged_near_slot += r.readings[i].status == SensorStatus::SeesSkyThroughGap;
  }
  REQUIRE(near_slot > 0);
  CHECK(flagged_near_slot == near_slot);
}
