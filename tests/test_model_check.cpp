// The model check's orientation and units rules, on scenes built here (no GL): which closed
// shells are rooms and which are objects, what is turned round, what is left alone.
#include <doctest/doctest.h>

#include <algorithm>
#include <string>

#include "daylight/model_input.h"
#include "scene/model_check.h"
#include "scene_builder.h"

using namespace dayflux;

namespace {

glm::dvec3 frontOf(const Triangle& t) { return glm::cross(t.p[1] - t.p[0], t.p[2] - t.p[0]); }

// The front normal's y of the first triangle of the surfaces named `name` (all agree).
double upOf(const Scene& scene, const std::string& name, size_t nth = 0) {
  size_t seen = 0;
  for (const Surface& s : scene.surfaces) {
    if (s.name != name) continue;
    if (seen++ == nth) return glm::normalize(frontOf(s.triangles[0])).y;
  }
  FAIL("no surface " << name);
  return 0;
}

size_t problemsWith(const ModelReport& r, const std::string& text) {
  return size_t(std::count_if(r.problems.begin(), r.problems.end(), [&](const ModelProblem& p) {
    return p.message.find(text) != std::string::npos;
  }));
}

void turnRound(Scene& scene, size_t first, size_t last) {
  for (size_t i = first; i < last; ++i) {
    for (Triangle& t : scene.surfaces[i].triangles) std::swap(t.p[1], t.p[2]);
  }
}

// Whether the two scenes' triangles are the same, corner for corner.
bool sameTriangles(const Scene& a, const Scene& b) {
  if (a.surfaces.size() != b.surfaces.size()) return false;
  for (size_t i = 0; i < a.surfaces.size(); ++i) {
    if (a.surfaces[i].triangles.size() != b.surfaces[i].triangles.size()) return false;
    for (size_t t = 0; t < a.surfaces[i].triangles.size(); ++t) {
      for (int k = 0; k < 3; ++k) {
        if (a.surfaces[i].triangles[t].p[k] != b.surfaces[i].triangles[t].p[k]) return false;
      }
    }
  }
  return true;
}

// An outward-facing box (an object: a desk, a cabinet) named `name`.
void boxOutside(test::SceneBuilder& sb, const glm::dvec3& lo, const glm::dvec3& hi, int m,
                const std::string& name, Role role = Role::Interior) {
  const glm::dvec3 d = hi - lo, X(d.x, 0, 0), Y(0, d.y, 0), Z(0, 0, d.z);
  sb.rectangle(lo, X, Z, m, role, name);           // bottom, faces -y
  sb.rectangle(lo + Y, Z, X, m, role, name);       // top, faces +y
  sb.rectangle(lo, Z, Y, m, role, name);           // faces -x
  sb.rectangle(lo + X, Y, Z, m, role, name);       // faces +x
  sb.rectangle(lo, Y, X, m, role, name);           // faces -z
  sb.rectangle(lo + Z, X, Y, m, role, name);       // faces +z
}

}  // namespace

TEST_CASE("model check: a block of rooms all exported inside out is turned round, every one") {
  // Three by three 4 x 3 x 5 m rooms in plan, 0.2 m walls between them, each its own closed
  // shell: turned inside out, each shows its neighbours its fronts, the middle one on four sides.
  test::SceneBuilder sb;
  const int grey = sb.material(glm::dvec3(0.5));
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) sb.boxInside({4.2 * i, 0, 5.2 * j}, {4.2 * i + 4, 3, 5.2 * j + 5}, grey);
  }
  Scene scene = sb.build();
  turnRound(scene, 0, scene.surfaces.size());
  for (int i = 0; i < 9; ++i) REQUIRE(upOf(scene, "floor", size_t(i)) < 0);
  const ModelReport r = checkModel(scene);
  CHECK(r.rooms == 9);
  CHECK(problemsWith(r, "a closed room (floor, ceiling, wall x- and 3 more, 12 triangles") == 9);
  for (int i = 0; i < 9; ++i) {
    CHECK(upOf(scene, "floor", size_t(i)) == doctest::Approx(1).scale(0));
    CHECK(upOf(scene, "ceiling", size_t(i)) == doctest::Approx(-1).scale(0));
  }
  // Checked again, the fixed model is sound.
  CHECK(checkModel(scene).problems.empty());
}

TEST_CASE("model check: a desk in a room that is no closed shell keeps facing out") {
  // The room's window wall has a hole that its window fills with T-junctions, so the room is an
  // open group; the desk in it is a closed shell facing out, and must stay so (the office).
  test::SceneBuilder sb;
  const int grey = sb.material(glm::dvec3(0.5));
  const int glass = sb.glass(0.8);
  const glm::dvec3 X(4, 0, 0), Y(0, 3, 0), Z(0, 0, 5);
  sb.rectangle({0, 0, 0}, Z, X, grey, Role::Interior, "floor");
  sb.rectangle(Y, X, Z, grey, Role::Interior, "ceiling");
  sb.rectangle({0, 0, 0}, Y, Z, grey, Role::Interior, "west");
  sb.rectangle(X, Z, Y, grey, Role::Interior, "east");
  sb.rectangle({0, 0, 0}, X, Y, grey, Role::Interior, "north");
  sb.rectangleWithHole(Z, Y, X, 0.3, 0.9, 0.2, 0.8, grey);  // south, faces -z
  sb.rectangle(Z + glm::dvec3(0.8, 0.9, 0), glm::dvec3(0, 1.8, 0), glm::dvec3(2.4, 0, 0), glass,
               Role::Window, "window");
  boxOutside(sb, {1, 0.7, 2}, {2.6, 0.74, 2.8}, grey, "desk");
  Scene scene = sb.build();
  const Scene before = scene;
  const ModelReport r = checkModel(scene);
  for (const auto& p : r.problems) CHECK_MESSAGE(false, p.message);
  CHECK(upOf(scene, "desk", 1) == doctest::Approx(1).scale(0));  // its top still faces up
  CHECK(sameTriangles(scene, before));
}

