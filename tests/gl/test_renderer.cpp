// Renderings: the luminance a camera sees in a luminous-ceiling box at known pixels.
#include <doctest/doctest.h>

#include <cmath>

#include "analytic.h"
#include "gl_fixture.h"
#include "radiosity/solver.h"
#include "render/scene_renderer.h"
#include "scene_builder.h"

using namespace dayflux;

TEST_CASE("render: a luminous-ceiling box has the expected luminance at known pixels") {
  // 4 x 3 x 4 m box: a black room with a luminous ceiling of 200 cd/m2 and a grey floor
  // (rho 0.5). The floor's luminance is rho E / pi with E the analytic illuminance from the
  // ceiling (Lambert's contour integral): nothing else is lit.
  test::SceneBuilder sb;
  const int black = sb.material(glm::dvec3(0));
  const int floor = sb.material(glm::dvec3(0.5));
  const int ceiling = sb.material(glm::dvec3(0), glm::dvec3(200));
  sb.boxInside({0, 0, 0}, {4, 3, 4}, black);
  sb.scene().surfaces[0].material = floor;
  sb.scene().surfaces[1].material = ceiling;
  const Scene scene = sb.build();
  MeshOptions mo;
  mo.element_size = 0.1;
  mo.patch_size = 0.25;
  const Mesh mesh = buildMesh(scene, mo);
  ItemScene items(test::testContext(), scene, mesh);
  SolverOptions so;
  so.tolerance = 1e-4;
  RadiositySolver solver(items, kAllRoles, DrawSet{}, so);
  solver.addEmission();
  solver.solve();
  std::vector<glm::dvec3> luminance;
  for (uint32_t j = 0; j < mesh.elements.size(); ++j) luminance.push_back(solver.exitance(j) / kPiValue);

  SceneRenderer renderer(test::testContext(), scene, mesh, FresnelModel::Exact);
  renderer.setVertexValues(interpolateToVertices(mesh, luminance));
  ViewCamera cam;
  cam.position = {2, 1.5, 2};
  cam.up = {0, 0, -1};
  cam.width = cam.height = 201;
  cam.yfov_degrees = 90;
  // Looking straight up: every pixel shows the ceiling, at 200 cd/m2.
  cam.direction = {0, 1, 0};
  FloatImage up = renderer.render(cam, SceneRenderer::Transitions::Glass);
  for (int p : {0, 50, 100, 150, 200}) {
    CHECK(up.at(p, 100, 1) == doctest::Approx(200).epsilon(0.02).scale(0));
    CHECK(up.at(100, p, 1) == doctest::Approx(200).epsilon(0.02).scale(0));
  }
  // Looking straight down at the floor from 1.5 m with a 90 degree view: pixel column c sees
  // x = 2 + 1.5 * ndc(c) (the right-hand vector is +x for a camera looking down with -z up).
  cam.direction = {0, -1, 0};
  cam.up = {0, 0, -1};
  FloatImage down = renderer.render(cam, SceneRenderer::Transitions::Glass);
  const std::vector<glm::dvec3> ceiling_polygon{{0, 3, 0}, {4, 3, 0}, {4, 3, 4}, {0, 3, 4}};
  for (int column : {100, 150, 20}) {
    CAPTURE(column);
    const double ndc = (column + 0.5) / 201 * 2 - 1;
    const glm::dvec3 point(2 + 1.5 * ndc, 0, 2);
    const double e = kPiValue * 200 * test::pointToPolygon(point, {0, 1, 0}, ceiling_polygon);
    CHECK(down.at(column, 100, 1) == doctest::Approx(0.5 * e / kPiValue).epsilon(0.02).scale(0));
  }
}
