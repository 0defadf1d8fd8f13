// Direct sun through windows: the sun patch on the floor of a black room, no light through
// cracks, the virtual ground through a downward-looking opening, and no spokes from a narrow
// window under an overcast sky.
#include <doctest/doctest.h>

#include <cmath>

#include "analytic.h"
#include "daylight/glazing.h"
#include "daylight/pipeline.h"
#include "gl_fixture.h"
#include "scene_builder.h"

using namespace dayflux;

namespace {

constexpr double kSunAltitude = 40, kDirectNormal = 50000;

// Sun only: no sky light, no ground light.
SolveRequest sunOnly() {
  SolveRequest r;
  r.scene_path = "<test>";
  r.daylight.sky = "uniform";
  r.daylight.sky_given = true;
  r.daylight.diffuse_horizontal_lux = 0;
  r.daylight.direct_normal_lux = kDirectNormal;
  r.daylight.sun_altitude = kSunAltitude;
  r.daylight.sun_azimuth = 180;  // due south: +z in the scene frame
  r.daylight.ground_reflectance = 0;
  r.mesh.element_size = 0.1;
  r.backend = test::testBackend();
  return r;
}

// A black room 4 x 3 x 4 m (x, y, z); the south wall z = 4 has a 2 x 1 m window (x 1..3,
// y 1..2), its front facing the room (-z).
Scene sunRoom(bool glass) {
  test::SceneBuilder sb;
  const int black = sb.material(glm::dvec3(0));
  const int pane = sb.glass(0.88, 1.52);
  sb.rectangle({0, 0, 0}, {0, 0, 4}, {4, 0, 0}, black, Role::Interior, "floor");
  sb.rectangle({0, 3, 0}, {4, 0, 0}, {0, 0, 4}, black);
  sb.rectangle({0, 0, 0}, {0, 3, 0}, {0, 0, 4}, black);
  sb.rectangle({4, 0, 0}, {0, 0, 4}, {0, 3, 0}, black);
  sb.rectangle({0, 0, 0}, {4, 0, 0}, {0, 3, 0}, black);
  // South wall z = 4 faces -z: u = y, v = x.
  sb.rectangleWithHole({0, 0, 4}, {0, 3, 0}, {4, 0, 0}, 1 / 3.0, 2 / 3.0, 0.25, 0.75, black);
  sb.rectangle({1, 1, 4}, {0, 1, 0}, {2, 0, 0}, glass ? pane : black,
               glass ? Role::Window : Role::Opening, "window");
  return sb.build();
}

}  // namespace

TEST_CASE("sun: the sun patch on the floor matches the window's projection and E_dn sin(a) T") {
  for (bool glass : {false, true}) {
    CAPTURE(glass);
    Progress quiet(true);
    const SolveResult r = solveScene(sunRoom(glass), sunOnly(), quiet);
    REQUIRE(r.daylight.sun.up);
    const double a = kSunAltitude * kPiValue / 180;
    // Each window point (x, y, 4) lands on the floor at z = 4 - y cot(a).
    const double z0 = 4 - 2 / std::tan(a), z1 = 4 - 1 / std::tan(a);
    Glazing g;
    g.normal_transmittance = 0.88;
    g.ior = 1.52;
    const double t = glass ? GlazingTransmittance(g)(std::cos(a)) : 1.0;
    const double expected = kDirectNormal * std::sin(a) * t;
    double lit_area = 0, inside_worst = 0;
    glm::dvec3 centroid(0);
    for (uint32_t j = 0; j < r.mesh.elements.size(); ++j) {
      const Element& e = r.mesh.elements[j];
      if (r.scene.surfaces[e.surface].name != "floor") continue;
      const double lux = photopic(r.irradiance[j]);
      if (lux > 0.5 * expected) {
        lit_area += e.area;
        centroid += e.area * e.centroid;
      }
      // Elements wholly inside the patch (a cell's margin from its edges) get the full beam.
      bool inside = true;
      for (int k = 0; k < e.corners; ++k) {
        const glm::dvec3 c = r.mesh.corner(e, k);
        inside = inside && c.x > 1.01 && c.x < 2.99 && c.z > z0 + 0.01 && c.z < z1 - 0.01;
      }
      if (inside) inside_worst = std::max(inside_worst, std::abs(lux / expected - 1));
    }
    centroid /= lit_area;
    const double element = r.mesh.element_size;
    CHECK(lit_area == doctest::Approx(2 * (z1 - z0)).epsilon(element * 2 * 2 / (2 * (z1 - z0))).scale(0));
    CHECK(std::abs(centroid.x - 2) < element);
    CHECK(std::abs(centroid.z - 0.5 * (z0 + z1)) < element);
    CHECK(inside_worst < 0.01);
    CHECK(r.sun_flux == doctest::Approx(kDirectNormal * std::cos(a) * 2 * t).epsilon(0.01).scale(0));
  }
}

