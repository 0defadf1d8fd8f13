// Glazing optics against the Fresnel equations and Radiance's glass.c (docs/validation.md,
// Glazing; n = 1.52, Tn = 0.88 unless stated).
#include <doctest/doctest.h>

#include <cmath>
#include <initializer_list>
#include <limits>
#include <numbers>

#include "core/error.h"
#include "daylight/glazing.h"
#include "validation_log.h"

using namespace dayflux;

namespace {
const dayflux::test::ValidationCase kPane{
    "Glazing", "single-pane transmittance against angle",
    "the transmittance of a 1.52-index pane of normal transmittance 0.88 from 0 to 89 degrees, exact Fresnel and Schlick's approximation",
    "the table of the Fresnel equations for a pane with internal absorption (tau_n = 0.958415), to four decimals"};
}  // namespace

namespace {

double cosDeg(double deg) { return std::cos(deg * std::numbers::pi / 180.0); }

Glazing glass(double tn, FresnelModel model = FresnelModel::Exact, double ior = 1.52) {
  Glazing g;
  g.normal_transmittance = tn;
  g.ior = ior;
  g.model = model;
  return g;
}

// One row of the Fresnel pane table (n = 1.52, Tn = 0.88, tau_n = 0.958415), as printed.
struct Row {
  double deg, rs, rp, r_exact, r_schlick, t_exact;
  double r_pane;  // not asserted: the pane reflectance is not part of the API
  double t_rel, t_schlick, t_clear, t_clear_schlick;
};

constexpr Row kTable[] = {
    {0, 0.0426, 0.0426, 0.0426, 0.0426, 0.8800, 0.0785, 1.0000, 0.8800, 0.9183, 0.9183},
    {10, 0.0443, 0.0409, 0.0426, 0.0426, 0.8797, 0.0785, 0.9997, 0.8798, 0.9183, 0.9183},
    {20, 0.0500, 0.0357, 0.0429, 0.0426, 0.8786, 0.0788, 0.9984, 0.8790, 0.9179, 0.9183},
    {30, 0.0612, 0.0271, 0.0441, 0.0426, 0.8755, 0.0806, 0.9949, 0.8777, 0.9160, 0.9182},
    {40, 0.0814, 0.0156, 0.0485, 0.0433, 0.8676, 0.0868, 0.9859, 0.8749, 0.9095, 0.9171},
    {45, 0.0967, 0.0094, 0.0530, 0.0446, 0.8599, 0.0934, 0.9772, 0.8715, 0.9025, 0.9145},
    {50, 0.1174, 0.0038, 0.0606, 0.0481, 0.8479, 0.1043, 0.9635, 0.8644, 0.8912, 0.9081},
    {60, 0.1834, 0.0015, 0.0925, 0.0725, 0.7999, 0.1500, 0.9089, 0.8208, 0.8435, 0.8648},
    {70, 0.3079, 0.0415, 0.1747, 0.1607, 0.6839, 0.2642, 0.7771, 0.6833, 0.7247, 0.7232},
    {75, 0.4079, 0.1056, 0.2567, 0.2567, 0.5774, 0.3702, 0.6561, 0.5557, 0.6148, 0.5914},
    {80, 0.5464, 0.2355, 0.3909, 0.4115, 0.4235, 0.5243, 0.4813, 0.3860, 0.4560, 0.4169},
    {85, 0.7377, 0.4922, 0.6149, 0.6494, 0.2189, 0.7315, 0.2487, 0.1864, 0.2456, 0.2125},
};

constexpr double kTable4 = 0.00006;  // four printed digits, plus a little

// Radiance glass.c's conversion for n = 1.52, with its printed constants.
double radianceTn(double t) {
  return (std::sqrt(0.8402528435 + 0.0072522239 * t * t) - 0.9166530661) / (0.0036261119 * t);
}

}  // namespace

TEST_CASE("glazing: normal reflectance and the non-absorbing limit for n = 1.52") {
  CHECK(std::abs(normalReflectance(1.52) - 0.042580) < 5e-7);
  // The constants of the Radiance closed form are (1 - R0)^2 and 2 R0^2.
  const double r0 = normalReflectance(1.52);
  CHECK(std::abs((1 - r0) * (1 - r0) - 0.9166530661) < 1e-9);
  CHECK(std::abs(2 * r0 * r0 - 0.0036261119) < 1e-9);
  CHECK(std::abs(maxNormalTransmittance(1.52) - 0.918318) < 5e-7);
  CHECK(normalReflectance(1.0) == 0.0);
  CHECK(maxNormalTransmittance(1.0) == 1.0);
}

