// Perez 1990 sky parameters / luminous efficacy and the Perez 1993 luminance model against the
// four worked examples computed from the published formulas as Radiance's gendaylit applies them
// (and the bins, conditioning and limits of Perez et al. 1990 and 1993, as gendaylit and gendaymtx
// implement them).
#include <doctest/doctest.h>

#include <cmath>

#include "sky/perez.h"
#include "sky/sky_model.h"

using namespace dayflux::sky;

#define CHECK_NEAR(a, b, tol)                                                                 \
  CHECK_MESSAGE(std::abs((a) - (b)) <= (tol), #a " = " << (a) << ", expected " << (b) << " +- " \
                                                       << (tol))

namespace {

struct Example {
  double dni, dhi, zenith_deg;
  int day;
  double dew_point;
  // expected (the worked examples), to the printed digits
  double m, e0, delta, epsilon;
  int bin;
  double a, b, c, d, e;
  double w, kd, kb;  // kb < 0: not printed (no direct irradiance)
  double evdh, evdn, lv_zenith, integral, lz;
  // Our own high-accuracy value of the integral (adaptive tanh-sinh quadrature in sun-centred
  // coordinates, 20 digits, written for this test independently of horizontalIntegral).
  double integral_ref;
};

// The worked examples: clearness bins 7, 1, 4 and 8.
const Example kExamples[] = {
    {600, 120, 40, 172, 11, 1.30368, 0.967443, 0.11829, 4.69219, 7, -0.96810, -0.21749, 15.49879,
     -3.91514, 0.61336, 2.0037, 134.851, 102.755, 16182, 61653, 0.52351, 2.42697, 3491,
     2.42695306},
    {0, 100, 60, 355, 5, 1.99276, 1.034118, 0.14097, 1.00000, 1, 0.83275, -0.60496, 0.50184,
     -0.41570, -0.02878, 1.3165, 120.091, -1, 12009, 0, 1.91668, 5.40726, 4257, 5.407238447},
    {300, 200, 50, 80, 10, 1.55255, 1.007900, 0.22537, 1.88662, 4, -1.04932, -0.58248, 13.58223,
     -3.21906, 0.15206, 1.8682, 124.578, 96.411, 24916, 28923, 0.77872, 4.22242, 4595,
     4.222403981},
    {850, 80, 30, 172, 15, 1.15361, 0.967443, 0.06978, 10.24369, 8, -0.99202, -0.21008, 22.27558,
     -6.06475, 1.31368, 2.6512, 135.199, 104.641, 10816, 88945, 0.57134, 2.16052, 2860,
     2.160512401},
};

}  // namespace

TEST_CASE("perez: worked examples (Perez 1990, 1993 as in gendaylit), every intermediate value") {
  for (const Example& x : kExamples) {
    CAPTURE(x.dni);
    CAPTURE(x.dhi);
    CAPTURE(x.zenith_deg);
    const PerezParameters p =
        perezFromIrradiance(x.dni, x.dhi, x.zenith_deg * kDeg, x.day, x.dew_point);
    CHECK_NEAR(p.air_mass, x.m, 5e-6);
    CHECK_NEAR(p.eccentricity, x.e0, 5e-7);
    CHECK_NEAR(p.delta, x.delta, 5e-6);
    CHECK_NEAR(p.epsilon, x.epsilon, 5e-6);
    CHECK(p.bin == x.bin);
    CHECK_NEAR(p.coefficients.a, x.a, 5e-6);
    CHECK_NEAR(p.coefficients.b, x.b, 5e-6);
    CHECK_NEAR(p.coefficients.c, x.c, 5e-6);
    CHECK_NEAR(p.coefficients.d, x.d, 5e-6);
    CHECK_NEAR(p.coefficients.e, x.e, 5e-6);
    CHECK_NEAR(p.precipitable_water, x.w, 5e-5);
    CHECK_NEAR(p.k_diffuse, x.kd, 5e-4);
    if (x.kb >= 0) CHECK_NEAR(p.k_direct, x.kb, 5e-4);
    CHECK_NEAR(p.diffuse_illuminance, x.evdh, 0.5);
    CHECK_NEAR(p.direct_illuminance, x.evdn, 0.5);
    CHECK_NEAR(p.lv_zenith, x.lv_zenith, 5e-6);
    CHECK_NEAR(p.zenith_luminance, x.lz, 0.5);

    // The integral through the shared quadrature, on a PerezSky with a sun azimuth of its own
    // (the integral does not depend on it).
    const PerezSky sky(p.coefficients, kPi / 2 - x.zenith_deg * kDeg, 1.234);
    const double integral = horizontalIntegral(sky);
    CHECK_NEAR(p.integral, integral, 1e-12);
    // The worked examples print 2.42697, 5.40726, 4.22242, 2.16052: their quadrature runs
    // 0.4..0.5e-5 (relative) high against ours and against the independent reference below, so the
    // printed values hold to 3e-5, the reference to 1e-6.
    CHECK_NEAR(integral, x.integral, 3e-5);
    CHECK_NEAR(integral, x.integral_ref, 1e-6);
    CHECK_NEAR(sky.relativeLuminance({0, 0, 1}), x.lv_zenith, 5e-6);
    // Lz = lv(zenith) E_vdh / integral, via the Sky scaling class.
    const Sky scaled(std::make_shared<PerezSky>(sky), p.diffuse_illuminance);
    CHECK_NEAR(scaled.zenithLuminance(), x.lz, 0.5);
  }
}