TEST_CASE("sun: no light leaks through a 1 mm crack between wall and ceiling") {
  // The room's only window faces north (away from the sun); the ceiling is lifted 1 mm off the
  // south wall, leaving a crack the sun shines straight through.
  test::SceneBuilder sb;
  const int grey = sb.material(glm::dvec3(0.5));
  const int pane = sb.glass(0.88, 1.52);
  sb.rectangle({0, 0, 0}, {0, 0, 4}, {4, 0, 0}, grey, Role::Interior, "floor");
  sb.rectangle({0, 3.001, 0}, {4, 0, 0}, {0, 0, 4}, grey);  // ceiling, 1 mm above the walls
  sb.rectangle({0, 0, 0}, {0, 3, 0}, {0, 0, 4}, grey);
  sb.rectangle({4, 0, 0}, {0, 0, 4}, {0, 3, 0}, grey);
  sb.rectangle({0, 0, 4}, {0, 3, 0}, {4, 0, 0}, grey);       // south wall, no window
  sb.rectangleWithHole({0, 0, 0}, {4, 0, 0}, {0, 3, 0}, 0.25, 0.75, 1 / 3.0, 2 / 3.0, grey);
  sb.rectangle({1, 1, 0}, {2, 0, 0}, {0, 1, 0}, pane, Role::Window, "north window");
  Progress quiet(true);
  SolveRequest req = sunOnly();
  req.daylight.sun_altitude = 10;  // low sun: through the crack, onto the far wall
  const std::vector<Sensor> sensors{{{2, 0.85, 2}, {0, 1, 0}}, {{2, 2.0, 0.3}, {0, 0, 1}}};
  const SolveResult r = solveScene(sb.build(), req, quiet, sensors);
  CHECK(r.sun_flux == 0.0);
  double worst = 0;
  for (uint32_t j = 0; j < r.mesh.elements.size(); ++j) {
    if (r.mesh.elements[j].role == Role::Interior) worst = std::max(worst, photopic(r.irradiance[j]));
  }
  CHECK(worst == 0.0);
  for (const auto& s : r.readings) CHECK(s.illuminance == 0.0);
}

