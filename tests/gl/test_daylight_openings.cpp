// Sky components through openings and windows in a black room (CIE 171:2006 test-case types;
// docs/validation.md, Daylight through openings) against published values and a quadrature,
// with the glazing's angular transmittance for the glazed cases.
#include <doctest/doctest.h>

#include <cmath>
#include <functional>

#include "daylight/glazing.h"
#include "daylight/pipeline.h"
#include "gl_fixture.h"
#include "scene_builder.h"
#include "validation_log.h"

using namespace dayflux;

namespace {
const test::ValidationCase kRoofOpening{
    "Daylight through openings", "sky component under a 1 x 1 m roof opening",
    "the sky component at a sensor under a roof opening in a black room, uniform and CIE overcast skies, heights 0.5-4 m and off its axis",
    "CIE 171:2006 test-case type; the published values (h = 3 m: 3.4107 % uniform, 4.3590 % overcast) and a 400 x 400 quadrature of the sky through the opening"};
const test::ValidationCase kGlazedRoof{
    "Daylight through openings", "glazed roof light",
    "the same through a single pane (n 1.52, normal transmittance 0.88), with its angular transmittance",
    "quadrature of the sky through the opening weighted by the exact Fresnel pane transmittance"};
const test::ValidationCase kFacade{
    "Daylight through openings", "sky component beside a facade opening",
    "the sky component at a sensor in front of a vertical opening in a black room",
    "CIE 171:2006 test-case type; the published values (1 x 1 m, 1 m away: 7.1093 % uniform, 5.8677 % overcast) and quadrature"};
const test::ValidationCase kGlazedFacade{
    "Daylight through openings", "glazed facade window",
    "horizontal and vertical sensors behind a glazed facade window",
    "quadrature of the sky through the window weighted by the exact Fresnel pane transmittance"};
}  // namespace

namespace {

enum class Sky { Uniform, Overcast };

SolveRequest daylightRequest(Sky sky, bool exact_view) {
  SolveRequest r;
  r.scene_path = "<test>";
  r.daylight.sky = sky == Sky::Uniform ? "uniform" : "cie-overcast";
  r.daylight.sky_given = true;
  r.daylight.diffuse_horizontal_lux = 10000;
  r.daylight.ground_reflectance = 0;
  r.mesh.element_size = 0.25;
  r.sensor_exact = exact_view;
  r.backend = test::testBackend();
  return r;
}

// Relative sky luminance towards a scene direction (y up), normalised so E_h = 1.
double skyOverHorizontal(Sky sky, const glm::dvec3& d) {
  if (d.y <= 0) return 0;
  if (sky == Sky::Uniform) return 1 / kPiValue;
  return (1 + 2 * d.y) / 3 / (7 * kPiValue / 9);
}

// Sky component at p (normal n) through the rectangle o + [0,1]u + [0,1]v, each ray weighted by
// `transmit(cos on the opening)`, by a 400 x 400 midpoint rule: the reference the hemicubes are
// compared with.
double skyComponent(Sky sky, const glm::dvec3& p, const glm::dvec3& n, const glm::dvec3& o,
                    const glm::dvec3& u, const glm::dvec3& v,
                    const std::function<double(double)>& transmit) {
  const int k = 400;
  const glm::dvec3 nw = glm::normalize(glm::cross(u, v));
  const double da = glm::length(glm::cross(u, v)) / (k * k);
  double e = 0;
  for (int i = 0; i < k; ++i) {
    for (int j = 0; j < k; ++j) {
      const glm::dvec3 q = o + u * ((i + 0.5) / k) + v * ((j + 0.5) / k);
      const glm::dvec3 d = q - p;
      const double r2 = glm::dot(d, d);
      const glm::dvec3 dir = d / std::sqrt(r2);
      const double cos_p = glm::dot(dir, n), cos_w = std::abs(glm::dot(dir, nw));
      if (cos_p <= 0) continue;
      e += skyOverHorizontal(sky, dir) * transmit(cos_w) * cos_p * cos_w / r2 * da;
    }
  }
  return e;
}

double noLoss(double) { return 1; }

// A black 6 x 6 m room whose ceiling, at height `ceiling`, has a 1 x 1 m hole at the centre
// filled by an opening (glass = false) or a window.
Scene roofRoom(double ceiling, bool glass) {
  test::SceneBuilder sb;
  const int black = sb.material(glm::dvec3(0));
  const int pane = sb.glass(0.88, 1.52);
  const double w = 6;
  const glm::dvec3 lo(-3, 0, -3), hi(3, ceiling, 3);
  sb.rectangle(lo, {0, 0, w}, {w, 0, 0}, black);                            // floor
  sb.rectangleWithHole({-3, ceiling, -3}, {w, 0, 0}, {0, 0, w}, 2.5 / 6, 3.5 / 6, 2.5 / 6,
                       3.5 / 6, black);                                      // ceiling
  sb.rectangle({-3, 0, -3}, {0, ceiling, 0}, {0, 0, w}, black);
  sb.rectangle({3, 0, -3}, {0, 0, w}, {0, ceiling, 0}, black);
  sb.rectangle({-3, 0, -3}, {w, 0, 0}, {0, ceiling, 0}, black);
  sb.rectangle({-3, 0, 3}, {0, ceiling, 0}, {w, 0, 0}, black);
  sb.rectangle({-0.5, ceiling, -0.5}, {1, 0, 0}, {0, 0, 1}, glass ? pane : black,
               glass ? Role::Window : Role::Opening, "roof light");
  (void)hi;
  return sb.build();
}

// Every case is solved twice: with sensors crediting elements in full view with their exact form
// factors, and with the hemicube's cells and the hybrid step's rays alone, so the hemicube
// itself is what is checked. The sensors stand off the axis of every opening by a few
// millimetres: centred under it, the opening's opposite edges would fall at the same place in
// their cells and their quantisation would add up instead of averaging out.
constexpr bool kExactModes[] = {true, false};
const glm::dvec3 kOffAxis(0.0073, 0, -0.0041);

std::vector<double> solveSensors(const Scene& scene, Sky sky, const std::vector<Sensor>& sensors,
                                 bool exact_view) {
  Progress quiet(true);
  const SolveResult r = solveScene(scene, daylightRequest(sky, exact_view), quiet, sensors);
  std::vector<double> sc;
  for (const auto& reading : r.readings) sc.push_back(reading.illuminance / 10000);
  return sc;
}

}  // namespace

