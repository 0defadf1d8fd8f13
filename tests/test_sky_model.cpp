// Sky luminance distributions (docs/validation.md, Sky models): the colour-science vectors, the
// ISO 15469 Dv/Lz and IES RP-21 K tables, and the closed forms. horizontalIntegral() is checked
// against an independent, much finer quadrature written here in coordinates centred on the sun.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "core/error.h"
#include "sky/sky_model.h"
#include "validation_log.h"

using namespace dayflux::sky;

namespace {
const dayflux::test::ValidationCase kCieTable{
    "Sky models", "CIE general skies: horizontal illuminance over zenith luminance",
    "Dv/Lz of all 15 CIE standard general sky types at sun altitudes 0-90 degrees, by the code's quadrature of the sky",
    "ISO 15469:2004 / CIE S 011/E:2003 published table, to three decimals"};
const dayflux::test::ValidationCase kOvercast{
    "Sky models", "Moon and Spencer overcast sky",
    "the horizontal illuminance over zenith luminance of the traditional CIE overcast sky",
    "the closed form 7 pi / 9 (Moon and Spencer 1942)"};
}  // namespace

namespace {

std::vector<double> gaussNodes(int n, std::vector<double>& weights) {
  std::vector<double> x(n);
  weights.resize(n);
  for (int i = 0; i < n; ++i) {
    double z = std::cos(kPi * (i + 0.75) / (n + 0.5)), dp = 1;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-16) break;
    }
    x[i] = z;
    weights[i] = 2 / ((1 - z * z) * dp * dp);
  }
  return x;
}

// Composite Gauss-Legendre of g over sorted breakpoints.
double composite(const std::vector<double>& breaks, int n, const std::function<double(double)>& g) {
  std::vector<double> w;
  const std::vector<double> x = gaussNodes(n, w);
  double sum = 0;
  for (size_t p = 0; p + 1 < breaks.size(); ++p) {
    const double mid = 0.5 * (breaks[p] + breaks[p + 1]), half = 0.5 * (breaks[p + 1] - breaks[p]);
    if (half <= 0) continue;
    for (int i = 0; i < n; ++i) sum += half * w[i] * g(mid + half * x[i]);
  }
  return sum;
}

std::vector<double> sorted(std::vector<double> b, double lo, double hi) {
  b.erase(std::remove_if(b.begin(), b.end(), [&](double v) { return v < lo || v > hi; }), b.end());
  std::sort(b.begin(), b.end());
  return b;
}

// Reference: integral of lum(d) cos z over the upper hemisphere in polar coordinates (chi, psi)
// about the sun, where the circumsolar cusp is smooth. Along each direction psi the great
// circle from the sun meets the horizon at chi_max(psi) = pi/2 + atan2(cos as cos psi, sin as);
// the chi panels are graded towards it (the gradation's essential singularity; towards chi = 0
// too for a sun on the horizon), the psi panels
// towards psi = +-pi/2, where chi_max turns fast for a low sun. The whole circle of psi is
// integrated: no symmetry is assumed.
double referenceHorizontal(const std::function<double(const Enu&)>& lum, double sun_alt,
                           double sun_az) {
  const Enu s = enuFromAltAz(sun_alt, sun_az);
  const Enu e1 = enuFromAltAz(sun_alt + kPi / 2, sun_az);  // towards the zenith
  const Enu e2 = glm::cross(e1, s);
  std::vector<double> psi_breaks = {-kPi, kPi};
  // chi_max turns over a width of about tan(sun altitude) there; for a sun on the horizon the
  // integrand has a kink, so the panels shrink to 1e-8.
  const double finest = std::max(1e-8, 0.03 * std::tan(sun_alt));
  for (double c : {-kPi / 2, kPi / 2}) {
    psi_breaks.push_back(c);
    for (double h = 0.5; h > finest; h *= 0.25) {
      psi_breaks.push_back(c - h);
      psi_breaks.push_back(c + h);
    }
  }
  for (int i = 1; i < 12; ++i) psi_breaks.push_back(-kPi + 2 * kPi * i / 12);
  psi_breaks = sorted(psi_breaks, -kPi, kPi);
  const int n = 12;
  return composite(psi_breaks, n, [&](double psi) {
    const double chi_max =
        kPi / 2 + std::atan2(std::cos(sun_alt) * std::cos(psi), std::sin(sun_alt));
    if (chi_max <= 0) return 0.0;
    const Enu t = std::cos(psi) * e1 + std::sin(psi) * e2;
    std::vector<double> chi_breaks = {0, chi_max};
    for (int k = 1; k <= 8; ++k) {
      chi_breaks.push_back(chi_max * (1 - std::pow(0.25, k)));
      // With the sun on or near the horizon, the horizon also passes (near) chi = 0.
      if (sun_alt < 0.05) chi_breaks.push_back(chi_max * std::pow(0.25, k));
    }
    for (int k = 1; k < 4; ++k) chi_breaks.push_back(chi_max * k / 8);
    chi_breaks = sorted(chi_breaks, 0, chi_max);
    return composite(chi_breaks, n, [&](double chi) {
      const Enu d = std::cos(chi) * s + std::sin(chi) * t;
      return lum(d) * std::max(d.z, 0.0) * std::sin(chi);
    });
  });
}