TEST_CASE("glazing: internal transmittance matches Radiance's tn") {
  CHECK(std::abs(internalTransmittance(0.88, 1.52) - 0.958415) < 5e-7);
  // The closed form cancels (sqrt(...) - 0.9166...) and divides by T, so its 10-digit constants
  // limit it to a few 1e-7 at T = 0.05 and about 2e-9 at T = 0.88.
  for (double t : {0.05, 0.2, 0.5, 0.7, 0.9}) {
    CAPTURE(t);
    CHECK(std::abs(internalTransmittance(t, 1.52) - radianceTn(t)) < 1e-6);
  }
  CHECK(std::abs(internalTransmittance(0.88, 1.52) - radianceTn(0.88)) < 1e-8);
  // tau_n solves R0^2 T tau^2 + (1 - R0)^2 tau - T = 0 for other indices too.
  for (double n : {1.0, 1.33, 1.5, 1.7, 2.4}) {
    const double r0 = normalReflectance(n);
    for (double frac : {0.0, 0.1, 0.6, 0.95}) {
      const double t = frac * maxNormalTransmittance(n);
      const double tau = internalTransmittance(t, n);
      CAPTURE(n);
      CAPTURE(t);
      CHECK(tau >= 0.0);
      CHECK(tau <= 1.0);
      CHECK(std::abs(r0 * r0 * t * tau * tau + (1 - r0) * (1 - r0) * tau - t) < 1e-14);
    }
  }
  CHECK(internalTransmittance(0.0, 1.52) == 0.0);
  CHECK(internalTransmittance(0.6, 1.0) == doctest::Approx(0.6).scale(0));
  // A clear pane: tau 1 to rounding, never a rounding step above.
  for (double n : {1.0, 1.33, 1.52, 2.0, 3.0}) {
    CAPTURE(n);
    const double tau = internalTransmittance(maxNormalTransmittance(n), n);
    CHECK(tau <= 1.0);
    CHECK(tau > 1.0 - 1e-15);
  }
}

TEST_CASE("glazing: preconditions are checked") {
  CHECK_THROWS_AS(internalTransmittance(0.93, 1.52), InternalError);  // above 0.918318
  CHECK_THROWS_AS(internalTransmittance(-0.1, 1.52), InternalError);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(internalTransmittance(nan, 1.52), InternalError);
  CHECK_THROWS_AS(internalTransmittance(0.5, 0.9), InternalError);
  CHECK_THROWS_AS(normalReflectance(std::numeric_limits<double>::infinity()), InternalError);
  CHECK_THROWS_AS(transmittance(glass(1.0), 0.5), InternalError);
  CHECK_NOTHROW(transmittance(glass(maxNormalTransmittance(1.52)), 0.5));
}

TEST_CASE("glazing: single-interface reflectances, Fresnel pane table") {
  for (const Row& row : kTable) {
    CAPTURE(row.deg);
    const FresnelReflectance r = fresnelReflectance(cosDeg(row.deg), 1.52);
    CHECK(std::abs(r.s - row.rs) < kTable4);
    CHECK(std::abs(r.p - row.rp) < kTable4);
    CHECK(std::abs(r.unpolarised() - row.r_exact) < kTable4);
    CHECK(std::abs(schlickReflectance(cosDeg(row.deg), 1.52) - row.r_schlick) < kTable4);
  }
  const FresnelReflectance normal = fresnelReflectance(1.0, 1.52);
  CHECK(std::abs(normal.s - 0.042580) < 5e-7);
  CHECK(std::abs(normal.p - 0.042580) < 5e-7);
  const FresnelReflectance grazing = fresnelReflectance(0.0, 1.52);
  CHECK(grazing.s == doctest::Approx(1.0).scale(0));
  CHECK(grazing.p == doctest::Approx(1.0).scale(0));
  CHECK(schlickReflectance(0.0, 1.52) == doctest::Approx(1.0).scale(0));
  // Brewster's angle, atan(n): r_p vanishes.
  CHECK(fresnelReflectance(std::cos(std::atan(1.52)), 1.52).p < 1e-15);
}

TEST_CASE("glazing: pane transmittance, Fresnel pane table's exact and Schlick columns") {
  const Glazing exact = glass(0.88);
  const Glazing schlick = glass(0.88, FresnelModel::Schlick);
  for (const Row& row : kTable) {
    CAPTURE(row.deg);
    const double c = cosDeg(row.deg);
    const double te = transmittance(exact, c);
    CHECK_VALIDATION_ABS(kPane, "exact, " + std::to_string(int(row.deg)) + " deg", te, row.t_exact, kTable4);
    CHECK(std::abs(te / 0.88 - row.t_rel) < kTable4);
    CHECK_VALIDATION_ABS(kPane, "Schlick, " + std::to_string(int(row.deg)) + " deg", transmittance(schlick, c),
                         row.t_schlick, kTable4);
    // Schlick-in-the-pane is usually bounded against the physics by about 0.035, but the table
    // itself puts 80 degrees 0.0375 apart (0.3860 vs 0.4235); 0.04 covers the table.
    CHECK(std::abs(transmittance(schlick, c) - row.t_exact) < 0.04);
  }
  // The values at 60 degrees.
  CHECK(std::abs(transmittance(exact, 0.5) - 0.7999) < kTable4);
  CHECK(std::abs(transmittance(schlick, 0.5) - 0.8208) < kTable4);
}