TEST_CASE("daylight: sky component under a 1 x 1 m roof opening (CIE 171:2006 test-case type)") {
  struct Row {
    double h, uniform, overcast;
  };
  const Row rows[] = {{0.5, 55.4126, 63.7991}, {1, 23.9456, 29.4686}, {2, 7.3478, 9.3252},
                      {3, 3.4107, 4.3590}, {4, 1.9489, 2.4972}};
  for (const Row& row : rows) {
    CAPTURE(row.h);
    const Scene scene = roofRoom(1 + row.h, false);
    const glm::dvec3 o(-0.5, 1 + row.h, -0.5), u(1, 0, 0), v(0, 0, 1), up(0, 1, 0);
    // The reference at the centre is the published value; a few millimetres off it, the same
    // quadrature gives the value the sensor is checked against.
    CHECK(100 * skyComponent(Sky::Uniform, {0, 1, 0}, up, o, u, v, noLoss) ==
          doctest::Approx(row.uniform).epsilon(2e-4).scale(0));
    CHECK(100 * skyComponent(Sky::Overcast, {0, 1, 0}, up, o, u, v, noLoss) ==
          doctest::Approx(row.overcast).epsilon(2e-4).scale(0));
    const glm::dvec3 p = glm::dvec3(0, 1, 0) + kOffAxis;
    const std::vector<Sensor> s{{p, up}};
    for (bool exact : kExactModes) {
      CAPTURE(exact);
      for (Sky sky : {Sky::Uniform, Sky::Overcast}) {
        CHECK_VALIDATION(kRoofOpening,
                         std::string(exact ? "" : "hemicube only, ") +
                             (sky == Sky::Uniform ? "uniform" : "overcast") + ", h " + std::to_string(row.h).substr(0, 3) + " m",
                         solveSensors(scene, sky, s, exact)[0],
                         skyComponent(sky, p, up, o, u, v, noLoss), 0.02);
      }
    }
  }
}

