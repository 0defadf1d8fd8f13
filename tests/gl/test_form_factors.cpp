// Hemicube form factors against closed forms (Hottel's rectangles, Lambert's contour integral;
// docs/validation.md, Form factors), at the default hemicube resolution.
#include <doctest/doctest.h>

#include <cmath>
#include <map>

#include "analytic.h"
#include "gl_fixture.h"
#include "radiosity/sensors.h"
#include "radiosity/solver.h"
#include "scene/mesh.h"
#include "scene_builder.h"
#include "validation_log.h"

using namespace dayflux;

namespace {
const test::ValidationCase kHottel{
    "Form factors", "area to area",
    "hemicube form factors between rectangles, averaged over the receiving surface's elements",
    "closed forms: opposed rectangles (Hottel), perpendicular rectangles with a common edge"};
const test::ValidationCase kPoint{
    "Form factors", "differential area to a rectangle",
    "a point's form factor to a parallel and to a perpendicular rectangle, shooting and as a sensor without the exact credit, a few millimetres off the rectangle's corner",
    "Lambert's contour integral, itself checked against the closed corner forms to six decimals"};
}  // namespace

namespace {

struct Setup {
  Mesh mesh;
  std::unique_ptr<ItemScene> items;
  std::unique_ptr<RadiositySolver> solver;
  Scene scene;
  explicit Setup(const Scene& s, double element_size) : scene(s) {
    MeshOptions mo;
    mo.element_size = element_size;
    mo.patch_size = element_size;
    mesh = buildMesh(scene, mo);
    items = std::make_unique<ItemScene>(test::testContext(), scene, mesh);
    solver = std::make_unique<RadiositySolver>(*items, kAllRoles, DrawSet{}, SolverOptions{});
  }
  // Form factor from the differential area at `eye` (normal n) to every element of `surface`.
  double pointToSurface(const glm::dvec3& eye, const glm::dvec3& n, uint32_t surface) {
    double f = 0;
    for (const auto& s : solver->formFactorsFrom(eye, Frame::fromNormal(n))) {
      if (mesh.elements[s.element].surface == surface) f += s.value.x;
    }
    return f;
  }
  // The same as a sensor measures it without the exact credit for elements in full view: the
  // hemicube's cells and the hybrid step's rays.
  double measured(const glm::dvec3& eye, const glm::dvec3& n, uint32_t surface) {
    const HemicubeLayout layout(SolverOptions{}.hemicube);
    HemicubeIntegrator integrator(layout, *items, measuringOptions(HybridOptions{}, false));
    std::vector<uint32_t> ids;
    const Frame frame = Frame::fromNormal(n);
    items->renderHemicube(layout, eye, frame, sensorDrawSet(), ids);
    double f = 0;
    for (const auto& s : integrator.integrate(ids, eye, frame, kAllRoles, nullptr)) {
      if (mesh.elements[s.element].surface == surface) f += s.value.x;
    }
    return f;
  }
  // Area-to-area form factor: the area-weighted mean over the elements of `from`.
  double surfaceToSurface(uint32_t from, uint32_t to) {
    double f = 0, area = 0;
    for (const auto& e : mesh.elements) {
      if (e.surface != from) continue;
      f += e.area * pointToSurface(e.centroid, e.normal, to);
      area += e.area;
    }
    return f / area;
  }
};

// Opposed unit squares y = 0 (facing up) and y = c (facing down), sides a x b.
Scene opposed(double a, double b, double c) {
  test::SceneBuilder sb;
  const int m = sb.material(glm::dvec3(0.5));
  sb.rectangle({0, 0, 0}, {0, 0, b}, {a, 0, 0}, m);
  sb.rectangle({0, c, 0}, {a, 0, 0}, {0, 0, b}, m);
  return sb.build();
}

// Floor [0,w] x [0,l] in (z, x) facing up, wall of height h in the plane z = 0 facing +z,
// sharing the edge of length l along x.
Scene perpendicular(double l, double w, double h) {
  test::SceneBuilder sb;
  const int m = sb.material(glm::dvec3(0.5));
  sb.rectangle({0, 0, 0}, {0, 0, w}, {l, 0, 0}, m);
  sb.rectangle({0, 0, 0}, {l, 0, 0}, {0, h, 0}, m);
  return sb.build();
}

}  // namespace

