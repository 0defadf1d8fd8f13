// Teaching mode's hemicube, drawn on an offscreen context (tests/gl/gl_fixture.h): for chosen
// elements of the office its cells, summed per receiving element, make the element's form-factor
// row in the solver (RadiositySolver::formFactorsFrom) within 0.1 %: in total with the hybrid
// step, element by element without it. And the unfolded cross shows every cell once.
#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <set>

#include "gl/gl_fixture.h"
#include "scene/gltf_loader.h"
#include "scene/mesh.h"
#include "scene/transition_check.h"
#include "viewer/scene_view.h"
#include "viewer/teach/hemicube_probe.h"
#include "viewer/teach/teaching_mode.h"
#include "viewer/teach/teaching_solve.h"

using namespace dayflux;
using namespace dayflux::viewer;

namespace {

struct Office {
  Scene scene;
  Mesh mesh;
  std::unique_ptr<ItemScene> items;
  Office() {
    scene = loadGltf(std::string(DAYFLUX_EXAMPLES) + "/office.gltf");
    orientTransitions(scene);
    mesh = buildMesh(scene);
    items = std::make_unique<ItemScene>(test::testContext(), scene, mesh);
  }
  // The element of `role` whose centre is nearest p.
  uint32_t nearest(const glm::dvec3& p, Role role) const {
    uint32_t best = 0;
    double d = 1e300;
    for (uint32_t j = 0; j < mesh.elements.size(); ++j) {
      if (mesh.elements[j].role != role) continue;
      const double dj = glm::length(mesh.elements[j].centroid - p);
      if (dj < d) {
        d = dj;
        best = j;
      }
    }
    return best;
  }
};

Office& office() {
  static Office o;
  return o;
}

std::vector<uint32_t> chosenElements(const Office& o) {
  return {o.nearest({6, 0, 7.5}, Role::Interior),    // floor by the south windows
          o.nearest({6, 3, 4}, Role::Interior),      // ceiling, middle
          o.nearest({6, 1.5, 0}, Role::Interior),    // back wall
          o.nearest({2, 0.75, 2.6}, Role::Interior), // a desk top
          o.nearest({0, 1.5, 7.5}, Role::Interior),  // west wall by the windows
          o.nearest({1.8, 1.65, 8.3}, Role::Window)};  // a south window: it shoots inside
}

}  // namespace

TEST_CASE("teaching: the hemicube summed is the element's form-factor row in the solver") {
  Office& o = office();
  RadiositySolver solver(*o.items, TeachingSolve::interiorReceivers(), TeachingSolve::interiorDraw(), SolverOptions{});
  for (uint32_t j : chosenElements(o)) {
    CAPTURE(j);
    const Element& e = o.mesh.elements[j];
    const HemicubeProbe p = probeHemicube(*o.items, solver, TeachingSolve::interiorDraw(),
                                          TeachingSolve::interiorReceivers(), e.centroid, e.normal);
    REQUIRE(p.ids.size() == solver.layout().cellCount());
    CHECK(p.row_total > 0.5);
    CHECK(p.cells_total == doctest::Approx(p.row_total).epsilon(0.001).scale(0));
    // Every cell is accounted for: the delta form factors of the whole hemicube sum to 1.
    CHECK(p.cells_total + p.transitions + p.occluders + p.empty == doctest::Approx(1.0).epsilon(1e-6).scale(0));
  }
}

TEST_CASE("teaching: without the hybrid step every element's share is its cells' sum") {
  Office& o = office();
  SolverOptions options;
  options.hybrid.enabled = false;
  RadiositySolver solver(*o.items, TeachingSolve::interiorReceivers(), TeachingSolve::interiorDraw(), options);
  for (uint32_t j : chosenElements(o)) {
    CAPTURE(j);
    const Element& e = o.mesh.elements[j];
    const HemicubeProbe p = probeHemicube(*o.items, solver, TeachingSolve::interiorDraw(),
                                          TeachingSolve::interiorReceivers(), e.centroid, e.normal);
    std::map<uint32_t, double> row;
    for (const auto& s : p.row) row[s.element] += s.value.x;
    REQUIRE(row.size() == p.cells.size());
    size_t wrong = 0;
    for (const auto& [k, f] : p.cells) {
      const auto it = row.find(k);
      if (it == row.end() || std::abs(it->second - f) > 1e-3 * f + 1e-12) ++wrong;
    }
    CHECK(wrong == 0);
    CHECK(p.cells_total == doctest::Approx(p.row_total).epsilon(0.001).scale(0));
  }
}

TEST_CASE("teaching: the unfolded cross shows every hemicube cell exactly once") {
  const HemicubeLayout layout(64);
  const int size = 2 * layout.resolution();  // one pixel per cell
  std::vector<int> seen(layout.cellCount(), 0);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const int c = crossCell(layout, (x + 0.5) / size * 4 - 2, 2 - (y + 0.5) / size * 4);
      if (c >= 0) ++seen[size_t(c)];
    }
  }
  size_t once = 0;
  for (int s : seen) once += s == 1;
  CHECK(once == layout.cellCount());
  // The middle of the cross looks along the normal; its edges lie on the horizon.
  CHECK(layout.localDirection(size_t(crossCell(layout, 0.01, 0.01))).z > 0.99);
  CHECK(layout.localDirection(size_t(crossCell(layout, 1.99, 0.0))).z < 0.05);
}

TEST_CASE("teaching: a live solve steps shot by shot and shows the shooter's hemicube") {
  // The luminous-ceiling room: no daylight, so the live solve starts at once.
  SolveRequest request;
  request.scene_path = std::string(DAYFLUX_EXAMPLES) + "/luminous-ceiling-room.gltf";
  request.daylight.sky = "none";
  request.daylight.sky_given = true;
  Progress quiet(true);
  gl::Context& context = test::testContext();
  TeachingSolve solve(context, request, quiet);
  SceneView view(context, solve.displayMesh(), solve.vertexValues(), solve.background(), {});
  TeachingMode teaching(solve, view);
  const double before = solve.unshot();
  REQUIRE(before > 0);
  REQUIRE(teaching.shoot(1) == 1);
  REQUIRE(solve.lastShot());
  CHECK(solve.unshot() < before);
  // The shooter's hemicube is the one the solver used: its row sums to its cells.
  teaching.selectPatch(solve.lastShot()->patch);
  REQUIRE(teaching.hemicube());
  CHECK(teaching.hemicube()->cells_total == doctest::Approx(teaching.hemicube()->row_total).epsilon(0.001).scale(0));
  // Picking an element colours the room by its form factors; a frame draws.
  teaching.selectElement(solve.mesh().patches[solve.lastShot()->patch].first_element, false);
  CHECK(teaching.colouring() == TeachingMode::Colouring::FormFactors);
  teaching.update();
  CHECK(view.settings().per_element);
  const ViewCamera camera = [&] {
    ViewCamera c;
    c.position = solve.scene().cameras.at(0).position;
    c.direction = solve.scene().cameras.at(0).direction;
    c.width = 320;
    c.height = 200;
    return c;
  }();
  view.render(camera, [&](Overlay& o) { teaching.decorate(o, camera); });
  const FloatImage values = view.targets().hdrScalar();
  size_t seen = 0;
  for (size_t i = 0; i < values.pixels.size(); ++i) seen += values.valid[i] && values.pixels[i] > 0;
  CHECK(seen > 1000);
  // Solving on converges to the solver's tolerance.
  teaching.shoot(0);
  CHECK(solve.converged());
}
