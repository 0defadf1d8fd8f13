// NREL SPA against published vectors: the Golden worked example of Reda and Andreas (2004), as
// pvlib's tests print it, and further vectors from the test suites of pvlib and solposx. Every
// expected number below is quoted from those; none was produced by this implementation.
#include <doctest/doctest.h>

#include <cmath>
#include <initializer_list>

#include "sky/solar_position.h"
#include "validation_log.h"

using namespace dayflux::sky;

namespace {
const dayflux::test::ValidationCase kSpa{
    "Solar position", "NREL SPA, the published Golden case",
    "the topocentric zenith and azimuth, incidence and equation of time for Golden, Colorado, 2003-10-17 12:30:30 local time",
    "Reda and Andreas (2004), NREL/TP-560-34302, the worked example's printed values"};
}  // namespace

namespace {

// Half a unit in the d-th decimal: the tightest check a value printed to d decimals allows. The
// 1e-12 covers the last bits of the double arithmetic, not any disagreement.
double printed(int decimals) { return 0.5 * std::pow(10.0, -decimals) + 1e-12; }

#define CHECK_NEAR(value, expected, tol)                             \
  do {                                                               \
    INFO(#value " = " << (value) << ", expected " << (expected));    \
    CHECK(std::abs((value) - (expected)) <= (tol));                  \
  } while (0)

// The published SPA example: Golden, Colorado, 2003-10-17 12:30:30 MST.
SpaInput golden() {
  SpaInput in;
  in.year = 2003;
  in.month = 10;
  in.day = 17;
  in.hour = 12;
  in.minute = 30;
  in.second = 30;
  in.timezone = -7;
  in.latitude = 39.742476;
  in.longitude = -105.1786;
  in.elevation = 1830.14;
  in.pressure = 820;
  in.temperature = 11;
  in.delta_t = 67;
  in.atmos_refract = 0.5667;
  in.slope = 30;
  in.azm_rotation = -10;
  return in;
}

// The solposx vectors: UTC, sea level, 1013.25 mbar, 12 deg C, delta T 67 s.
SpaInput solposx(int month, int day, int hour, int minute, double lat) {
  SpaInput in;
  in.year = 2020;
  in.month = month;
  in.day = day;
  in.hour = hour;
  in.minute = minute;
  in.second = 0;
  in.timezone = 0;
  in.latitude = lat;
  in.longitude = 10;
  in.elevation = 0;
  in.pressure = 1013.25;
  in.temperature = 12;
  in.delta_t = 67;
  in.atmos_refract = 0.5667;
  return in;
}

}  // namespace

TEST_CASE("SPA Golden example: time scales") {
  const SpaResult r = computeSpa(golden());
  CHECK_NEAR(r.jd, 2452930.312847, printed(6));
  CHECK_NEAR(r.jde, 2452930.313623, printed(6));
  // pvlib's JC, JCE and JME were evaluated from the JD and JDE above as printed, i.e. rounded to
  // 1e-6 day; that rounding (up to 5e-7 day) bounds how far the exact values may sit from them.
  const double dayRounding = 5e-7 + 1e-12;
  CHECK_NEAR(r.jc, 0.0379277986858, dayRounding / 36525.0);
  CHECK_NEAR(r.jce, 0.037927819916852, dayRounding / 36525.0);
  CHECK_NEAR(r.jme, 0.003792781991685, dayRounding / 365250.0);
}

TEST_CASE("SPA Golden example: heliocentric and geocentric position") {
  const SpaResult r = computeSpa(golden());
  CHECK_NEAR(r.l, 24.0182616917, printed(10));
  CHECK_NEAR(r.b, -0.0001011219, printed(10));
  CHECK_NEAR(r.r, 0.9965422974, printed(10));
  CHECK_NEAR(r.theta, 204.0182616917, printed(10));
  CHECK_NEAR(r.beta, 0.0001011219, printed(10));
}

TEST_CASE("SPA Golden example: nutation, obliquity, aberration") {
  const SpaResult r = computeSpa(golden());
  CHECK_NEAR(r.x0, 17185.861179, printed(6));
  CHECK_NEAR(r.x1, 1722.893218, printed(6));
  CHECK_NEAR(r.x2, 18234.075703, printed(6));
  CHECK_NEAR(r.x3, 18420.071012, printed(6));
  CHECK_NEAR(r.x4, 51.686951, printed(6));
  CHECK_NEAR(r.del_psi, -0.00399840, printed(8));
  CHECK_NEAR(r.del_epsilon, 0.00166657, printed(8));
  // spa_tester's seven significant digits.
  CHECK_NEAR(r.del_psi, -3.998404e-03, printed(9));
  CHECK_NEAR(r.del_epsilon, 1.666568e-03, printed(9));
  CHECK_NEAR(r.epsilon0, 84379.672625, printed(6));
  CHECK_NEAR(r.epsilon, 23.440465, printed(6));
  CHECK_NEAR(r.del_tau, -0.005711, printed(6));
  CHECK_NEAR(r.lambda, 204.0085519281, printed(10));
}

TEST_CASE("SPA Golden example: sidereal time, equatorial coordinates, hour angle") {
  const SpaResult r = computeSpa(golden());
  // The printed nu0 (318.515579) sits 7e-7 deg from the value the stated formula gives, while nu
  // (= nu0 + dpsi cos eps) reproduces to all six decimals; no rounding of the inputs explains a
  // one-digit miss, so nu0 is held to 1e-6 deg.
  CHECK_NEAR(r.nu0, 318.515579, 1e-6);
  CHECK_NEAR(r.nu, 318.511910, printed(6));
  CHECK_NEAR(r.alpha, 202.227408, printed(6));
  CHECK_NEAR(r.delta, -9.31434, printed(5));
  CHECK_NEAR(r.h, 11.10590, printed(5));
  CHECK_NEAR(r.h, 11.105902, printed(6));  // spa_tester
}

TEST_CASE("SPA Golden example: parallax and topocentric values") {
  const SpaResult r = computeSpa(golden());
  CHECK_NEAR(r.xi, 0.002451, printed(6));
  CHECK_NEAR(r.del_alpha, -0.000369, printed(6));
  CHECK_NEAR(r.alpha_prime, 202.22704, printed(5));
  CHECK_NEAR(r.delta_prime, -9.316179, printed(6));
  CHECK_NEAR(r.h_prime, 11.10627, printed(5));
  CHECK_NEAR(r.e0, 39.872046, printed(6));
  CHECK_NEAR(r.del_e, 0.016332, printed(6));
  CHECK_NEAR(r.e, 39.888378, printed(6));
  CHECK_NEAR(r.zenith0, 90.0 - 39.872046, printed(6));
}

TEST_CASE("SPA Golden example: zenith, azimuth, incidence, equation of time") {
  const SpaResult r = computeSpa(golden());
  CHECK_VALIDATION_ABS(kSpa, "zenith (deg)", r.zenith, 50.111622, printed(6));
  CHECK_NEAR(r.azimuth_astro, 14.340241, printed(6));
  CHECK_VALIDATION_ABS(kSpa, "azimuth (deg)", r.azimuth, 194.340241, printed(6));
  CHECK_VALIDATION_ABS(kSpa, "incidence (deg)", r.incidence, 25.187000, printed(6));
  CHECK_VALIDATION_ABS(kSpa, "equation of time (min)", r.eot, 14.64151, printed(5));
}

TEST_CASE("SPA Golden, next day, with pvlib's delta T of 64.5 s") {
  SpaInput in = golden();
  in.day = 18;
  in.delta_t = 64.5;
  const SpaResult r = computeSpa(in);
  CHECK_NEAR(r.e0, 39.505196, printed(6));
  CHECK_NEAR(r.zenith, 50.478260, printed(6));
  CHECK_NEAR(r.azimuth, 194.311132, printed(6));
  CHECK_NEAR(r.e, 39.521740, printed(6));

  // A line-by-line port of pvlib's spa.py with delta T 67 s: the two sets differ by a few 1e-6,
  // so this also shows delta T reaching the result.
  in.delta_t = 67;
  const SpaResult r67 = computeSpa(in);
  CHECK_NEAR(r67.e0, 39.505190, printed(6));
  CHECK_NEAR(r67.zenith, 50.478265, printed(6));
  CHECK_NEAR(r67.azimuth, 194.311095, printed(6));
}

TEST_CASE("SPA Golden at 900 mbar") {
  SpaInput in = golden();
  in.pressure = 900;
  const SpaResult r = computeSpa(in);
  CHECK_NEAR(r.e, 39.88997, printed(5));
  CHECK_NEAR(r.zenith, 50.11003, printed(5));
  CHECK_NEAR(r.azimuth, 194.34024, printed(5));
  CHECK_NEAR(r.e0, 39.87205, printed(5));
  CHECK_NEAR(r.eot, 14.64151, printed(5));
}

TEST_CASE("SPA delta T sensitivity, 2019-01-01 00:00 UTC, 40N 80W") {
  SpaInput in;
  in.year = 2019;
  in.month = 1;
  in.day = 1;
  in.hour = 0;
  in.minute = 0;
  in.second = 0;
  in.timezone = 0;
  in.latitude = 40;
  in.longitude = -80;
  in.elevation = 0;
  in.pressure = 1013.25;
  in.temperature = 12;
  in.delta_t = 67;
  CHECK_NEAR(computeSpa(in).azimuth, 257.26969492, printed(8));
  in.delta_t = 0;
  CHECK_NEAR(computeSpa(in).azimuth, 257.2701359, printed(7));
}

TEST_CASE("SPA Earth-Sun distance, Golden 2015, delta T 64 s") {
  SpaInput in = golden();
  in.year = 2015;
  in.day = 2;
  in.hour = 0;
  in.minute = 0;
  in.second = 0;
  in.delta_t = 64;
  in.month = 1;
  CHECK_NEAR(computeSpa(in).r, 0.983289204601, printed(12));
  in.month = 8;
  CHECK_NEAR(computeSpa(in).r, 1.01486146446, printed(11));
}

TEST_CASE("SPA solposx vectors: 2020-10-17 12:30 UTC, 45N 10E") {
  const SpaResult r = computeSpa(solposx(10, 17, 12, 30, 45));
  CHECK_NEAR(r.e0, 32.21708674, printed(8));
  CHECK_NEAR(r.e, 32.24367654, printed(8));
  CHECK_NEAR(r.azimuth, 204.9188164, printed(7));
  CHECK_NEAR(r.eot, 14.75816027, printed(8));
}

TEST_CASE("SPA solposx vectors: leap day 2020-02-29 12:30 UTC, 45N 10E") {
  const SpaResult r = computeSpa(solposx(2, 29, 12, 30, 45));
  CHECK_NEAR(r.e0, 35.75662074, printed(8));
  CHECK_NEAR(r.e, 35.77992239, printed(8));
  CHECK_NEAR(r.azimuth, 197.67009996, printed(8));
  CHECK_NEAR(r.eot, -12.4319873, printed(7));
}

TEST_CASE("SPA solposx vectors: southern hemisphere, 45S 10E") {
  const SpaResult r = computeSpa(solposx(10, 17, 12, 30, -45));
  CHECK_NEAR(r.e0, 50.10653615, printed(8));
  CHECK_NEAR(r.e, 50.12059933, printed(8));
  CHECK_NEAR(r.azimuth, 326.23446721, printed(8));
}

TEST_CASE("SPA solposx vectors: near sunrise, 05:50 UTC") {
  const SpaResult r = computeSpa(solposx(10, 17, 5, 50, 45));
  CHECK_NEAR(r.e0, 1.10773228, printed(8));
  CHECK_NEAR(r.e, 1.45847482, printed(8));
  CHECK_NEAR(r.azimuth, 104.53989829, printed(8));
}

TEST_CASE("SPA solposx vectors: north pole, Sun below the refraction limit") {
  const SpaResult r = computeSpa(solposx(10, 17, 12, 30, 90));
  CHECK_NEAR(r.e0, -9.53051391, printed(8));
  CHECK_NEAR(r.e, -9.53051391, printed(8));
  CHECK_NEAR(r.azimuth, 201.18870641, printed(8));
  // Below -(0.26667 + atmos_refract) no refraction is applied at all.
  CHECK(r.del_e == 0.0);
  CHECK(r.e == r.e0);
}

TEST_CASE("Delta T polynomial") {
  // pvlib's fallback (the Espenak and Meeus polynomial of calculate_deltat) gives 64.51 s for
  // October 2003.
  CHECK_NEAR(estimateDeltaT(2003, 10), 64.51, 0.02);

  // Values printed in pvlib's tests/test_spa.py (test_calculate_deltat), three decimals checked
  // there; they cover each branch from -499 to 2150.
  struct Case {
    int year, month;
    double expected;
  };
  const Case cases[] = {
      {-499, 1, 1.7184831e+04}, {500, 2, 5.7088051e+03}, {1000, 3, 1.5730419e+03},
      {1500, 4, 1.9801820e+02}, {1800, 5, 1.3596506e+01}, {1860, 6, 7.8316585e+00},
      {1900, 6, -2.1171894e+00}, {1950, 7, 2.9289261e+01}, {1970, 8, 4.0824887e+01},
      {1985, 9, 5.4724581e+01},  {1990, 10, 5.7426651e+01}, {2000, 11, 6.4108015e+01},
      {2005, 12, 6.5038015e+01}, {2050, 12, 9.4952955e+01}, {2150, 12, 3.3050693e+02},
  };
  for (const Case& c : cases) {
    INFO("year " << c.year << " month " << c.month);
    // Seven or eight significant digits are printed; 1e-3 s is pvlib's own check.
    CHECK_NEAR(estimateDeltaT(c.year, c.month), c.expected, 1e-3);
  }
  CHECK_NEAR(estimateDeltaT(1985, 2), 54.413442486, 1e-6);

  // The Espenak-Meeus pieces were fitted to join: no jump of more than a second at the joins
  // between 1900 and 2150 (December of the year before against January of the join year).
  for (int join : {1900, 1920, 1941, 1961, 1986, 2005, 2050, 2150}) {
    INFO("join " << join);
    CHECK(std::abs(estimateDeltaT(join, 1) - estimateDeltaT(join - 1, 12)) < 1.0);
  }
}

TEST_CASE("Day of year") {
  CHECK(dayOfYear(2003, 1, 1) == 1);
  CHECK(dayOfYear(2003, 10, 17) == 290);
  CHECK(dayOfYear(2003, 12, 31) == 365);
  CHECK(dayOfYear(2020, 2, 29) == 60);
  CHECK(dayOfYear(2020, 3, 1) == 61);
  CHECK(dayOfYear(2020, 12, 31) == 366);
  CHECK(dayOfYear(1900, 3, 1) == 60);  // 1900 is not a leap year
  CHECK(dayOfYear(2000, 3, 1) == 61);  // 2000 is
}