TEST_CASE("daylight: sky component off the axis of a roof opening, h = 3 m (CIE 171:2006 test-case type)") {
  const Scene scene = roofRoom(4, false);
  const std::vector<Sensor> s{{{0.5, 1, 0}, {0, 1, 0}}, {{1, 1, 0}, {0, 1, 0}}, {{2, 1, 0}, {0, 1, 0}}};
  const double u_expected[] = {3.2408, 2.7989, 1.6911}, o_expected[] = {4.1085, 3.4668, 1.9358};
  for (bool exact : kExactModes) {
    CAPTURE(exact);
    const auto uniform = solveSensors(scene, Sky::Uniform, s, exact);
    const auto overcast = solveSensors(scene, Sky::Overcast, s, exact);
    for (int i = 0; i < 3; ++i) {
      CAPTURE(i);
      const std::string at = std::string(exact ? "hemicube only, " : "") + "h 3 m, " +
                             std::to_string(s[size_t(i)].position.x).substr(0, 3) + " m off the axis, ";
      CHECK_VALIDATION(kRoofOpening, at + "uniform", 100 * uniform[size_t(i)], u_expected[i], 0.02);
      CHECK_VALIDATION(kRoofOpening, at + "overcast", 100 * overcast[size_t(i)], o_expected[i], 0.02);
    }
  }
}

TEST_CASE("daylight: the reference quadrature reproduces the roof opening's published values (a check of the check)") {
  const glm::dvec3 o(-0.5, 4, -0.5), u(1, 0, 0), v(0, 0, 1);
  CHECK(100 * skyComponent(Sky::Uniform, {0, 1, 0}, {0, 1, 0}, o, u, v, noLoss) ==
        doctest::Approx(3.4107).epsilon(1e-4).scale(0));
  CHECK(100 * skyComponent(Sky::Overcast, {0, 1, 0}, {0, 1, 0}, o, u, v, noLoss) ==
        doctest::Approx(4.3590).epsilon(1e-4).scale(0));
}

TEST_CASE("daylight: glazed roof light, with the pane's angular transmittance") {
  Glazing g;
  g.normal_transmittance = 0.88;
  g.ior = 1.52;
  const GlazingTransmittance t(g);
  const auto transmit = [&](double c) { return t(c); };
  for (double h : {0.5, 2.0}) {
    CAPTURE(h);
    const Scene scene = roofRoom(1 + h, true);
    const glm::dvec3 o(-0.5, 1 + h, -0.5), u(1, 0, 0), v(0, 0, 1);
    const std::vector<Sensor> s{{glm::dvec3(0, 1, 0) + kOffAxis, {0, 1, 0}}, {{1.2, 1, 0.4}, {0, 1, 0}}};
    for (bool exact : kExactModes) {
      CAPTURE(exact);
      for (Sky sky : {Sky::Uniform, Sky::Overcast}) {
        const auto sc = solveSensors(scene, sky, s, exact);
        for (size_t i = 0; i < s.size(); ++i) {
          CAPTURE(i);
          const double expected = skyComponent(sky, s[i].position, s[i].direction, o, u, v, transmit);
          CHECK_VALIDATION(kGlazedRoof,
                           std::string(exact ? "" : "hemicube only, ") + (sky == Sky::Uniform ? "uniform" : "overcast") +
                               ", h " + std::to_string(h).substr(0, 3) + " m, sensor " + std::to_string(i),
                           sc[i], expected, 0.02);
          // The glass costs more than its normal transmittance where the view is oblique.
          CHECK(sc[i] < 0.88 * skyComponent(sky, s[i].position, s[i].direction, o, u, v, noLoss));
        }
      }
    }
  }
}