TEST_CASE("hemicube: directly opposed unit squares one apart (Hottel 0.199825)") {
  Setup s(opposed(1, 1, 1), 1.0 / 16);
  const double f = s.surfaceToSurface(0, 1);
  CHECK_VALIDATION(kHottel, "opposed unit squares one apart", f, 0.199825, 0.005);
}

TEST_CASE("hemicube: opposed rectangles 2 x 1 one apart (0.285875)") {
  Setup s(opposed(2, 1, 1), 1.0 / 12);
  CHECK_VALIDATION(kHottel, "opposed 2 x 1 rectangles one apart", s.surfaceToSurface(0, 1), 0.285875, 0.005);
}

TEST_CASE("hemicube: perpendicular unit squares sharing an edge (0.200044)") {
  Setup s(perpendicular(1, 1, 1), 1.0 / 16);
  CHECK_VALIDATION(kHottel, "perpendicular unit squares, common edge", s.surfaceToSurface(0, 1), 0.200044, 0.005);
}

TEST_CASE("hemicube: reciprocity of perpendicular rectangles 1 x 2 and 1 x 1") {
  // l = 1, w = 2, h = 1: F12 = 0.116426, F21 = 0.232853 (the closed form for
  // perpendicular rectangles with a common edge).
  Setup s(perpendicular(1, 2, 1), 1.0 / 12);
  const double f12 = s.surfaceToSurface(0, 1), f21 = s.surfaceToSurface(1, 0);
  CHECK_VALIDATION(kHottel, "perpendicular 1 x 2 to 1 x 1", f12, 0.116426, 0.005);
  CHECK_VALIDATION(kHottel, "perpendicular 1 x 1 to 1 x 2", f21, 0.232853, 0.005);
  CHECK(2 * f12 == doctest::Approx(1 * f21).epsilon(0.01).scale(0));
}

TEST_CASE("hemicube: differential element to a parallel rectangle through its corner") {
  struct Case {
    double a, b, c, expected;
  };
  for (const Case k : {Case{1, 1, 1, 0.138532}, Case{2, 1, 1, 0.167375}, Case{1, 1, 2, 0.059864},
                       Case{3, 2, 1, 0.217575}}) {
    CAPTURE(k.a);
    CAPTURE(k.b);
    CAPTURE(k.c);
    test::SceneBuilder sb;
    const int m = sb.material(glm::dvec3(0.5));
    sb.rectangle({0, k.c, 0}, {k.a, 0, 0}, {0, 0, k.b}, m);  // faces down
    sb.rectangle({-1, -0.01, -1}, {0, 0, 0.5}, {0.5, 0, 0}, m);  // somewhere to stand
    Setup s(sb.build(), 0.1);
    const std::vector<glm::dvec3> rect{{0, k.c, 0}, {k.a, k.c, 0}, {k.a, k.c, k.b}, {0, k.c, k.b}};
    // The closed form at the corner, by the contour integral, to the table's six decimals (a
    // check of the check) ...
    CHECK(test::pointToPolygon({0, 0, 0}, {0, 1, 0}, rect) == doctest::Approx(k.expected).epsilon(5e-7));
    // ... and the hemicube a few millimetres off the corner (the corner itself would sit on the
    // boundary of four cells), shooting and measuring without the exact credit.
    const glm::dvec3 eye(0.0037, 0, 0.0061);
    const double expected = test::pointToPolygon(eye, {0, 1, 0}, rect);
    const std::string what = "parallel " + std::to_string(k.a).substr(0, 3) + " x " +
                             std::to_string(k.b).substr(0, 3) + " at " + std::to_string(k.c).substr(0, 3);
    CHECK_VALIDATION(kPoint, what + ", shooting", s.pointToSurface(eye, {0, 1, 0}, 0), expected, 0.005);
    CHECK_VALIDATION(kPoint, what + ", sensor, hemicube only", s.measured(eye, {0, 1, 0}, 0), expected, 0.005);
  }
}