TEST_CASE("sun: a window that sees only the ground passes the virtual ground's luminance") {
  // A room on stilts with an opening in its floor: looking out it sees only what is below the
  // horizon, the virtual ground of luminance rho_g E_h / pi.
  test::SceneBuilder sb;
  const int black = sb.material(glm::dvec3(0));
  const double y = 5;
  sb.rectangleWithHole({0, y, 0}, {0, 0, 4}, {4, 0, 0}, 0.375, 0.625, 0.375, 0.625, black);
  sb.rectangle({0, y + 3, 0}, {4, 0, 0}, {0, 0, 4}, black);
  sb.rectangle({0, y, 0}, {0, 3, 0}, {0, 0, 4}, black);
  sb.rectangle({4, y, 0}, {0, 0, 4}, {0, 3, 0}, black);
  sb.rectangle({0, y, 0}, {4, 0, 0}, {0, 3, 0}, black);
  sb.rectangle({0, y, 4}, {0, 3, 0}, {4, 0, 0}, black);
  const glm::dvec3 o(1.5, y, 1.5), u(0, 0, 1), v(1, 0, 0);  // faces up, into the room
  sb.rectangle(o, u, v, black, Role::Opening, "floor hatch");
  SolveRequest req;
  req.scene_path = "<test>";
  req.daylight.sky = "uniform";
  req.daylight.sky_given = true;
  req.daylight.diffuse_horizontal_lux = 10000;
  req.daylight.ground_reflectance = 0.3;
  req.mesh.element_size = 0.1;
  req.backend = test::testBackend();
  const glm::dvec3 p(2.2, y + 1.2, 1.9), down(0, -1, 0);
  Progress quiet(true);
  const SolveResult r = solveScene(sb.build(), req, quiet, {{p, down}});
  const double ground = 0.3 * 10000 / kPiValue;
  CHECK(r.daylight.ground_luminance == doctest::Approx(ground).scale(0));
  // All the hatch passes is ground light: pi L_g A.
  CHECK(r.transmitted_flux == doctest::Approx(kPiValue * ground * 1.0).epsilon(0.005).scale(0));
  const double expected = kPiValue * ground * test::pointToPolygon(p, down, {o, o + u, o + u + v, o + v});
  CHECK(r.readings[0].illuminance == doctest::Approx(expected).epsilon(0.01).scale(0));
}

TEST_CASE("sun: a narrow window under an overcast sky lights the floor smoothly, without spokes") {
  // Black room, a 0.2 m wide, 1.5 m tall slot window; the floor's sky component along a line
  // across the room must be as smooth as the analytic one.
  test::SceneBuilder sb;
  const int black = sb.material(glm::dvec3(0));
  const double W = 6, D = 6, H = 3;
  sb.rectangle({-3, 0, 0}, {0, 0, D}, {W, 0, 0}, black, Role::Interior, "floor");
  sb.rectangle({-3, H, 0}, {W, 0, 0}, {0, 0, D}, black);
  sb.rectangle({-3, 0, 0}, {0, H, 0}, {0, 0, D}, black);
  sb.rectangle({3, 0, 0}, {0, 0, D}, {0, H, 0}, black);
  sb.rectangle({-3, 0, D}, {0, H, 0}, {W, 0, 0}, black);
  sb.rectangleWithHole({-3, 0, 0}, {W, 0, 0}, {0, H, 0}, 2.9 / W, 3.1 / W, 0.5 / H, 2 / H, black);
  const glm::dvec3 o(-0.1, 0.5, 0), u(0.2, 0, 0), v(0, 1.5, 0);
  sb.rectangle(o, u, v, black, Role::Opening, "slot");
  SolveRequest req;
  req.scene_path = "<test>";
  req.daylight.sky = "cie-overcast";
  req.daylight.sky_given = true;
  req.daylight.diffuse_horizontal_lux = 10000;
  req.daylight.ground_reflectance = 0;
  req.mesh.element_size = 0.05;
  req.backend = test::testBackend();
  Progress quiet(true);
  const SolveResult r = solveScene(sb.build(), req, quiet);
  // The row of floor elements 2 m from the window, across the room.
  std::vector<std::pair<double, double>> row;  // x, lux
  for (uint32_t j = 0; j < r.mesh.elements.size(); ++j) {
    const Element& e = r.mesh.elements[j];
    if (r.scene.surfaces[e.surface].name != "floor" || std::abs(e.centroid.z - 2.025) > 1e-6) continue;
    row.emplace_back(e.centroid.x, photopic(r.irradiance[j]));
  }
  std::sort(row.begin(), row.end());
  REQUIRE(row.size() > 100);
  // Analytic: the overcast sky seen through the slot from each element centre.
  auto analytic = [&](double x) {
    const int k = 200;
    const glm::dvec3 p(x, 0, 2.025), n(0, 1, 0);
    double e = 0;
    for (int i = 0; i < k; ++i) {
      for (int jj = 0; jj < k; ++jj) {
        const glm::dvec3 q = o + u * ((i + 0.5) / k) + v * ((jj + 0.5) / k);
        const glm::dvec3 d = q - p;
        const double r2 = glm::dot(d, d);
        const glm::dvec3 dir = d / std::sqrt(r2);
        const double lum = dir.y > 0 ? (1 + 2 * dir.y) / 3 / (7 * kPiValue / 9) * 10000 : 0;
        e += lum * glm::dot(dir, n) * std::abs(dir.z) / r2 * (0.2 * 1.5 / (k * k));
      }
    }
    return e;
  };
  double worst_curvature = 0, worst_error = 0;
  for (size_t i = 1; i + 1 < row.size(); ++i) {
    const double measured = row[i - 1].second - 2 * row[i].second + row[i + 1].second;
    const double exact = analytic(row[i - 1].first) - 2 * analytic(row[i].first) + analytic(row[i + 1].first);
    worst_curvature = std::max(worst_curvature, std::abs(measured - exact) / analytic(row[i].first));
    worst_error = std::max(worst_error, std::abs(row[i].second / analytic(row[i].first) - 1));
  }
  CHECK(worst_curvature < 0.005);
  CHECK(worst_error < 0.02);
}