double referenceHorizontal(const SkyModel& m, double sun_alt, double sun_az) {
  return referenceHorizontal([&](const Enu& d) { return m.relativeLuminance(d); }, sun_alt, sun_az);
}

// Illuminance on a vertical plane facing `facing` (compass), sky only, for luminances that do
// not depend on azimuth: altitude graded towards the horizon, azimuth over the facing half.
double verticalIlluminance(const std::function<double(const Enu&)>& lum, double facing) {
  std::vector<double> alt_breaks = {0, kPi / 2};
  for (double h = 0.5; h > 1e-6; h *= 0.25) alt_breaks.push_back(h);
  for (int i = 1; i < 4; ++i) alt_breaks.push_back(kPi / 2 * i / 4);
  alt_breaks = sorted(alt_breaks, 0, kPi / 2);
  const std::vector<double> az_breaks = {-kPi / 2, -kPi / 4, 0, kPi / 4, kPi / 2};
  return composite(alt_breaks, 12, [&](double alt) {
    return composite(az_breaks, 12, [&](double a) {
      const Enu d = enuFromAltAz(alt, facing + a);
      return lum(d) * std::cos(alt) * std::cos(a) * std::cos(alt);  // d.n, then d omega
    });
  });
}

double dvOverLz(const std::string& name, double sun_alt_deg, double sun_az_deg = 180) {
  const auto m = makeSkyModel(name, sun_alt_deg * kDeg, sun_az_deg * kDeg);
  return horizontalIntegral(*m) / m->relativeLuminance({0, 0, 1});
}

// Closed form for the azimuthally uniform CIE skies (c = e = 0):
// 2 pi int_0^1 (1 + a e^(b/mu)) mu dmu / phi(0) = 2 pi (1/2 + a E3(-b)) / (1 + a e^b),
// E3(x) = (e^-x (1 - x) + x^2 E1(x)) / 2, E1(x) = -Ei(-x).
double uniformCieDvLz(double a, double b) {
  const double x = -b;
  const double e1 = -std::expint(-x);
  const double e3 = 0.5 * (std::exp(-x) * (1 - x) + x * x * e1);
  return 2 * kPi * (0.5 + a * e3) / (1 + a * std::exp(b));
}

const std::vector<std::string> kAllNames = [] {
  std::vector<std::string> v = {"uniform",     "cie-overcast",        "cie-clear",
                                "iesna-clear", "iesna-partly-cloudy", "iesna-overcast"};
  for (int t = 1; t <= 15; ++t) v.push_back("cie:" + std::to_string(t));
  return v;
}();

}  // namespace

TEST_CASE("CIE general sky: colour-science vectors (ISO 15469 / CIE S 011)") {
  CHECK(cieGradation(cieSkyParameters(1), 1.0) == doctest::Approx(2.9863412).epsilon(1e-7).scale(0));
  const CieSkyParameters indic{0, 0, 10, -3, 0.45};
  CHECK(cieIndicatrix(indic, 30 * kDeg) == doctest::Approx(3.32646285329632).epsilon(1e-13).scale(0));

  // Element Z = 45 deg, A = 180 deg; sun Zs = 30 deg, As = 0.
  const Enu element = enuFromAltAz(45 * kDeg, 180 * kDeg);
  const auto t1 = makeSkyModel("cie:1", 60 * kDeg, 0);
  const auto t12 = makeSkyModel("cie:12", 60 * kDeg, 0);
  CHECK(t1->relativeLuminance(element) == doctest::Approx(0.83258464279644).epsilon(1e-12).scale(0));
  CHECK(t12->relativeLuminance(element) == doctest::Approx(0.45445243068520).epsilon(1e-12).scale(0));

  // Type 5 is uniform; type 1 at the horizon is 1 / phi(0).
  for (double sun_alt : {-10.0, 0.0, 20.0, 70.0, 90.0}) {
    const auto t5 = makeSkyModel("cie:5", sun_alt * kDeg, 1.0);
    const auto t1s = makeSkyModel("cie:1", sun_alt * kDeg, 1.0);
    for (double alt : {0.0, 10.0, 45.0, 89.0, 90.0})
      for (double az : {0.0, 57.0, 180.0, 300.0}) {
        CHECK(t5->relativeLuminance(enuFromAltAz(alt * kDeg, az * kDeg)) ==
              doctest::Approx(1.0).epsilon(1e-15).scale(0));
      }
    CHECK(t1s->relativeLuminance(enuFromAltAz(0, 2.0)) == doctest::Approx(0.334858).epsilon(2e-6).scale(0));
  }
  CHECK(cieGradation(cieSkyParameters(1), 0.0) == 1.0);
  CHECK(cieGradation(cieSkyParameters(12), -0.3) == 1.0);
}