TEST_CASE("model check: an object facing in, in a closed room, is turned out") {
  test::SceneBuilder sb;
  const int grey = sb.material(glm::dvec3(0.5));
  sb.boxInside({0, 0, 0}, {4, 3, 5}, grey);
  sb.boxInside({1, 0.02, 1}, {2, 1, 2}, grey);  // a cabinet modelled as a room
  Scene scene = sb.build();
  const ModelReport r = checkModel(scene);
  CHECK(r.rooms == 1);
  CHECK(problemsWith(r, "an object inside a room (floor, ceiling, wall x- and 3 more, 12 triangles, "
                        "around (1.50, 0.51, 1.50)) had its faces' fronts turned inwards") == 1);
  CHECK(upOf(scene, "ceiling", 1) == doctest::Approx(1).scale(0));  // the cabinet's top faces up
  CHECK(upOf(scene, "ceiling", 0) == doctest::Approx(-1).scale(0));  // the room's still down
}

TEST_CASE("model check: a closed exterior block facing in is turned out") {
  test::SceneBuilder sb;
  const int grey = sb.material(glm::dvec3(0.5));
  sb.boxInside({0, 0, 0}, {4, 3, 5}, grey);
  sb.boxInside({10, 0, 0}, {20, 12, 10}, grey, Role::Exterior);  // a neighbour, inside out
  Scene scene = sb.build();
  const ModelReport r = checkModel(scene);
  CHECK(problemsWith(r, "a closed exterior shape (floor, ceiling, wall x- and 3 more, around "
                        "(15.00, 6.00, 5.00)) had its faces' fronts turned inwards; turned round") == 1);
  CHECK(upOf(scene, "ceiling", 1) == doctest::Approx(1).scale(0));
}

TEST_CASE("model check: without fixing, the same problems are reported and nothing moves") {
  test::SceneBuilder sb;
  const int grey = sb.material(glm::dvec3(0.5));
  sb.boxInside({0, 0, 0}, {4, 3, 5}, grey);
  Scene scene = sb.build();
  turnRound(scene, 0, scene.surfaces.size());
  turnRound(scene, 0, 1);  // the floor agrees with the room's right way, the rest does not
  const Scene before = scene;
  ModelCheckOptions keep;
  keep.fix_orientation = false;
  const ModelReport r = checkModel(scene, keep);
  CHECK(problemsWith(r, "2 triangle(s) of floor faced the other way from their neighbours") == 1);
  CHECK(problemsWith(r, "a closed room") == 1);
  CHECK(sameTriangles(scene, before));
}

TEST_CASE("model check: a model in millimetres is warned about, and --units mm makes it metres") {
  test::SceneBuilder sb;
  const int grey = sb.material(glm::dvec3(0.5));
  sb.boxInside({0, 0, 0}, {4000, 3000, 5000}, grey);
  Scene mm = sb.build();
  CHECK(problemsWith(checkModel(mm), "the model is 5000 units across: implausible for metres; if "
                                     "it is in other units give --units mm|cm|m|in|ft") == 1);
  toSceneFrame(mm, 0.001, 'y');
  const ModelReport r = checkModel(mm);
  CHECK(r.problems.empty());
  CHECK(r.bounds_high.x == doctest::Approx(4).scale(0));
  CHECK(r.bounds_high.y == doctest::Approx(3).scale(0));
  CHECK(r.bounds_high.z == doctest::Approx(5).scale(0));
}

TEST_CASE("model check: --up z reads a Z-up model's (x, y, z) as (x, z, -y)") {
  test::SceneBuilder sb;
  const int grey = sb.material(glm::dvec3(0.5));
  // A floor written Z-up: the plane z = 0, facing +Z, spanning x 0..4 and y 0..5.
  sb.rectangle({0, 0, 0}, {4, 0, 0}, {0, 5, 0}, grey, Role::Interior, "floor");
  Scene scene = sb.build();
  toSceneFrame(scene, 1, 'z');
  const Triangle& t = scene.surfaces[0].triangles[0];
  CHECK(glm::normalize(frontOf(t)).y == doctest::Approx(1).scale(0));
  for (const auto& p : t.p) {
    CHECK(p.y == 0);
    CHECK(p.z <= 0);  // the model's +Y (north) is dayflux's -Z
    CHECK(!std::signbit(p.y));
  }
}
