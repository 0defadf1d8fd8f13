// The exterior: sun, sky and virtual ground on exterior surfaces by parallel projections, and
// light reflected by an exterior surface through an opening into a room.
#include <doctest/doctest.h>

#include <cmath>

#include "analytic.h"
#include "daylight/exterior_direct.h"
#include "daylight/pipeline.h"
#include "gl_fixture.h"
#include "scene_builder.h"
#include "street_scene.h"

using namespace dayflux;

namespace {

sky::DaylightSpec uniformWithSun(double ground) {
  sky::DaylightSpec d;
  d.sky = "uniform";
  d.sky_given = true;
  d.diffuse_horizontal_lux = 10000;
  d.direct_normal_lux = 30000;
  d.sun_altitude = 35;
  d.sun_azimuth = 180;
  d.ground_reflectance = ground;
  return d;
}

// Irradiance of every element of `surface` after the exterior direct stage.
std::vector<double> exteriorDirect(const Scene& scene, const sky::DaylightSpec& spec, uint32_t surface) {
  MeshOptions mo;
  mo.exterior_element_size = 0.5;
  const Mesh mesh = buildMesh(scene, mo);
  ItemScene items(test::testContext(), scene, mesh);
  const auto daylight = sky::makeDaylight(spec);
  RadiositySolver exterior(items, roleBit(Role::Exterior), DrawSet{}, SolverOptions{});
  // Two workers: the projections are drawn on two contexts, as a solve on two cores does.
  ItemWorkers workers(items, test::testContext(), scene, 2);
  shineOnExterior(workers, daylight, Orientation(0), exterior, ProjectionOptions{}, nullptr);
  std::vector<double> lux;
  for (uint32_t j = 0; j < mesh.elements.size(); ++j) {
    if (mesh.elements[j].surface == surface) lux.push_back(photopic(exterior.irradiance(j)));
  }
  return lux;
}

}  // namespace

TEST_CASE("exterior: an open horizontal plane receives the sky's horizontal illuminance and the sun") {
  test::SceneBuilder sb;
  sb.rectangle({-5, 0, -5}, {0, 0, 10}, {10, 0, 0}, sb.material(glm::dvec3(0.3)), Role::Exterior);
  const auto lux = exteriorDirect(sb.build(), uniformWithSun(0.2), 0);
  const double expected = 10000 + 30000 * std::sin(35 * kPiValue / 180);  // no ground light on it
  for (double e : lux) CHECK(e == doctest::Approx(expected).epsilon(0.002).scale(0));
}

TEST_CASE("exterior: an open south wall receives half the sky, half the ground and the sun") {
  test::SceneBuilder sb;
  // A wall facing +z (south), standing alone: u = x, v = y.
  sb.rectangle({-5, 0, 0}, {10, 0, 0}, {0, 10, 0}, sb.material(glm::dvec3(0.3)), Role::Exterior);
  const auto lux = exteriorDirect(sb.build(), uniformWithSun(0.2), 0);
  const double a = 35 * kPiValue / 180;
  const double global = 10000 + 30000 * std::sin(a);
  const double expected = 10000 / 2 + 0.2 * global / 2 + 30000 * std::cos(a);
  double mean = 0;
  for (double e : lux) mean += e / double(lux.size());
  for (double e : lux) CHECK(e == doctest::Approx(expected).epsilon(0.01).scale(0));
  CHECK(mean == doctest::Approx(expected).epsilon(0.005).scale(0));
}