TEST_CASE("CIE general sky: ISO parameter table, not the variants") {
  const CieSkyParameters& t7 = cieSkyParameters(7);
  CHECK(t7.e == 0.30);
  const CieSkyParameters& t12 = cieSkyParameters(12);
  CHECK(t12.a == -1.0);
  CHECK(t12.b == -0.32);
  CHECK(t12.c == 10);
  CHECK(t12.d == -3.0);
  CHECK(t12.e == 0.45);
  const CieSkyParameters& t15 = cieSkyParameters(15);
  CHECK(t15.c == 24);
  CHECK(t15.d == -2.8);
  CHECK_THROWS_AS(cieSkyParameters(0), dayflux::InternalError);
  CHECK_THROWS_AS(cieSkyParameters(16), dayflux::InternalError);
}

TEST_CASE("CIE general sky: Dv/Lz table for all 15 types (ISO 15469:2004)") {
  const double alts[7] = {0, 15, 30, 45, 60, 75, 90};
  const double table[15][7] = {
      {2.450, 2.450, 2.450, 2.450, 2.450, 2.450, 2.450},
      {2.691, 2.661, 2.557, 2.364, 2.086, 1.746, 1.380},
      {2.770, 2.770, 2.770, 2.770, 2.770, 2.770, 2.770},
      {3.071, 3.030, 2.890, 2.647, 2.315, 1.927, 1.520},
      {3.142, 3.142, 3.142, 3.142, 3.142, 3.142, 3.142},
      {3.510, 3.456, 3.278, 2.977, 2.584, 2.139, 1.683},
      {3.848, 3.902, 3.673, 3.143, 2.421, 1.671, 1.037},
      {4.238, 4.421, 4.123, 3.339, 2.328, 1.403, 0.743},
      {4.965, 4.865, 4.553, 4.059, 3.459, 2.827, 2.215},
      {5.535, 5.594, 5.145, 4.253, 3.170, 2.139, 1.316},
      {6.202, 6.452, 5.818, 4.485, 2.989, 1.747, 0.915},
      {6.956, 7.205, 6.394, 4.849, 3.191, 1.851, 0.967},
      {7.654, 8.073, 6.995, 4.983, 3.026, 1.631, 0.809},
      {8.747, 9.118, 7.708, 5.375, 3.217, 1.720, 0.851},
      {10.361, 10.338, 8.116, 5.271, 3.016, 1.593, 0.800},
  };
  for (int type = 1; type <= 15; ++type)
    for (int j = 0; j < 7; ++j) {
      CAPTURE(type);
      CAPTURE(alts[j]);
      const double v = dvOverLz("cie:" + std::to_string(type), alts[j]);
      CHECK_VALIDATION_ABS(kCieTable, "type " + std::to_string(type) + ", " + std::to_string(int(alts[j])) + " deg",
                           v, table[type - 1][j], 0.002);
    }
  // The sun's azimuth does not change the integral.
  for (double az : {0.0, 37.0, 90.0, 271.0})
    CHECK(dvOverLz("cie:13", 25, az) == doctest::Approx(dvOverLz("cie:13", 25, 180)).epsilon(1e-9).scale(0));
}

