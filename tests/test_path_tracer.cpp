// The Monte Carlo path tracer of tests/path_tracer.h checked on its own, against closed forms
// that owe nothing to dayflux: sky components under a roof opening (the CIE 171:2006 test-case
// type of docs/validation.md, Daylight through openings), the energy balance of a closed
// Lambertian box, the pane's angular transmittance (the Fresnel pane table), its hemispherical
// transmittance, and the sky and ground seen by a vertical plane (Moon and Spencer 1942; a
// Lambertian ground).
// Every check is a fixed-seed run, so it is deterministic; tolerances are a few standard
// errors, and the standard errors themselves are asserted small so the checks mean something.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>

#include "path_tracer.h"

namespace {

using glm::dvec3;

// A black 6 x 6 m room whose ceiling, at height `ceiling`, has a 1 x 1 m unglazed hole at the
// centre (the roof-opening room of docs/validation.md, Daylight through openings; the floor is
// y = 0).
mc::Scene roofOpeningRoom(double ceiling) {
  mc::Scene s;
  auto black = [&](dvec3 o, dvec3 u, dvec3 v) {
    mc::Quad q;
    q.origin = o;
    q.u = u;
    q.v = v;
    s.add(q);
  };
  const double h = ceiling;
  black({-3, 0, -3}, {0, 0, 6}, {6, 0, 0});  // floor, facing up
  black({-3, 0, -3}, {0, h, 0}, {0, 0, 6});
  black({3, 0, -3}, {0, 0, 6}, {0, h, 0});
  black({-3, 0, -3}, {6, 0, 0}, {0, h, 0});
  black({-3, 0, 3}, {0, h, 0}, {6, 0, 0});
  // Ceiling facing down, as four strips around the hole.
  black({-3, h, -3}, {6, 0, 0}, {0, 0, 2.5});
  black({-3, h, 0.5}, {6, 0, 0}, {0, 0, 2.5});
  black({-3, h, -0.5}, {2.5, 0, 0}, {0, 0, 1});
  black({0.5, h, -0.5}, {2.5, 0, 0}, {0, 0, 1});
  mc::Quad hole;
  hole.origin = {-0.5, h, -0.5};
  hole.u = {1, 0, 0};
  hole.v = {0, 0, 1};
  hole.kind = mc::Kind::Opening;
  s.add(hole);
  return s;
}

void report(const char* what, const mc::Estimate& e, double expected) {
  std::printf("mc tracer: %-44s %10.4f +- %.4f (%.3f %%)  expected %10.4f  diff %+.3f %%\n", what,
              e.mean, e.standard_error, 100 * e.relativeError(), expected,
              100 * (e.mean / expected - 1));
}

}  // namespace

TEST_CASE("mc tracer: the pane's angular transmittance reproduces the Fresnel pane table") {
  // n = 1.52, Tn = 0.88: the internal transmittance and the "T pane exact" column.
  const mc::Pane pane(0.88, 1.52);
  CHECK(pane.internalTransmittanceAtNormal() == doctest::Approx(0.958415).epsilon(1e-6).scale(0));
  struct Row {
    double deg, t;
  };
  const Row rows[] = {{0, 0.8800},  {10, 0.8797}, {20, 0.8786}, {30, 0.8755},
                      {40, 0.8676}, {45, 0.8599}, {50, 0.8479}, {60, 0.7999},
                      {70, 0.6839}, {75, 0.5774}, {80, 0.4235}, {85, 0.2189}};
  for (const Row& r : rows) {
    CAPTURE(r.deg);
    // The table prints four decimals.
    CHECK(std::fabs(pane(std::cos(r.deg * mc::kPi / 180)) - r.t) <= 0.6e-4);
  }
  CHECK(pane(0.0) == 0.0);
  // The non-absorbing limit: T(0) = 2n / (n^2 + 1) = 0.918318, and 0.6148 at 75 degrees.
  const double clear = 2 * 1.52 / (1.52 * 1.52 + 1);
  const mc::Pane clear_pane(clear, 1.52);
  CHECK(clear_pane.internalTransmittanceAtNormal() == doctest::Approx(1).epsilon(1e-9).scale(0));
  CHECK(std::fabs(clear_pane(std::cos(75 * mc::kPi / 180)) - 0.6148) <= 0.6e-4);
}

TEST_CASE("mc tracer: sky component under a 1 x 1 m roof opening in a black room (CIE 171:2006 test-case type)") {
  struct Row {
    double h, uniform, overcast;  // per cent of the unobstructed horizontal illuminance
  };
  const Row rows[] = {{0.5, 55.4126, 63.7991}, {1, 23.9456, 29.4686}, {3, 3.4107, 4.3590}};
  for (const Row& row : rows) {
    CAPTURE(row.h);
    const mc::Scene room = roofOpeningRoom(1 + row.h);
    for (mc::SkyModel sky : {mc::SkyModel::Uniform, mc::SkyModel::CieOvercast}) {
      const mc::Outside outside{sky, 10000, 0.2};
      const double expected = 100 * (sky == mc::SkyModel::Uniform ? row.uniform : row.overcast);
      const mc::Estimate e = mc::illuminance(room, outside, {0, 1, 0}, {0, 1, 0}, 400000,
                                             uint64_t(row.h * 100) + (sky == mc::SkyModel::Uniform));
      report(sky == mc::SkyModel::Uniform ? "roof opening, uniform" : "roof opening, overcast", e,
             expected);
      CHECK(e.relativeError() < 0.01);
      CHECK(std::fabs(e.mean - expected) < 4 * e.standard_error);
    }
  }
  // Off the axis, h = 3 m, x = 1 m.
  const mc::Scene room = roofOpeningRoom(4);
  const mc::Estimate u = mc::illuminance(room, {mc::SkyModel::Uniform, 10000, 0.2}, {1, 1, 0},
                                         {0, 1, 0}, 400000, 77);
  const mc::Estimate o = mc::illuminance(room, {mc::SkyModel::CieOvercast, 10000, 0.2}, {1, 1, 0},
                                         {0, 1, 0}, 400000, 78);
  report("roof opening off axis, uniform", u, 279.89);
  report("roof opening off axis, overcast", o, 346.68);
  CHECK(std::fabs(u.mean - 279.89) < 4 * u.standard_error);
  CHECK(std::fabs(o.mean - 346.68) < 4 * o.standard_error);
}