TEST_CASE("perez: worked examples' global efficacy and eq. 9 zenith luminance are consistent") {
  // No printed references: check the efficacy formulas of Perez et al. 1990 (Table 4) by hand
  // for example 1 (bin 7).
  const double z = 40 * kDeg;
  const PerezParameters p = perezFromIrradiance(600, 120, z, 172, 11);
  const double w = std::exp(0.07 * 11 - 0.075);
  const double kg = 78.63 + 1.47 * w + 4.93 * std::cos(z) - 11.37 * std::log(p.delta);
  CHECK_NEAR(p.k_global, kg, 1e-9);
  CHECK_NEAR(p.global_illuminance, kg * (120 + 600 * std::cos(z)), 1e-6);
  const double lz9 =
      120 * (28.39 - 9.67 * std::cos(z) + 151.58 * std::exp(-3 * z) - 69.39 * p.delta);
  CHECK_NEAR(p.zenith_luminance_efficacy, lz9, 1e-6);
}

TEST_CASE("perez: clearness bins, bin 7 explicitly (EnergyPlus #2619)") {
  CHECK(perezBin(1.0) == 1);
  CHECK(perezBin(1.0649) == 1);
  CHECK(perezBin(1.065) == 2);
  CHECK(perezBin(1.2299) == 2);
  CHECK(perezBin(1.23) == 3);
  CHECK(perezBin(1.5) == 4);
  CHECK(perezBin(1.95) == 5);
  CHECK(perezBin(2.8) == 6);
  CHECK(perezBin(4.4999) == 6);
  CHECK(perezBin(4.5) == 7);
  CHECK(perezBin(5.5) == 7);
  CHECK(perezBin(6.1999) == 7);
  CHECK(perezBin(6.2) == 8);
  CHECK(perezBin(11.9) == 8);
  CHECK(perezBin(50.0) == 8);
  CHECK(perezBin(0.999) == 1);

  // Bin 7's rows, not bin 6's or 8's, for an epsilon inside it: example 1 has epsilon 4.69.
  // The diffuse efficacy of bin 7 (141.88 + 1.90 W - 53.24 cos Z - 14.03 ln Delta) is 134.85;
  // bin 6's row would give 148.0 and bin 8's 135.3.
  const PerezEfficacy k7 = perezEfficacy(7, 2.0037, 40 * kDeg, 0.11829);
  CHECK_NEAR(k7.diffuse, 134.851, 5e-3);
  const PerezEfficacy k6 = perezEfficacy(6, 2.0037, 40 * kDeg, 0.11829);
  CHECK(std::abs(k6.diffuse - 134.851) > 1);
  const PerezEfficacy k8 = perezEfficacy(8, 2.0037, 40 * kDeg, 0.11829);
  CHECK(std::abs(k8.diffuse - 134.851) > 0.1);
  // An epsilon just under 6.2 is still bin 7 through the whole chain.
  const double z = 30 * kDeg;
  // Solve dni for epsilon = 6.1 at dhi = 100: (1 + dni/dhi + kz3) / (1 + kz3) = 6.1.
  const double kz3 = 1.041 * z * z * z;
  const double dni = (6.1 * (1 + kz3) - kz3 - 1) * 100;
  const PerezParameters p = perezFromIrradiance(dni, 100, z, 100, 11);
  CHECK_NEAR(p.epsilon, 6.1, 1e-9);
  CHECK(p.bin == 7);
  CHECK_NEAR(p.coefficients.a, -1.0 + 0.0211 * z + p.delta * (0.5025 - 0.5119 * z), 1e-12);
}

