// The fisheye that glare is judged from: its vertical illuminance against Lambert's formula (so
// the cube faces are resampled where they belong, the right way up), the sun's disc where the
// glazing lets it be seen, and DGP's verdict on a view into the sun with the shade open and closed.
#include <doctest/doctest.h>

#include <cmath>

#include "analytic.h"
#include "daylight/pipeline.h"
#include "gl_fixture.h"
#include "glare/glare.h"
#include "io/glare_outputs.h"
#include "render/fisheye.h"
#include "scene_builder.h"
#include "sunny_room.h"
#include "validation_log.h"

using namespace dayflux;

namespace {

const test::ValidationCase kFisheye{
    "Glare", "fisheye of a luminous ceiling",
    "the vertical illuminance of the 180-degree fisheye (five cube faces resampled) at a point of a box whose ceiling glows, the view turned four ways",
    "pi L F, F by Lambert's contour integral over the part of the ceiling in front of the view"};

// A 4 x 3 x 5 m box (y up); the ceiling's vertices carry luminance `ceiling`, the rest `rest`.
struct LitBox {
  Scene scene;
  Mesh mesh;
  std::vector<glm::dvec3> vertex_luminance;
};

LitBox litBox(double ceiling, double rest) {
  test::SceneBuilder sb;
  sb.boxInside({0, 0, 0}, {4, 3, 5}, sb.material(glm::dvec3(0.5)));
  LitBox b{sb.build(), {}, {}};
  MeshOptions mo;
  mo.element_size = 0.25;
  b.mesh = buildMesh(b.scene, mo);
  std::vector<glm::dvec3> per_element(b.mesh.elements.size());
  for (size_t j = 0; j < per_element.size(); ++j) {
    per_element[j] = glm::dvec3(b.mesh.elements[j].surface == 1 ? ceiling : rest);
  }
  b.vertex_luminance = interpolateToVertices(b.mesh, per_element);
  return b;
}

glare::FisheyeImage fisheyeOf(const LitBox& b, const glm::dvec3& eye, const glm::dvec3& dir, const glm::dvec3& up) {
  SceneRenderer renderer(test::testContext(), b.scene, b.mesh, FresnelModel::Exact);
  ViewCamera v;
  v.position = eye;
  v.direction = dir;
  v.up = up;
  return renderFisheye(renderer, b.vertex_luminance, {}, 0, 0, v, 400, std::nullopt);
}

}  // namespace

TEST_CASE("fisheye: a uniform room gives pi L; a luminous ceiling gives pi L F, whichever way the view turns") {
  const LitBox uniform = litBox(100, 100);
  CHECK(glare::verticalIlluminance(fisheyeOf(uniform, {2, 1.2, 2.5}, {0, 0, 1}, {0, 1, 0})) ==
        doctest::Approx(kPiValue * 100).epsilon(0.005));
  const LitBox ceiling = litBox(1000, 0);
  const std::vector<glm::dvec3> quad{{0, 3, 0}, {4, 3, 0}, {4, 3, 5}, {0, 3, 5}};
  const glm::dvec3 eye(1.2, 1.2, 2.0);
  // Looking up, the whole ceiling; looking at the walls, the half of it ahead.
  struct Look {
    glm::dvec3 dir, up;
    std::vector<glm::dvec3> seen;
  };
  const Look looks[] = {
      {{0, 1, 0}, {0, 0, -1}, quad},
      {{1, 0, 0}, {0, 1, 0}, {{1.2, 3, 0}, {4, 3, 0}, {4, 3, 5}, {1.2, 3, 5}}},
      {{0, 0, -1}, {0, 1, 0}, {{0, 3, 0}, {4, 3, 0}, {4, 3, 2}, {0, 3, 2}}},
      {{0, 0, -1}, {1, 0, 0}, {{0, 3, 0}, {4, 3, 0}, {4, 3, 2}, {0, 3, 2}}},  // the view's up turned
  };
  for (const Look& l : looks) {
    CAPTURE(l.dir.x);
    CAPTURE(l.dir.z);
    const double f = test::pointToPolygon(eye, l.dir, l.seen);
    const glare::FisheyeImage image = fisheyeOf(ceiling, eye, l.dir, l.up);
    CHECK_VALIDATION(kFisheye, "view (" + std::to_string(int(l.dir.x)) + ", " + std::to_string(int(l.dir.y)) + ", " +
                                   std::to_string(int(l.dir.z)) + ") up (" + std::to_string(int(l.up.x)) + ", " +
                                   std::to_string(int(l.up.y)) + ", " + std::to_string(int(l.up.z)) + ")",
                     glare::verticalIlluminance(image), kPiValue * 1000 * f, 0.01);
  }
  // The ceiling is above a level view: the source glare finds there lies in the upper half.
  const auto sources = glare::findGlareSources(fisheyeOf(litBox(5000, 0), eye, {1, 0, 0}, {0, 1, 0}));
  REQUIRE(sources.size() == 1);
  CHECK(sources[0].direction.y > 0.3);
}

namespace {

// The sunny room (sunny_room.h) solved, its blind open or closed.
SolveResult sunnyRoom(bool closed) {
  Progress quiet(true);
  return solveScene(test::sunnyRoom(), test::sunnySolve(closed), quiet);
}

}  // namespace

TEST_CASE("glare: a view with the sun in the glazing is intolerable; with the blind drawn it is not") {
  ViewCamera v;
  v.name = "into the sun";
  v.position = {1.5, 0.6, 2.5};  // 1.5 m from the window: the sun, 30 degrees up, is seen through it
  v.direction = glm::normalize(glm::dvec3(0, 0.3, 1));
  GlareSettings settings;
  for (bool closed : {false, true}) {
    CAPTURE(closed);
    const SolveResult r = sunnyRoom(closed);
    SolveRequest q;
    const auto views = evaluateViewGlare(q, r, {v}, settings);
    REQUIRE(views.size() == 1);
    const glare::GlareResult& g = views[0].result;
    CAPTURE(g.dgp);
    CHECK(views[0].sun_in_view == !closed);
    if (!closed) {
      CHECK(g.cls == glare::GlareClass::Intolerable);
      // The sun's disc is one of the sources, split off as a peak, and carries the beam the pane
      // lets through: E_dn T(theta), theta 30 degrees off the window's normal.
      const glare::GlareSource* sun = nullptr;
      for (const auto& s : g.sources) {
        if (s.luminance > 1e8) sun = &s;
      }
      REQUIRE(sun != nullptr);
      Glazing pane;
      pane.normal_transmittance = 0.8;
      pane.ior = 1.5;  // sb.glass(0.8)
      const double beam = r.daylight.sun.direct_normal * GlazingTransmittance(pane)(std::cos(30 * sky::kDeg));
      CHECK(sun->luminance * sun->solid_angle == doctest::Approx(beam).epsilon(0.01));
    } else {
      CHECK(g.cls != glare::GlareClass::Intolerable);
      CHECK(g.dgp < 0.35);
    }
  }
}