TEST_CASE("mc tracer: a closed Lambertian box with one luminous face obeys the energy balance") {
  // Any closed enclosure of uniform reflectance rho lit by flux phi has the area-average
  // irradiance phi / (A (1 - rho)): each unit of flux is absorbed once in the
  // end, after 1 / (1 - rho) arrivals on average. The luminous face reflects too, so rho is
  // uniform over the whole box. Not a cube, so the reflected light is far from uniform.
  const double lx = 3, ly = 2, lz = 4;
  const double area = 2 * (lx * ly + ly * lz + lx * lz);
  const double m = 1000;  // lm/m2 from the ceiling
  for (double rho : {0.0, 0.5, 0.8}) {
    CAPTURE(rho);
    mc::Scene box;
    auto face = [&](dvec3 o, dvec3 u, dvec3 v, bool luminous) {
      mc::Quad q;
      q.origin = o;
      q.u = u;
      q.v = v;
      q.reflectance = rho;
      if (luminous) {
        q.kind = mc::Kind::Luminous;
        q.exitance = m;
      }
      box.add(q);
    };
    const dvec3 X(lx, 0, 0), Y(0, ly, 0), Z(0, 0, lz), lo(0);
    face(lo, Z, X, false);      // floor, facing up
    face(lo + Y, X, Z, true);   // ceiling, facing down
    face(lo, Y, Z, false);
    face(lo + X, Z, Y, false);
    face(lo, X, Y, false);
    face(lo + Z, Y, X, false);
    const double expected = m * lx * lz / (area * (1 - rho));
    const mc::Estimate e = mc::averageIrradiance(box, {}, 400000, 1000 + uint64_t(rho * 10));
    report(rho == 0 ? "closed box, rho 0" : rho == 0.5 ? "closed box, rho 0.5" : "closed box, rho 0.8",
           e, expected);
    CHECK(e.relativeError() < 0.01);
    CHECK(std::fabs(e.mean - expected) < 4 * e.standard_error);
  }
}

TEST_CASE("mc tracer: diffuse light through glass takes the hemispherical transmittance") {
  // A horizontal point 1 m under a 200 x 200 m pane under a uniform sky sees the sky through
  // the glass at every angle, weighted by cos: E / E_h is the pane's hemispherical transmittance,
  // 0.8056 for n = 1.52, Tn = 0.88 (the Fresnel pane, integrated), not its normal transmittance
  // 0.88. The part of the hemisphere the pane misses (beyond 89.4 degrees) carries ~1e-4 of the
  // light and almost none of it passes such glass.
  const mc::Pane pane(0.88, 1.52);
  mc::Scene s;
  mc::Quad q;
  q.origin = {-100, 1, -100};
  q.u = {200, 0, 0};
  q.v = {0, 0, 200};
  q.kind = mc::Kind::Window;
  q.pane = &pane;
  s.add(q);
  const mc::Estimate e =
      mc::illuminance(s, {mc::SkyModel::Uniform, 10000, 0.2}, {0, 0, 0}, {0, 1, 0}, 200000, 5);
  report("under a wide pane, uniform sky", e, 8056);
  CHECK(e.relativeError() < 0.005);
  CHECK(std::fabs(e.mean - 8056) < 4 * e.standard_error + 0.5);
}

TEST_CASE("mc tracer: a vertical plane in the open sees half the sky and half the ground") {
  // Nothing around: E_v = E_h/2 (uniform) or 0.39618 E_h (Moon and Spencer 1942) from the sky,
  // plus rho_g E_h / 2 from a Lambertian ground of luminance rho_g E_h / pi.
  const mc::Scene empty;
  const double rho_g = 0.2;
  const mc::Estimate u = mc::illuminance(empty, {mc::SkyModel::Uniform, 10000, rho_g}, {0, 0, 0},
                                         {1, 0, 0}, 200000, 11);
  const mc::Estimate o = mc::illuminance(empty, {mc::SkyModel::CieOvercast, 10000, rho_g},
                                         {0, 0, 0}, {0, 0, -1}, 200000, 12);
  report("vertical, open field, uniform", u, 5000 + 1000);
  report("vertical, open field, overcast", o, 3961.8 + 1000);
  CHECK(std::fabs(u.mean - 6000) < 4 * u.standard_error);
  CHECK(std::fabs(o.mean - 4961.8) < 4 * o.standard_error + 0.5);
  CHECK(u.relativeError() < 0.01);
  // Facing up the ground is out of view: exactly E_h for either sky, whatever rho_g.
  const mc::Estimate up = mc::illuminance(empty, {mc::SkyModel::CieOvercast, 10000, 0.9}, {0, 0, 0},
                                          {0, 1, 0}, 200000, 13);
  CHECK(std::fabs(up.mean - 10000) < 4 * up.standard_error);
}
