// Daylight coefficients against the closed forms and against direct solves of the same skies.
#include <doctest/doctest.h>

#include <cmath>

#include "annual/annual_run.h"
#include "annual/coefficients.h"
#include "gl_fixture.h"
#include "scene_builder.h"
#include "sky/perez.h"

using namespace dayflux;

namespace {

// A grey 5 x 3 x 6 m room with a 2.4 x 1.4 m glazed south window (z = 6), and an exterior
// ground (rho 0.2) around it.
Scene room() {
  test::SceneBuilder sb;
  const int grey = sb.material(glm::dvec3(0.5));
  const int light = sb.material(glm::dvec3(0.7));
  const int pane = sb.glass(0.8, 1.52);
  const int ground = sb.material(glm::dvec3(0.2));
  sb.rectangle({0, 0, 0}, {0, 0, 6}, {5, 0, 0}, grey, Role::Interior, "floor");
  sb.rectangle({0, 3, 0}, {5, 0, 0}, {0, 0, 6}, light);
  sb.rectangle({0, 0, 0}, {0, 3, 0}, {0, 0, 6}, light);
  sb.rectangle({5, 0, 0}, {0, 0, 6}, {0, 3, 0}, light);
  sb.rectangle({0, 0, 0}, {5, 0, 0}, {0, 3, 0}, light);
  sb.rectangleWithHole({0, 0, 6}, {0, 3, 0}, {5, 0, 0}, 0.3, 0.3 + 1.4 / 3, 0.26, 0.74, light);
  sb.rectangle({1.3, 0.9, 6}, {0, 1.4, 0}, {2.4, 0, 0}, pane, Role::Window, "window");
  sb.rectangle({-30, -0.01, -30}, {0, 0, 60}, {60, 0, 0}, ground, Role::Exterior, "ground");
  return sb.build();
}

SolveRequest settings() {
  SolveRequest r;
  r.scene_path = "<test room>";
  r.mesh.element_size = 0.2;
  r.mesh.exterior_element_size = 2;
  r.solver.tolerance = 1e-4;
  r.backend = test::testBackend();
  return r;
}

}  // namespace

TEST_CASE("coefficients: an unobstructed upward sensor's coefficient for each patch is its cosine-weighted solid angle") {
  const std::vector<Sensor> sensors{{{40, 25, 40}, {0, 1, 0}}};  // far above and beside the room
  annual::CoefficientRequest q;
  q.solve = settings();
  Progress quiet(true);
  for (int mf : {1, 2}) {
    CAPTURE(mf);
    q.sky_subdivision = mf;
    const annual::Coefficients c = annual::computeCoefficients(room(), sensors, q, quiet);
    double sum = 0, worst = 0;
    for (size_t p = 0; p < c.patches.size(); ++p) {
      sum += c.sky[p];
      // Each patch gives its cosine-weighted solid angle, written here from the patch's bounds
      // (the integral of sin h cos h dh dphi); the cells' quantisation of the patches' outlines
      // allows a little per patch, nothing in the sum, which is the hemisphere's pi.
      const auto& q = c.patches[p];
      const double closed = 0.5 * (q.azimuth_hi - q.azimuth_lo) *
                            (std::pow(std::sin(q.altitude_hi), 2) - std::pow(std::sin(q.altitude_lo), 2));
      worst = std::max(worst, std::abs(c.sky[p] / closed - 1));
    }
    CHECK(sum == doctest::Approx(kPiValue).epsilon(0.005).scale(0));
    CHECK(worst < 0.1);
    CHECK(c.ground[0] == doctest::Approx(0.0).epsilon(1e-9));  // the ground is below its horizon
  }
}

TEST_CASE("coefficients: hours from coefficients equal direct solves of the same skies") {
  struct Weather {
    double dni, dhi, altitude, azimuth;
  };
  const Weather hours[] = {{0, 180, 30, 200}, {350, 160, 32, 165}, {780, 90, 48, 190}};
  const std::vector<Sensor> sensors{{{2.5, 0.85, 3.0}, {0, 1, 0}},
                                    {{1.0, 0.85, 1.0}, {0, 1, 0}},
                                    {{4.0, 1.20, 4.5}, {-1, 0, 0}}};
  annual::CoefficientRequest q;
  q.solve = settings();
  // Reinhart MF:2 (577 patches): with the Tregenza 145, the sunny hour's clear sky differs from
  // its per-direction evaluation in a single solve by 1 % at the first sensor, the patches'
  // own discretisation (docs/validation.md, Perez skies), not the transport checked here.
  q.sky_subdivision = 2;
  for (const Weather& w : hours) {
    q.sun_directions.push_back(sky::enuFromAltAz(w.altitude * sky::kDeg, w.azimuth * sky::kDeg));
  }
  Progress quiet(true);
  const annual::Coefficients c = annual::computeCoefficients(room(), sensors, q, quiet);
  const int day = 172;
  for (size_t h = 0; h < std::size(hours); ++h) {
    const Weather& w = hours[h];
    CAPTURE(h);
    // The direct solve: the same Perez sky through the whole pipeline.
    SolveRequest r = settings();
    r.daylight.sky = "perez";
    r.daylight.sky_given = true;
    r.daylight.dni = w.dni;
    r.daylight.dhi = w.dhi;
    r.daylight.sun_altitude = w.altitude;
    r.daylight.sun_azimuth = w.azimuth;
    r.daylight.year = 2026;
    r.daylight.month = 6;
    r.daylight.day = 21;
    r.daylight.dew_point = 11;
    r.daylight.ground_reflectance = 0.2;
    const SolveResult direct = solveScene(room(), r, quiet, sensors);
    // The same hour through the coefficients.
    const auto p = sky::perezFromIrradiance(w.dni, w.dhi, (90 - w.altitude) * sky::kDeg, day, 11);
    const sky::PerezSky model(p.coefficients, w.altitude * sky::kDeg, w.azimuth * sky::kDeg);
    const auto lum = annual::patchLuminances(model, p.integral, p.diffuse_illuminance, c.patches);
    const double global = p.diffuse_illuminance + p.direct_illuminance * std::sin(w.altitude * sky::kDeg);
    std::vector<float> total, beam;
    annual::evaluateHour(c, lum, 0.2 * global / kPiValue, p.direct_illuminance, q.sun_directions[h],
                         w.dni > 0 ? int(h) : -1, total, beam);
    for (size_t s = 0; s < sensors.size(); ++s) {
      CAPTURE(s);
      CHECK(total[s] == doctest::Approx(direct.readings[s].illuminance).epsilon(0.01).scale(0));
      CHECK(beam[s] == doctest::Approx(direct.readings[s].sun).epsilon(0.01));
    }
  }
}
