// The virtual photometer against Lambert's contour integral: illuminance from a luminous
// rectangle at points under its centre, an edge and a corner, and on a sensor turned 90 degrees.
#include <doctest/doctest.h>

#include "analytic.h"
#include "gl_fixture.h"
#include "radiosity/sensors.h"
#include "radiosity/solver.h"
#include "scene_builder.h"
#include "validation_log.h"

using namespace dayflux;

namespace {
const test::ValidationCase kLambert{
    "Form factors", "sensor under a luminous rectangle",
    "the illuminance a sensor measures from a Lambertian luminous 1.3 x 0.9 m panel, facing up and turned 90 degrees, near its centre, an edge and a corner",
    "Lambert's contour integral for a differential area to a polygon, E = pi L F"};
}  // namespace

namespace {
constexpr double kLuminance = 1000;  // cd/m2

struct Panel {
  Scene scene;
  Mesh mesh;
  std::unique_ptr<ItemScene> items;
  std::vector<glm::dvec3> polygon;
  std::vector<glm::dvec3> exitance;
  Panel() {
    // A 1.3 x 0.9 m panel 1.7 m up, facing down; sizes that do not line up with hemicube cells.
    test::SceneBuilder sb;
    const int lum = sb.material(glm::dvec3(0), glm::dvec3(kLuminance));
    const glm::dvec3 o(-0.4, 1.7, -0.3), u(1.3, 0, 0), v(0, 0, 0.9);
    sb.rectangle(o, u, v, lum);  // u x v = -y: faces down
    polygon = {o, o + u, o + u + v, o + v};
    scene = sb.build();
    MeshOptions mo;
    mo.element_size = 0.1;
    mesh = buildMesh(scene, mo);
    items = std::make_unique<ItemScene>(test::testContext(), scene, mesh);
    for (const auto& e : mesh.elements) exitance.push_back(e.exitance_emitted);
  }
  // `exact_view` off: the hemicube's cells and the hybrid step's rays alone.
  double measure(const glm::dvec3& p, const glm::dvec3& n, bool exact_view) {
    SensorMeter meter(*items, 512, HybridOptions{}, exact_view);
    return meter.measure({p, n}, exitance, nullptr).illuminance;
  }
  double expected(const glm::dvec3& p, const glm::dvec3& n) const {
    return kPiValue * kLuminance * test::pointToPolygon(p, n, polygon);
  }
};
}  // namespace

TEST_CASE("sensor: illuminance under a luminous rectangle matches Lambert's contour formula") {
  Panel panel;
  const glm::dvec3 up(0, 1, 0);
  struct Point {
    const char* where;
    glm::dvec3 p;
  };
  // Near, not on, the panel's centre, an edge and a corner: a point exactly under an edge or a
  // corner puts it on a cell boundary of the hemicube, where its quantisation is at its
  // most regular, not its most typical.
  for (const Point& pt : {Point{"near the centre", {0.2573, 0.0, 0.1459}},
                          Point{"near an edge midpoint", {0.25, 0.3, -0.3041}},
                          Point{"near a corner", {-0.4073, 0.6, -0.2959}},
                          Point{"off to the side", {1.6, 0.2, 1.1}}}) {
    CAPTURE(pt.where);
    for (bool exact : {true, false}) {
      CAPTURE(exact);
      const double e = panel.measure(pt.p, up, exact), expected = panel.expected(pt.p, up);
      CHECK_VALIDATION(kLambert, std::string(exact ? "" : "hemicube only, ") + pt.where, e, expected, 0.01);
    }
  }
}

TEST_CASE("sensor: a sensor turned 90 degrees sees the rectangle edge-on from the side") {
  Panel panel;
  // Facing +x, below and to the -x side of the panel: the whole panel is in front of it.
  const glm::dvec3 p(-1.2, 0.8, 0.1), n(1, 0, 0);
  // Facing -z from beyond the panel's far edge.
  const glm::dvec3 q(0.3, 0.9, 1.5), m(0, 0, -1);
  for (bool exact : {true, false}) {
    CAPTURE(exact);
    const std::string mode = exact ? "" : "hemicube only, ";
    CHECK_VALIDATION(kLambert, mode + "facing +x", panel.measure(p, n, exact), panel.expected(p, n), 0.01);
    CHECK_VALIDATION(kLambert, mode + "facing -z", panel.measure(q, m, exact), panel.expected(q, m), 0.01);
  }
}

TEST_CASE("sensor: a sensor facing away from the light receives nothing") {
  Panel panel;
  CHECK(panel.measure({0.2, 0.5, 0.1}, {0, -1, 0}, true) == 0.0);
  CHECK(panel.measure({0.2, 0.5, 0.1}, {0, -1, 0}, false) == 0.0);
}