TEST_CASE("sun: a window modelled facing outwards is turned round, with a warning") {
  const SolveRequest req = sunOnly();
  Progress quiet(true);
  const SolveResult right = solveScene(sunRoom(true), req, quiet);
  Scene wrong = sunRoom(true);
  bool found = false;
  for (Surface& s : wrong.surfaces) {
    if (s.name != "window") continue;
    for (Triangle& t : s.triangles) std::swap(t.p[1], t.p[2]);
    found = true;
  }
  REQUIRE(found);
  const SolveResult turned = solveScene(wrong, req, quiet);
  bool warned = false;
  for (const auto& w : turned.warnings) warned = warned || w.find("window") != std::string::npos;
  CHECK(warned);
  CHECK(turned.sun_flux == doctest::Approx(right.sun_flux).epsilon(1e-9).scale(0));
  for (const auto& w : right.warnings) CHECK(w.find("turned it round") == std::string::npos);
}

TEST_CASE("sun: a sensor inside a closed cabinet is flagged and left out of the statistics") {
  test::SceneBuilder sb;
  const int grey = sb.material(glm::dvec3(0.5));
  const int lum = sb.material(glm::dvec3(0.5), glm::dvec3(500));
  sb.boxInside({0, 0, 0}, {4, 3, 4}, grey);
  sb.rectangle({1.5, 2.99, 1.5}, {1, 0, 0}, {0, 0, 1}, lum, Role::Interior, "panel");
  // A closed cabinet (faces out) from 0.5 to 1.5 m: its inside sees only backs of faces.
  const glm::dvec3 lo(0.5, 0, 0.5), hi(1.5, 1, 1.5);
  const glm::dvec3 dx(1, 0, 0), dy(0, 1, 0), dz(0, 0, 1);
  sb.rectangle(lo, dx, dz, grey);                      // bottom, faces -y
  sb.rectangle({0.5, 1, 0.5}, dz, dx, grey);           // top, faces +y
  sb.rectangle(lo, dz, dy, grey);                      // x-, faces -x
  sb.rectangle({1.5, 0, 0.5}, dy, dz, grey);           // x+, faces +x
  sb.rectangle(lo, dy, dx, grey);                      // z-, faces -z
  sb.rectangle({0.5, 0, 1.5}, dx, dy, grey);           // z+, faces +z
  SolveRequest req;
  req.scene_path = "<test>";
  req.daylight.sky = "none";
  req.daylight.sky_given = true;
  req.mesh.element_size = 0.2;
  req.backend = test::testBackend();
  Progress quiet(true);
  const SolveResult r = solveScene(sb.build(), req, quiet,
                                   {{{1.0, 0.5, 1.0}, {0, 1, 0}}, {{3, 0.8, 3}, {0, 1, 0}}});
  CHECK(r.readings[0].inside_geometry);
  CHECK_FALSE(r.readings[1].inside_geometry);
  bool warned = false;
  for (const auto& w : r.warnings) warned = warned || w.find("inside geometry") != std::string::npos;
  CHECK(warned);
}