namespace {
// A black room 6 m wide (x), 6 m deep (z from 0 into the room), 3.5 m high, with a W x H
// opening (or window) in the wall z = 0, its sill at y = 1.
Scene facadeRoom(double w, double h, bool glass) {
  test::SceneBuilder sb;
  const int black = sb.material(glm::dvec3(0));
  const int pane = sb.glass(0.88, 1.52);
  const double W = 6, D = 6, H = 3.5;
  sb.rectangle({-3, 0, 0}, {0, 0, D}, {W, 0, 0}, black);
  sb.rectangle({-3, H, 0}, {W, 0, 0}, {0, 0, D}, black);
  sb.rectangle({-3, 0, 0}, {0, H, 0}, {0, 0, D}, black);
  sb.rectangle({3, 0, 0}, {0, 0, D}, {0, H, 0}, black);
  sb.rectangle({-3, 0, D}, {0, H, 0}, {W, 0, 0}, black);
  // The window wall z = 0 faces +z (into the room): u = x, v = y.
  sb.rectangleWithHole({-3, 0, 0}, {W, 0, 0}, {0, H, 0}, (3 - w / 2) / W, (3 + w / 2) / W, 1 / H,
                       (1 + h) / H, black);
  sb.rectangle({-w / 2, 1, 0}, {w, 0, 0}, {0, h, 0}, glass ? pane : black,
               glass ? Role::Window : Role::Opening, "window");
  return sb.build();
}
}  // namespace

TEST_CASE("daylight: sky component beside a facade opening (CIE 171:2006 test-case type)") {
  struct Row {
    double w, h, d, uniform, overcast;
  };
  const Row rows[] = {{1, 1, 1, 7.1093, 5.8677}, {1, 1, 2, 1.5347, 1.0468},
                      {2, 1, 1, 11.1468, 9.0503}, {1, 2, 1, 11.6268, 10.8804}};
  for (const Row& row : rows) {
    CAPTURE(row.w);
    CAPTURE(row.h);
    CAPTURE(row.d);
    const Scene scene = facadeRoom(row.w, row.h, false);
    const glm::dvec3 o(-row.w / 2, 1, 0), u(row.w, 0, 0), v(0, row.h, 0), up(0, 1, 0);
    // The published value at the sill's centre line; the sensor stands a few millimetres off it
    // (and just below the sill, so the opening stays wholly above its horizon).
    CHECK(100 * skyComponent(Sky::Uniform, {0, 1, row.d}, up, o, u, v, noLoss) ==
          doctest::Approx(row.uniform).epsilon(2e-4).scale(0));
    CHECK(100 * skyComponent(Sky::Overcast, {0, 1, row.d}, up, o, u, v, noLoss) ==
          doctest::Approx(row.overcast).epsilon(2e-4).scale(0));
    const glm::dvec3 p(0.0073, 1 - 0.0041, row.d + 0.0029);
    const std::vector<Sensor> s{{p, up}};
    for (bool exact : kExactModes) {
      CAPTURE(exact);
      for (Sky sky : {Sky::Uniform, Sky::Overcast}) {
        CHECK_VALIDATION(kFacade,
                         std::string(exact ? "" : "hemicube only, ") + (sky == Sky::Uniform ? "uniform" : "overcast") +
                             ", " + std::to_string(row.w).substr(0, 3) + " x " + std::to_string(row.h).substr(0, 3) +
                             " m at " + std::to_string(row.d).substr(0, 3) + " m",
                         solveSensors(scene, sky, s, exact)[0], skyComponent(sky, p, up, o, u, v, noLoss), 0.02);
      }
    }
  }
}

TEST_CASE("daylight: glazed facade window, with the pane's angular transmittance") {
  Glazing g;
  g.normal_transmittance = 0.88;
  g.ior = 1.52;
  const GlazingTransmittance t(g);
  const Scene scene = facadeRoom(2, 1.5, true);
  const glm::dvec3 o(-1, 1, 0), u(2, 0, 0), v(0, 1.5, 0);
  const std::vector<Sensor> s{{{0.0073, 0.9959, 1.0029}, {0, 1, 0}}, {{0.8, 0.85, 2.5}, {0, 1, 0}},
                              {{0.0073, 1.5041, 3}, {0, 0, -1}}};
  for (bool exact : kExactModes) {
    CAPTURE(exact);
    for (Sky sky : {Sky::Uniform, Sky::Overcast}) {
      const auto sc = solveSensors(scene, sky, s, exact);
      for (size_t i = 0; i < s.size(); ++i) {
        CAPTURE(i);
        const double expected = skyComponent(sky, s[i].position, s[i].direction, o, u, v,
                                             [&](double c) { return t(c); });
        CHECK_VALIDATION(kGlazedFacade,
                         std::string(exact ? "" : "hemicube only, ") + (sky == Sky::Uniform ? "uniform" : "overcast") +
                             ", sensor " + std::to_string(i),
                         sc[i], expected, 0.02);
      }
    }
  }
}