TEST_CASE("horizontalIntegral: closed forms") {
  CHECK(horizontalIntegral(*makeSkyModel("uniform", 0, 0)) == doctest::Approx(kPi).epsilon(1e-13).scale(0));
  // Moon & Spencer: E_h / Lz = 7 pi / 9 (Moon and Spencer 1942).
  for (const char* name : {"cie-overcast", "iesna-overcast"}) {
    const auto m = makeSkyModel(name, 0.3, 1);
    CHECK(m->relativeLuminance({0, 0, 1}) == doctest::Approx(1.0).epsilon(1e-15).scale(0));
    CHECK_VALIDATION(kOvercast, name, horizontalIntegral(*m), 7 * kPi / 9, 1e-13);
    CHECK(horizontalIntegral(*m) == doctest::Approx(2.443461).epsilon(3e-7).scale(0));
  }
  // Azimuthally uniform CIE types against the E3 closed form; type 1 = 2.4496, type 5 = pi.
  for (int type : {1, 3, 5}) {
    const CieSkyParameters& p = cieSkyParameters(type);
    CAPTURE(type);
    CHECK(dvOverLz("cie:" + std::to_string(type), 33) ==
          doctest::Approx(uniformCieDvLz(p.a, p.b)).epsilon(1e-9).scale(0));
  }
  CHECK(std::abs(dvOverLz("cie:1", 10) - 2.4496) <= 0.0001);  // exact 2.449541 (E3 form above)
  CHECK(dvOverLz("cie:5", 10) == doctest::Approx(kPi).epsilon(1e-13).scale(0));
}

TEST_CASE("horizontalIntegral: circumsolar peaks against a much finer quadrature") {
  // Better than 1e-5 is the contract; it reaches ~1e-9 (the reference's own accuracy for a sun
  // on the horizon is a few 1e-9).
  for (const char* name :
       {"cie:15", "cie:8", "cie:12", "cie:2", "cie-clear", "iesna-partly-cloudy"})
    for (double alt : {0.0, 0.3, 4.0, 30.0, 70.0, 89.7, 90.0}) {
      CAPTURE(name);
      CAPTURE(alt);
      const auto m = makeSkyModel(name, alt * kDeg, 200 * kDeg);
      const double ref = referenceHorizontal(*m, alt * kDeg, 200 * kDeg);
      CHECK(horizontalIntegral(*m) == doctest::Approx(ref).epsilon(1e-8).scale(0));
    }
}

TEST_CASE("Moon-Spencer and uniform: vertical illuminance (Moon and Spencer 1942)") {
  const auto ms = makeSkyModel("cie-overcast", 0, 0);
  const auto lum = [&](const Enu& d) { return ms->relativeLuminance(d); };
  for (double facing : {0.0, 90.0, 225.0}) {
    const double ev = verticalIlluminance(lum, facing * kDeg);
    CHECK(ev == doctest::Approx(kPi / 6 + 4.0 / 9).epsilon(1e-12).scale(0));
    CHECK(ev == doctest::Approx(0.968043).epsilon(6e-7).scale(0));
    CHECK(ev / horizontalIntegral(*ms) == doctest::Approx(0.39618).epsilon(1.3e-5).scale(0));
  }
  const auto u = makeSkyModel("uniform", 0, 0);
  CHECK(verticalIlluminance([&](const Enu& d) { return u->relativeLuminance(d); }, 1.0) ==
        doctest::Approx(kPi / 2).epsilon(1e-12).scale(0));
  // CIE type 1: E_v / Lz = 0.92883, E_v / E_h = 0.37918.
  const auto t1 = makeSkyModel("cie:1", 0.5, 0);
  const double ev1 = verticalIlluminance([&](const Enu& d) { return t1->relativeLuminance(d); }, 0);
  // (0.928823 to six digits, so the printed 0.92883 is 7e-6 high.)
  CHECK(std::abs(ev1 - 0.92883) <= 0.00001);
  CHECK(std::abs(ev1 / horizontalIntegral(*t1) - 0.37918) <= 0.000005);
}