TEST_CASE("exterior: the ground's reflection reaches a sensor through a floor hatch") {
  // A black room high on stilts over a large exterior ground of reflectance 0.5; a hatch in its
  // floor looks down at the ground, lit by a uniform sky (no sun). The ground's luminance is
  // rho E_h / pi, so a sensor looking down through the hatch sees rho E_h F.
  test::SceneBuilder sb;
  const int black = sb.material(glm::dvec3(0));
  const double y = 40;
  sb.rectangle({-100, 0, -100}, {0, 0, 200}, {200, 0, 0}, sb.material(glm::dvec3(0.5)),
               Role::Exterior, "ground");
  sb.rectangleWithHole({0, y, 0}, {0, 0, 4}, {4, 0, 0}, 0.375, 0.625, 0.375, 0.625, black);
  sb.rectangle({0, y + 3, 0}, {4, 0, 0}, {0, 0, 4}, black);
  sb.rectangle({0, y, 0}, {0, 3, 0}, {0, 0, 4}, black);
  sb.rectangle({4, y, 0}, {0, 0, 4}, {0, 3, 0}, black);
  sb.rectangle({0, y, 0}, {4, 0, 0}, {0, 3, 0}, black);
  sb.rectangle({0, y, 4}, {0, 3, 0}, {4, 0, 0}, black);
  const glm::dvec3 o(1.5, y, 1.5), u(0, 0, 1), v(1, 0, 0);
  sb.rectangle(o, u, v, black, Role::Opening, "floor hatch");
  SolveRequest req;
  req.scene_path = "<test>";
  req.daylight.sky = "uniform";
  req.daylight.sky_given = true;
  req.daylight.diffuse_horizontal_lux = 10000;
  req.daylight.ground_reflectance = 0.2;  // hidden below the explicit ground
  req.mesh.element_size = 0.25;
  req.mesh.exterior_element_size = 2;
  req.backend = test::testBackend();
  const glm::dvec3 p(2.1, y + 1.3, 1.9), down(0, -1, 0);
  Progress quiet(true);
  const SolveResult r = solveScene(sb.build(), req, quiet, {{p, down}});
  const double expected = 0.5 * 10000 * test::pointToPolygon(p, down, {o, o + u, o + u + v, o + v});
  CHECK(r.readings[0].illuminance == doctest::Approx(expected).epsilon(0.02).scale(0));
}

TEST_CASE("exterior: meshing the unseen skin one element per patch reads as the uniform mesh, sensor by sensor") {
  // The skin, the roof and the back of the building across send light inside only by way of
  // the ground and the overhang: per patch is enough. Against the same solve with every exterior
  // surface at the chosen size (the path it replaces), every sensor within 1 %.
  const test::Street s = test::street();
  SolveRequest r;
  r.scene_path = "<street>";
  r.backend = test::testBackend();
  r.solver.hemicube = 128;
  // Converged, so that what differs is the mesh and not where each solve stopped shooting.
  r.solver.tolerance = 1e-4;
  r.daylight.sky = "cie-clear";
  r.daylight.sky_given = true;
  r.daylight.sun_altitude = 40;
  r.daylight.sun_azimuth = 200;
  std::vector<Sensor> sensors;
  for (double x : {0.6, 2.0, 3.4}) {
    for (double z : {0.6, 2.5, 4.4}) sensors.push_back({{x, 0.8, z}, {0, 1, 0}});
  }
  // Outdoors, facing the south skin (under the overhang's shadow) and the east skin: what they
  // see is meshed at the exterior size, so they read as the uniform mesh too.
  sensors.push_back({{2, 1.5, 8}, {0, 0, -1}});
  sensors.push_back({{6, 1.5, 2.5}, {-1, 0, 0}});
  Progress quiet(true);
  const SolveResult coarse = solveScene(s.scene, r, quiet, sensors);
  REQUIRE(coarse.mesh.exterior_surfaces_unseen > 0);
  r.mesh.exterior_element_size = coarse.mesh.exterior_element_size;
  const SolveResult uniform = solveScene(s.scene, r, quiet, sensors);
  REQUIRE(uniform.mesh.exterior_surfaces_unseen == 0);
  MESSAGE("exterior elements " << coarse.mesh.count(Role::Exterior) << " against " << uniform.mesh.count(Role::Exterior));
  CHECK(uniform.mesh.count(Role::Exterior) > coarse.mesh.count(Role::Exterior) + 30);
  REQUIRE(coarse.readings.size() == sensors.size());
  double worst = 0;
  for (size_t i = 0; i < sensors.size(); ++i) {
    CAPTURE(i);
    const double a = coarse.readings[i].illuminance, b = uniform.readings[i].illuminance;
    CHECK(b > 50);
    worst = std::max(worst, std::abs(a - b) / b);
  }
  MESSAGE("worst sensor difference " << 100 * worst << " %");
  CHECK(worst <= 0.01);
}