TEST_CASE("perez: bin 1 uses the special forms for c and d") {
  const double z = 60 * kDeg, delta = 0.14097;
  const PerezCoefficients k = perezCoefficients(1, z, delta);
  CHECK_NEAR(k.c, std::exp(std::pow(delta * (2.8 + 0.6004 * z), 1.2375)) - 1.0, 1e-12);
  CHECK_NEAR(k.d, -std::exp(delta * (1.8734 + 0.6297 * z)) + 0.9738 + delta * 0.2809, 1e-12);
  // and the linear form for a, b, e
  CHECK_NEAR(k.a, 1.3525 - 0.2576 * z + delta * (-0.2690 - 1.4366 * z), 1e-12);
  CHECK_NEAR(k.e, 0.0356 - 0.1246 * z + delta * (-0.5718 + 0.9938 * z), 1e-12);
}

TEST_CASE("perez: Radiance's brightness conditioning and range") {
  // Raised to 0.2 strictly inside 1.065 < epsilon < 2.8 ...
  CHECK(perezModelBrightness(1.5, 0.1) == 0.2);
  CHECK(perezModelBrightness(1.07, 0.05) == 0.2);
  CHECK(perezModelBrightness(2.79, 0.19) == 0.2);
  CHECK(perezModelBrightness(1.5, 0.3) == 0.3);
  // ... not at the edges, nor in bins 1, 6..8
  CHECK(perezModelBrightness(1.065, 0.1) == 0.1);
  CHECK(perezModelBrightness(2.8, 0.1) == 0.1);
  CHECK(perezModelBrightness(1.0, 0.1) == 0.1);
  CHECK(perezModelBrightness(4.7, 0.11829) == 0.11829);
  // gendaylit's range [0.01, 0.6]
  CHECK(perezModelBrightness(4.7, 0.001) == 0.01);
  CHECK(perezModelBrightness(1.0, 0.9) == 0.6);

  // In the chain: an intermediate sky of low brightness has its coefficients at Delta = 0.2 while
  // the efficacy keeps the computed Delta.
  const double z = 45 * kDeg;
  const PerezParameters p = perezFromIrradiance(100, 60, z, 172, 11);
  CHECK(p.bin >= 2);
  CHECK(p.bin <= 5);
  CHECK(p.delta < 0.2);
  CHECK(p.delta_model == 0.2);
  const PerezCoefficients k = perezCoefficients(p.bin, z, 0.2);
  CHECK(p.coefficients.a == k.a);
  CHECK(p.coefficients.e == k.e);
  const PerezEfficacy eff = perezEfficacy(p.bin, p.precipitable_water, z, p.delta);
  CHECK(p.k_diffuse == eff.diffuse);
}