TEST_CASE("CIE clear sky (Kittler 1967, CIE 1973)") {
  // The formula, written out here, for a few directions.
  const double sun_alt = 35 * kDeg, sun_az = 160 * kDeg;
  const auto clear = makeSkyModel("cie-clear", sun_alt, sun_az);
  const auto iesna = makeSkyModel("iesna-clear", sun_alt, sun_az);
  const Enu sun = enuFromAltAz(sun_alt, sun_az);
  const double zs = kPi / 2 - sun_alt;
  for (double alt : {0.0, 5.0, 35.0, 60.0, 90.0})
    for (double az : {0.0, 100.0, 160.0, 250.0}) {
      const Enu d = enuFromAltAz(alt * kDeg, az * kDeg);
      const double g = std::acos(std::clamp(glm::dot(d, sun), -1.0, 1.0));
      const double grad = alt == 0 ? 1.0 : 1 - std::exp(-0.32 / d.z);
      const double expected =
          (0.91 + 10 * std::exp(-3 * g) + 0.45 * std::cos(g) * std::cos(g)) * grad /
          ((0.91 + 10 * std::exp(-3 * zs) + 0.45 * std::cos(zs) * std::cos(zs)) *
           (1 - std::exp(-0.32)));
      CHECK(clear->relativeLuminance(d) == doctest::Approx(expected).epsilon(1e-12).scale(0));
      CHECK(iesna->relativeLuminance(d) == clear->relativeLuminance(d));
    }
  // Dv/Lz = 4.848 at 45 deg; E_h / (pi Lz) = 1.5434 by quadrature.
  CHECK(std::abs(dvOverLz("cie-clear", 45) - 4.848) <= 0.002);
  CHECK(std::abs(dvOverLz("cie-clear", 45) / kPi - 1.5434) <= 0.0001);
  // Numerically the general sky type 12 (Dv/Lz to 4 digits).
  for (double alt : {0.0, 15.0, 30.0, 45.0, 60.0, 75.0, 90.0}) {
    CAPTURE(alt);
    CHECK(std::abs(dvOverLz("cie-clear", alt) - dvOverLz("cie:12", alt)) <= 0.001);
  }
}

TEST_CASE("IESNA skies: K = pi / (Dv/Lz) tables (IES RP-21)") {
  const double k_clear[19] = {0.452, 0.440, 0.435, 0.436, 0.446, 0.464, 0.491, 0.530, 0.581, 0.648,
                              0.734, 0.844, 0.985, 1.165, 1.398, 1.698, 2.086, 2.591, 3.248};
  const double k_partly[19] = {0.632, 0.636, 0.644, 0.656, 0.672, 0.694, 0.723, 0.758, 0.802, 0.854,
                               0.916, 0.990, 1.076, 1.178, 1.296, 1.434, 1.595, 1.782, 2.002};
  for (int i = 0; i < 19; ++i) {
    const double alt = 5.0 * i;
    CAPTURE(alt);
    CHECK(std::abs(kPi / dvOverLz("iesna-clear", alt) - k_clear[i]) <= 0.002);
    CHECK(std::abs(kPi / dvOverLz("iesna-partly-cloudy", alt) - k_partly[i]) <= 0.002);
    CHECK(kPi / dvOverLz("iesna-overcast", alt) == doctest::Approx(9.0 / 7).epsilon(1e-12).scale(0));
  }
  // The partly cloudy formula, written out here.
  const double sun_alt = 50 * kDeg, sun_az = 120 * kDeg;
  const auto pc = makeSkyModel("iesna-partly-cloudy", sun_alt, sun_az);
  const Enu sun = enuFromAltAz(sun_alt, sun_az);
  const double zs = kPi / 2 - sun_alt;
  for (double alt : {1.0, 20.0, 50.0, 80.0})
    for (double az : {0.0, 120.0, 200.0}) {
      const Enu d = enuFromAltAz(alt * kDeg, az * kDeg);
      const double g = std::acos(std::clamp(glm::dot(d, sun), -1.0, 1.0));
      const double expected = (0.526 + 5 * std::exp(-1.5 * g)) * (1 - std::exp(-0.8 / d.z)) /
                              ((0.526 + 5 * std::exp(-1.5 * zs)) * (1 - std::exp(-0.8)));
      CHECK(pc->relativeLuminance(d) == doctest::Approx(expected).epsilon(1e-12).scale(0));
    }
}

TEST_CASE("Sky models are finite at the horizon and for any sun") {
  for (const std::string& name : kAllNames)
    for (double sun_alt : {-30.0, -0.5, 0.0, 0.001, 12.0, 60.0, 89.99, 90.0}) {
      CAPTURE(name);
      CAPTURE(sun_alt);
      const auto m = makeSkyModel(name, sun_alt * kDeg, 75 * kDeg);
      CHECK(m->name() == name);
      std::vector<Enu> dirs = {
          {0, 0, 1},         {1, 0, 0},
          {0, -1, 0},        {0.6, 0.8, 1e-300},
          {0.6, 0.8, 1e-12}, enuFromAltAz(std::max(sun_alt, 0.0) * kDeg, 75 * kDeg)};
      for (double az = 0; az < 360; az += 7.5) dirs.push_back(enuFromAltAz(0, az * kDeg));
      for (const Enu& d : dirs) {
        const double v = m->relativeLuminance(d);
        CHECK(std::isfinite(v));
        CHECK(v > 0);
      }
      const double h = horizontalIntegral(*m);
      CHECK(std::isfinite(h));
      CHECK(h > 0);
    }
}