TEST_CASE("glazing: non-absorbing pane, Fresnel pane table's no-absorption columns") {
  const double t_max = maxNormalTransmittance(1.52);
  const Glazing exact = glass(t_max);
  const Glazing schlick = glass(t_max, FresnelModel::Schlick);
  CHECK(std::abs(transmittance(exact, 1.0) - 0.918318) < 5e-7);
  CHECK(std::abs(transmittance(schlick, 1.0) - 0.918318) < 5e-7);
  for (const Row& row : kTable) {
    CAPTURE(row.deg);
    const double c = cosDeg(row.deg);
    CHECK(std::abs(transmittance(exact, c) - row.t_clear) < kTable4);
    CHECK(std::abs(transmittance(schlick, c) - row.t_clear_schlick) < kTable4);
    // The non-absorbing pane's closed form: T_x = (1 - r_x)/(1 + r_x).
    const FresnelReflectance r = fresnelReflectance(c, 1.52);
    const double closed = 0.5 * ((1 - r.s) / (1 + r.s) + (1 - r.p) / (1 + r.p));
    CHECK(std::abs(transmittance(exact, c) - closed) < 1e-12);
  }
}

TEST_CASE("glazing: hemispherical transmittance") {
  CHECK(std::abs(diffuseTransmittance(glass(0.88)) - 0.8056) < 0.0005);
  CHECK(std::abs(diffuseTransmittance(glass(0.88, FresnelModel::Schlick)) - 0.8109) < 0.0005);
  CHECK(std::abs(diffuseTransmittance(glass(maxNormalTransmittance(1.52))) - 0.8464) < 0.0005);
  // A pane without interfaces or absorption passes everything: integral of 2 sin cos is 1.
  CHECK(diffuseTransmittance(glass(1.0, FresnelModel::Exact, 1.0)) ==
        doctest::Approx(1.0).epsilon(1e-9).scale(0));
  CHECK(diffuseTransmittance(glass(0.0)) == 0.0);
}

TEST_CASE("glazing: normal incidence reproduces Tn exactly") {
  for (FresnelModel model : {FresnelModel::Exact, FresnelModel::Schlick}) {
    for (double n : {1.0, 1.2, 1.33, 1.52, 1.7, 2.0, 2.6}) {
      for (double frac : {0.0, 1e-6, 0.01, 0.3, 0.7, 0.9582, 0.999, 1.0}) {
        const double t = frac * maxNormalTransmittance(n);
        CAPTURE(n);
        CAPTURE(t);
        CHECK(std::abs(transmittance(glass(t, model, n), 1.0) - t) < 1e-12);
      }
    }
  }
}

TEST_CASE("glazing: grazing incidence, clamping and finiteness") {
  const double tiny = std::numeric_limits<double>::denorm_min();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (FresnelModel model : {FresnelModel::Exact, FresnelModel::Schlick}) {
    for (double n : {1.0, 1.52, 2.4}) {
      for (double t : {0.0, 0.5 * maxNormalTransmittance(n), maxNormalTransmittance(n)}) {
        const Glazing g = glass(t, model, n);
        CAPTURE(n);
        CAPTURE(t);
        CHECK(transmittance(g, 0.0) == 0.0);
        CHECK(transmittance(g, -0.3) == 0.0);
        CHECK(transmittance(g, nan) == 0.0);
        CHECK(transmittance(g, 1.7) == transmittance(g, 1.0));
        for (double c : {tiny, 1e-300, 1e-160, 1e-20, 1e-9, 1e-4}) {
          const double v = transmittance(g, c);
          CAPTURE(c);
          CHECK(std::isfinite(v));
          CHECK(v >= 0.0);
          CHECK(v <= t + 1e-15);
        }
      }
    }
  }
  // Away from n = 1 a clear pane still goes to 0 at grazing incidence (both faces reflect all).
  CHECK(transmittance(glass(maxNormalTransmittance(1.52)), 1e-9) < 1e-8);
  CHECK(transmittance(glass(maxNormalTransmittance(1.52), FresnelModel::Schlick), 1e-9) < 1e-8);
}