TEST_CASE("hemicube: differential element to a perpendicular rectangle") {
  struct Case {
    double w, h, d, expected;
  };
  for (const Case k : {Case{1, 1, 1, 0.055734}, Case{2, 1, 1, 0.068697}, Case{1, 2, 1, 0.095068},
                       Case{1, 1, 2, 0.013928}}) {
    CAPTURE(k.w);
    CAPTURE(k.h);
    CAPTURE(k.d);
    test::SceneBuilder sb;
    const int m = sb.material(glm::dvec3(0.5));
    // Wall in the plane z = -d facing +z, spanning x in [0, w], y in [0, h].
    sb.rectangle({0, 0, -k.d}, {k.w, 0, 0}, {0, k.h, 0}, m);
    Setup s(sb.build(), 0.1);
    const std::vector<glm::dvec3> rect{{0, 0, -k.d}, {k.w, 0, -k.d}, {k.w, k.h, -k.d}, {0, k.h, -k.d}};
    CHECK(test::pointToPolygon({0, 0, 0}, {0, 1, 0}, rect) == doctest::Approx(k.expected).epsilon(5e-7));
    // Off the wall's corner edge by a few millimetres, and just above the wall's lower edge's
    // plane, so the wall stays above the element's horizon.
    const glm::dvec3 eye(0.0037, -0.0023, 0.0061);
    const double expected = test::pointToPolygon(eye, {0, 1, 0}, rect);
    const std::string what = "perpendicular " + std::to_string(k.w).substr(0, 3) + " x " +
                             std::to_string(k.h).substr(0, 3) + " at " + std::to_string(k.d).substr(0, 3);
    CHECK_VALIDATION(kPoint, what + ", shooting", s.pointToSurface(eye, {0, 1, 0}, 0), expected, 0.005);
    CHECK_VALIDATION(kPoint, what + ", sensor, hemicube only", s.measured(eye, {0, 1, 0}, 0), expected, 0.005);
  }
}

TEST_CASE("hemicube: in a closed cube every cell sees a face, and face to face is Hottel's") {
  test::SceneBuilder sb;
  sb.boxInside({0, 0, 0}, {1, 1, 1}, sb.material(glm::dvec3(0.5)));
  Setup s(sb.build(), 1.0 / 8);
  // Every element's row covers its whole view (no cell lost to a gap or a back face), and the
  // face-to-face form factors are the closed forms 0.199825 (opposite) and 0.200044 (adjacent).
  double worst = 0;
  for (const auto& e : s.mesh.elements) {
    double row = 0;
    for (const auto& sh : s.solver->formFactorsFrom(e.centroid, Frame::fromNormal(e.normal))) {
      row += sh.value.x;
    }
    worst = std::max(worst, std::abs(row - 1));
  }
  CHECK(worst < 0.005);
  double floor_sum = 0;
  for (uint32_t k = 1; k < 6; ++k) floor_sum += s.surfaceToSurface(0, k);
  CHECK(floor_sum == doctest::Approx(1.0).epsilon(0.005).scale(0));
  CHECK_VALIDATION(kHottel, "cube, face to opposite face", s.surfaceToSurface(0, 1), 0.199825, 0.005);
  CHECK_VALIDATION(kHottel, "cube, face to adjacent face", s.surfaceToSurface(0, 2), 0.200044, 0.005);
}

TEST_CASE("hemicube: delta form factors sum to one over the five faces") {
  for (int n : {8, 64, 256, 512}) {
    HemicubeLayout layout(n);
    double total = 0, top = 0;
    for (size_t c = 0; c < layout.cellCount(); ++c) {
      total += layout.deltaFormFactor(c);
      if (c < size_t(n) * n) top += layout.deltaFormFactor(c);
    }
    CHECK(total == doctest::Approx(1.0).epsilon(1e-12).scale(0));
    CHECK(top == doctest::Approx(4 * 0.138532).epsilon(1e-5).scale(0));
  }
}