TEST_CASE("A sun below the horizon gives the distribution of the sun on the horizon") {
  for (const char* name : {"cie:12", "cie-clear", "iesna-partly-cloudy", "cie:4"}) {
    const auto below = makeSkyModel(name, -8 * kDeg, 250 * kDeg);
    const auto horizon = makeSkyModel(name, 0, 250 * kDeg);
    for (double alt : {0.0, 10.0, 50.0, 90.0})
      for (double az : {0.0, 250.0, 70.0}) {
        const Enu d = enuFromAltAz(alt * kDeg, az * kDeg);
        CHECK(below->relativeLuminance(d) == horizon->relativeLuminance(d));
      }
    REQUIRE(below->sunDirection().has_value());
    CHECK(below->sunDirection()->z == 0.0);
  }
  CHECK_FALSE(makeSkyModel("cie:1", 0.5, 0)->sunDirection().has_value());
  CHECK_FALSE(makeSkyModel("cie-overcast", 0.5, 0)->sunDirection().has_value());
  CHECK(makeSkyModel("cie:9", 0.5, 0)->sunDirection().has_value());
}

TEST_CASE("Sky: scaled to the diffuse horizontal illuminance") {
  for (const char* name : {"cie-overcast", "cie:12", "cie:15", "iesna-partly-cloudy", "uniform"}) {
    CAPTURE(name);
    const double sun_alt = 28 * kDeg, sun_az = 140 * kDeg;
    const Sky sky(std::shared_ptr<const SkyModel>(makeSkyModel(name, sun_alt, sun_az)), 10000);
    CHECK(sky.diffuseHorizontal() == 10000);
    const double back =
        referenceHorizontal([&](const Enu& d) { return sky.luminance(d); }, sun_alt, sun_az);
    CHECK(back == doctest::Approx(10000).epsilon(1e-5).scale(0));
    CHECK(sky.zenithLuminance() == doctest::Approx(10000 / dvOverLz(name, 28, 140)).epsilon(1e-12).scale(0));
    CHECK(sky.luminance({0, 0.8, -0.6}) == 0);
    CHECK(sky.luminance({0, 0, 1}) == sky.zenithLuminance());
    CHECK(sky.model().name() == name);
  }
  const Sky overcast(std::shared_ptr<const SkyModel>(makeSkyModel("cie-overcast", 0, 0)), 10000);
  CHECK(overcast.zenithLuminance() == doctest::Approx(10000 / (7 * kPi / 9)).epsilon(1e-13).scale(0));
  const Sky uniform(std::shared_ptr<const SkyModel>(makeSkyModel("uniform", 0, 0)), kPi);
  CHECK(uniform.luminance(enuFromAltAz(0.3, 2)) == doctest::Approx(1.0).epsilon(1e-14).scale(0));
  CHECK_THROWS_AS(Sky(nullptr, 1000), dayflux::InternalError);
  CHECK_THROWS_AS(Sky(std::shared_ptr<const SkyModel>(makeSkyModel("uniform", 0, 0)), -1),
                  dayflux::InternalError);
}

TEST_CASE("makeSkyModel: names") {
  for (const std::string& name : kAllNames) CHECK(makeSkyModel(name, 0.5, 1.0)->name() == name);
  for (const std::string bad :
       {"cie:0", "cie:16", "cie:", "cie:x", "cie:05", "cie:+5", "cie:-1", "cie:5 ", "cie:1.5",
        "CIE:5", "cie", "", "overcast", "none", "cie-overcast ", "iesna"}) {
    CAPTURE(bad);
    CHECK_THROWS_AS(makeSkyModel(bad, 0.5, 1.0), dayflux::InputError);
    try {
      makeSkyModel(bad, 0.5, 1.0);
    } catch (const dayflux::InputError& e) {
      const std::string what = e.what();
      CHECK(what.rfind("option --sky: unknown sky '" + bad + "' (expected uniform, ", 0) == 0);
    }
  }
  try {
    makeSkyModel("perez", 0.5, 1.0);
    FAIL("perez made by name");
  } catch (const dayflux::InputError& e) {
    CHECK(std::string(e.what()) == "option --sky: perez is built from --dni/--dhi, not by name");
  }
}
