// The solver's energy balance in a closed box (E = phi / (A (1 - rho)); docs/validation.md,
// Interreflection) and the hybrid step's removal of mottling on a finely meshed floor.
#include <doctest/doctest.h>

#include <cmath>

#include "analytic.h"
#include "gl_fixture.h"
#include "radiosity/solver.h"
#include "scene_builder.h"
#include "validation_log.h"

using namespace dayflux;

namespace {
const test::ValidationCase kBox{
    "Interreflection", "closed box with a luminous ceiling",
    "the mean irradiance over the faces of a 4 x 3 x 5 m box whose ceiling emits, reflectances 0.2, 0.5 and 0.8",
    "the integrating-box balance E = phi / (A (1 - rho))"};
}  // namespace

TEST_CASE("solver: closed box with a luminous ceiling: mean irradiance phi/(A(1 - rho)), and nothing escapes") {
  for (double rho : {0.2, 0.5, 0.8}) {
    CAPTURE(rho);
    test::SceneBuilder sb;
    const int wall = sb.material(glm::dvec3(rho));
    const int ceiling = sb.material(glm::dvec3(rho), glm::dvec3(100.0));
    // 4 x 3 x 5 m box, all faces facing in; the ceiling is luminous.
    const glm::dvec3 lo(0, 0, 0), hi(4, 3, 5);
    sb.boxInside(lo, hi, wall);
    sb.scene().surfaces[1].material = ceiling;
    const Scene scene = sb.build();
    MeshOptions mo;
    mo.element_size = 0.25;
    const Mesh mesh = buildMesh(scene, mo);
    ItemScene items(test::testContext(), scene, mesh);
    SolverOptions so;
    so.tolerance = 1e-4;
    RadiositySolver solver(items, kAllRoles, DrawSet{}, so);
    solver.addEmission();
    const SolverStats stats = solver.solve();
    REQUIRE(stats.converged);
    const double area = 2 * (4 * 3 + 3 * 5 + 4 * 5);
    const double emitted = kPiValue * 100.0 * 4 * 5;
    // The flux put in is the ceiling's, pi L A, computed here.
    CHECK(stats.injected == doctest::Approx(emitted).epsilon(1e-9).scale(0));
    // In a closed box every lumen shot lands on a face: nothing reaches a back face, a crack or
    // empty cells.
    CHECK(stats.escaped < 1e-3 * emitted);
    // What the faces absorb, summed here from their irradiance and reflectance, is what was put
    // in, less what is still unshot.
    double incident = 0, absorbed = 0;
    for (uint32_t j = 0; j < mesh.elements.size(); ++j) {
      incident += photopic(solver.incident()[j]);
      absorbed += (1 - rho) * photopic(solver.incident()[j]);
    }
    CHECK(absorbed + stats.unshot == doctest::Approx(emitted).epsilon(0.001).scale(0));
    // The integrating-box result: the mean irradiance over the faces.
    CHECK_VALIDATION(kBox, "rho " + std::to_string(rho).substr(0, 3), incident / area,
                     emitted / (area * (1 - rho)), 0.01);
  }
}

namespace {
// A luminous 1 x 1 m panel 1.5 m above a finely meshed 2 x 2 m black floor. Returns the floor
// elements' illuminance relative to the analytic value at their centres.
std::vector<double> floorRatios(bool hybrid) {
  test::SceneBuilder sb;
  const int lum = sb.material(glm::dvec3(0), glm::dvec3(1000));
  const int black = sb.material(glm::dvec3(0));
  const glm::dvec3 o(-0.5, 1.5, -0.5), u(1, 0, 0), v(0, 0, 1);
  sb.rectangle(o, u, v, lum);
  sb.rectangle({-1, 0, -1}, {0, 0, 2}, {2, 0, 0}, black);
  Scene scene = sb.build();
  MeshOptions mo;
  mo.element_size = 0.02;  // floor elements about a hemicube cell or less seen from the panel
  mo.patch_size = 0.05;    // the panel shoots as 400 point sources
  const Mesh mesh = buildMesh(scene, mo);
  ItemScene items(test::testContext(), scene, mesh);
  SolverOptions so;
  so.hybrid.enabled = hybrid;
  so.tolerance = 1e-6;
  RadiositySolver solver(items, kAllRoles, DrawSet{}, so);
  solver.addEmission();
  solver.solve();
  const std::vector<glm::dvec3> panel{o, o + u, o + u + v, o + v};
  std::vector<double> ratios;
  for (uint32_t j = 0; j < mesh.elements.size(); ++j) {
    const Element& e = mesh.elements[j];
    if (e.surface != 1) continue;
    const double expected = kPiValue * 1000 * test::pointToPolygon(e.centroid, e.normal, panel);
    ratios.push_back(photopic(solver.irradiance(j)) / expected);
  }
  return ratios;
}

double noise(const std::vector<double>& r) {
  double mean = 0, var = 0;
  for (double x : r) mean += x;
  mean /= double(r.size());
  for (double x : r) var += (x - mean) * (x - mean);
  return std::sqrt(var / double(r.size())) / mean;
}
}  // namespace

TEST_CASE("solver: the hybrid step removes mottling on a floor meshed finer than the hemicube") {
  const auto with = floorRatios(true);
  REQUIRE(with.size() > 5000);
  double mean = 0, worst = 0;
  for (double x : with) mean += x;
  mean /= double(with.size());
  for (double x : with) worst = std::max(worst, std::abs(x - 1));
  CHECK(noise(with) < 0.01);
  CHECK(mean == doctest::Approx(1.0).epsilon(0.01).scale(0));
  CHECK(worst < 0.03);
  // The same floor counting cells only: whole cells per element make it blotchy, and the same
  // criterion fails by a wide margin.
  const auto without = floorRatios(false);
  CHECK(noise(without) > 0.03);
}