TEST_CASE("perez: sky parameter formulas of Perez et al. 1990") {
  // Kasten 1966 at the zenith and the horizon
  CHECK_NEAR(kastenAirMass(0), 1 / (1 + 0.15 * std::pow(93.885, -1.253)), 1e-12);
  CHECK(std::isfinite(kastenAirMass(kPi / 2)));
  CHECK_NEAR(kastenAirMass(kPi / 2), 1 / (0.15 * std::pow(3.885, -1.253)), 1e-9);
  // E0 on Jan 1 (day angle 0)
  CHECK_NEAR(spencerEccentricity(1), 1.00011 + 0.034221 + 0.000719, 1e-12);
  CHECK_NEAR(precipitableWater(11), 2.0037, 5e-5);
  CHECK_NEAR(precipitableWater(0), std::exp(-0.075), 1e-12);
  // epsilon = 1 without direct irradiance, whatever the sun
  CHECK_NEAR(perezClearness(0, 150, 1.1), 1.0, 1e-15);
  // no date: the mean Sun-Earth distance
  const PerezParameters p = perezFromIrradiance(600, 120, 40 * kDeg, 0, 11);
  CHECK(p.eccentricity == 1.0);
  CHECK_NEAR(p.delta, 120 * p.air_mass / 1367, 1e-12);
}

TEST_CASE("perez: direct efficacy never negative") {
  // Bin 1, sun 1 deg above the horizon: 57.20 - 4.55 W - 2.98 exp(5.73 Z - 5) + 117.12 Delta < 0.
  const PerezEfficacy k = perezEfficacy(1, 2.0, 89 * kDeg, 0.1);
  CHECK(k.direct == 0.0);
}

TEST_CASE("perez: PerezSky is finite and non-negative to the horizon and below") {
  const PerezParameters p = perezFromIrradiance(600, 120, 40 * kDeg, 172, 11);
  const double sun_alt = 50 * kDeg, sun_az = 200 * kDeg;
  const PerezSky sky(p.coefficients, sun_alt, sun_az);
  CHECK(sky.name() == "perez");
  REQUIRE(sky.sunDirection().has_value());
  const Enu s = *sky.sunDirection();
  const Enu expect = enuFromAltAz(sun_alt, sun_az);
  CHECK_NEAR(s.x, expect.x, 1e-15);
  CHECK_NEAR(s.y, expect.y, 1e-15);
  CHECK_NEAR(s.z, expect.z, 1e-15);

  for (int i = 0; i < 360; i += 5) {
    const double az = i * kDeg;
    const Enu horizon{std::sin(az), std::cos(az), 0.0};
    const double lh = sky.relativeLuminance(horizon);
    CHECK(std::isfinite(lh));
    CHECK(lh >= 0);
    // cos zeta is taken no lower than 0.01 (perezlum.cal): at the horizon the value is that of
    // cos zeta = 0.01 at the same angle to the sun.
    const double gamma = std::acos(glm::dot(horizon, s));
    CHECK_NEAR(lh, perezRelativeLuminance(p.coefficients, 0.01, gamma), 1e-12 * (1 + lh));
    const Enu below = glm::normalize(Enu{std::sin(az), std::cos(az), -0.2});
    CHECK(std::isfinite(sky.relativeLuminance(below)));
  }
  // Towards the sun the circumsolar term peaks: 1 + c + e at gamma = 0.
  const auto& k = p.coefficients;
  CHECK_NEAR(sky.relativeLuminance(s),
             (1 + k.a * std::exp(k.b / std::sin(sun_alt))) * (1 + k.c + k.e), 1e-9);
}

TEST_CASE("perez: negative fitted luminance is returned as zero") {
  // Bin 6 at Delta 0.05, Z = 20 deg: a = -1.069, b = -0.032, so the gradation is negative at
  // the zenith (Perez, Seals and Michalsky 1993, Table 1, evaluated directly).
  const PerezCoefficients k = perezCoefficients(6, 20 * kDeg, 0.05);
  CHECK(1 + k.a * std::exp(k.b) < 0);
  CHECK(perezRelativeLuminance(k, 1.0, 20 * kDeg) == 0.0);
}

TEST_CASE("perez: sun at the zenith") {
  const PerezParameters p = perezFromIrradiance(800, 100, 0.0, 172, 11);
  CHECK(std::isfinite(p.integral));
  CHECK(p.integral > 0);
  const PerezSky sky(p.coefficients, kPi / 2, 0.0);
  const Enu s = *sky.sunDirection();
  CHECK(s.z == 1.0);
  CHECK(std::isfinite(p.zenith_luminance));
}