TEST_CASE("glazing: transmittance falls monotonically with incidence angle") {
  struct Case {
    FresnelModel model;
    double n;
  };
  // The exact model only up to glass-like indices: above about 2.4 the drop of r_p towards
  // Brewster's angle outweighs the rise of r_s, and the physical T rises a little first.
  const Case cases[] = {{FresnelModel::Exact, 1.0},   {FresnelModel::Exact, 1.33},
                        {FresnelModel::Exact, 1.52},  {FresnelModel::Exact, 2.0},
                        {FresnelModel::Schlick, 1.0}, {FresnelModel::Schlick, 1.52},
                        {FresnelModel::Schlick, 2.5}, {FresnelModel::Schlick, 4.0}};
  for (const Case& k : cases) {
    for (double frac : {0.01, 0.5, 0.958, 1.0}) {
      const Glazing g = glass(frac * maxNormalTransmittance(k.n), k.model, k.n);
      CAPTURE(k.n);
      CAPTURE(frac);
      CAPTURE(static_cast<int>(k.model));
      double previous = 0.0;
      int rises = 0;
      for (int i = 0; i <= 20000; ++i) {
        const double v = transmittance(g, i / 20000.0);
        if (v < previous - 1e-15) ++rises;  // scanning cos upwards, T must not drop
        previous = v;
      }
      CHECK(rises == 0);
    }
  }
}

TEST_CASE("glazing: opaque pane and the precomputed evaluator") {
  for (double c : {0.0, 0.1, 0.5, 1.0}) CHECK(transmittance(glass(0.0), c) == 0.0);
  Glazing g = glass(0.75, FresnelModel::Exact, 1.6);
  g.tint = {1.1, 0.95, 0.8};
  const GlazingTransmittance eval(g);
  for (int i = 0; i <= 100; ++i) {
    const double c = i / 100.0;
    CHECK(eval(c) == transmittance(g, c));
    const glm::dvec3 rgb = transmittanceRgb(g, c);
    CHECK(rgb.x == transmittance(g, c) * 1.1);
    CHECK(rgb.y == transmittance(g, c) * 0.95);
    CHECK(rgb.z == transmittance(g, c) * 0.8);
    CHECK(eval.rgb(c) == rgb);
  }
}

TEST_CASE("glazing: tint from a base colour") {
  auto photopic = [](const glm::dvec3& c) { return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z; };

  SUBCASE("grey is neutral at any level") {
    for (double v : {0.05, 0.5, 1.0, 3.0}) {
      const glm::dvec3 t = tintFrom(glm::dvec3(v), 0.88);
      CHECK(t.x == doctest::Approx(1.0).scale(0));
      CHECK(t.y == doctest::Approx(1.0).scale(0));
      CHECK(t.z == doctest::Approx(1.0).scale(0));
    }
  }
  SUBCASE("a mild tint keeps photopic value 1 and the colour's ratios") {
    const glm::dvec3 base{0.7, 0.9, 0.8};
    const glm::dvec3 t = tintFrom(base, 0.88);
    CHECK(photopic(t) == doctest::Approx(1.0).scale(0));
    CHECK(t.x / t.y == doctest::Approx(0.7 / 0.9).scale(0));
    CHECK(t.z / t.y == doctest::Approx(0.8 / 0.9).scale(0));
    CHECK(t.y == doctest::Approx(0.9 / (0.2126 * 0.7 + 0.7152 * 0.9 + 0.0722 * 0.8)).scale(0));
  }
  SUBCASE("a saturated colour is limited so no channel passes more than all") {
    const glm::dvec3 blue = tintFrom({0.1, 0.2, 1.0}, 0.88);
    CHECK(0.88 * blue.z == doctest::Approx(1.0).scale(0));
    CHECK(blue.x / blue.z == doctest::Approx(0.1).scale(0));
    CHECK(blue.y / blue.z == doctest::Approx(0.2).scale(0));
    CHECK(photopic(blue) < 1.0);
    const glm::dvec3 red = tintFrom({1.0, 0.0, 0.0}, 0.88);
    CHECK(red.x == doctest::Approx(1.0 / 0.88).scale(0));
    CHECK(red.y == 0.0);
    CHECK(red.z == 0.0);
    // The same colour with a low transmission factor needs no limiting.
    const glm::dvec3 dim = tintFrom({0.1, 0.2, 1.0}, 0.1);
    CHECK(photopic(dim) == doctest::Approx(1.0).scale(0));
  }
  SUBCASE("black or negative colours give no tint") {
    CHECK(tintFrom({0, 0, 0}, 0.88) == glm::dvec3(1.0));
    CHECK(tintFrom({-1, -2, -0.5}, 0.88) == glm::dvec3(1.0));
    const glm::dvec3 t = tintFrom({-0.5, 1.0, 1.0}, 0.5);
    CHECK(t.x == 0.0);
    CHECK(photopic(t) == doctest::Approx(1.0).scale(0));
  }
}
