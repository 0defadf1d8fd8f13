// makeDaylight: sun position, option validation, and each sky's absolute level against the
// availability formulas of Moon and Spencer, Radiance's gensky, IES RP-21, the virtual ground and
// Perez et al. (1990).
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "core/error.h"
#include "sky/daylight_conditions.h"
#include "sky/perez.h"
#include "sky/solar_position.h"

using namespace dayflux::sky;
using dayflux::InputError;

#define CHECK_NEAR(a, b, tol)                                                                 \
  CHECK_MESSAGE(std::abs((a) - (b)) <= (tol), #a " = " << (a) << ", expected " << (b) << " +- " \
                                                       << (tol))

namespace {

DaylightSpec withSun(const std::string& sky, double altitude_deg, double azimuth_deg) {
  DaylightSpec s;
  s.sky = sky;
  s.sky_given = true;
  s.sun_altitude = altitude_deg;
  s.sun_azimuth = azimuth_deg;
  return s;
}

void setDate(DaylightSpec& s, int y, int m, int d) {
  s.year = y;
  s.month = m;
  s.day = d;
}

DaylightSpec atPlace(const std::string& sky, double lat, double lon, double tz, int y, int mo,
                     int d, int h, int mi) {
  DaylightSpec s;
  s.sky = sky;
  s.sky_given = true;
  s.latitude = lat;
  s.longitude = lon;
  s.timezone = tz;
  setDate(s, y, mo, d);
  s.hour = h;
  s.minute = mi;
  return s;
}

// The message of the InputError makeDaylight throws, "" if it does not throw one.
std::string errorOf(const DaylightSpec& s) {
  try {
    makeDaylight(s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool startsWith(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

#define CHECK_OPTION_ERROR(spec, option)                                                   \
  do {                                                                                     \
    const std::string msg_ = errorOf(spec);                                                \
    CHECK_MESSAGE(startsWith(msg_, std::string("option ") + (option) + ": "),              \
                  "message: '" << msg_ << "'");                                            \
    CHECK_MESSAGE(msg_.find('\n') == std::string::npos, "one line: '" << msg_ << "'");     \
  } while (0)

double detailOf(const DaylightConditions& c, const std::string& name) {
  for (const auto& [k, v] : c.details)
    if (k == name) return v;
  FAIL("no detail " << name);
  return 0;
}

bool hasDetail(const DaylightConditions& c, const std::string& name) {
  for (const auto& [k, v] : c.details)
    if (k == name) return true;
  return false;
}

// K = pi / integral of (L / Lz) cos Z over the hemisphere (IES RP-21's zenith luminance factor).
double iesK(const std::string& sky, double altitude_deg) {
  const auto m = makeSkyModel(sky, altitude_deg * kDeg, 0.0);
  return kPi * m->relativeLuminance({0, 0, 1}) / horizontalIntegral(*m);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// IES RP-21-1984

TEST_CASE("daylight: IES extraterrestrial illuminance") {
  CHECK_NEAR(iesExtraterrestrialIlluminance(172), 123265, 0.5);
  CHECK_NEAR(iesExtraterrestrialIlluminance(1), 131834, 0.5);
  CHECK(iesExtraterrestrialIlluminance(0) == 127500);  // no date: annual mean
}

TEST_CASE("daylight: IES worked Edn / Ekh table, J = 172") {
  struct Row {
    double alt, edn_clear, edn_pc, ekh_clear, ekh_pc, ekh_over;
  };
  const Row rows[] = {{10, 36.78, 1.23, 7.26, 8.11, 3.95},
                      {30, 80.99, 24.89, 11.76, 22.80, 10.80},
                      {45, 91.59, 39.76, 13.83, 32.12, 15.15},
                      {60, 96.72, 48.94, 15.22, 39.27, 18.49},
                      {90, 99.92, 55.39, 16.30, 45.30, 21.30}};
  for (const Row& r : rows) {
    CAPTURE(r.alt);
    const double a = r.alt * kDeg;
    CHECK_NEAR(iesDirectNormalIlluminance(IesSky::Clear, a, 172), r.edn_clear * 1000, 5);
    CHECK_NEAR(iesDirectNormalIlluminance(IesSky::PartlyCloudy, a, 172), r.edn_pc * 1000, 5);
    CHECK(iesDirectNormalIlluminance(IesSky::Overcast, a, 172) == 0);
    CHECK_NEAR(iesSkyHorizontalIlluminance(IesSky::Clear, a), r.ekh_clear * 1000, 5);
    CHECK_NEAR(iesSkyHorizontalIlluminance(IesSky::PartlyCloudy, a), r.ekh_pc * 1000, 5);
    CHECK_NEAR(iesSkyHorizontalIlluminance(IesSky::Overcast, a), r.ekh_over * 1000, 5);
  }
  CHECK(iesDirectNormalIlluminance(IesSky::Clear, 0.0, 172) == 0);
  CHECK(iesDirectNormalIlluminance(IesSky::Clear, -0.1, 172) == 0);
}

TEST_CASE("daylight: IES zenith-luminance factor K = pi / integral") {
  CHECK_NEAR(iesK("iesna-clear", 45), 0.648, 1e-3);
  CHECK_NEAR(iesK("iesna-clear", 15), 0.436, 1e-3);
  CHECK_NEAR(iesK("iesna-clear", 75), 1.698, 1e-3);
  CHECK_NEAR(iesK("iesna-partly-cloudy", 45), 0.854, 1e-3);
  CHECK_NEAR(iesK("iesna-partly-cloudy", 60), 1.076, 1e-3);
  CHECK_NEAR(iesK("iesna-overcast", 30), 9.0 / 7.0, 1e-6);
}

TEST_CASE("daylight: iesna-clear from the sun, J = 172: Ekh, Edn, Lz = K Ekh / pi, ground") {
  DaylightSpec s = withSun("iesna-clear", 45, 180);
  setDate(s, 2023, 6, 21);  // day 172
  const DaylightConditions c = makeDaylight(s);
  CHECK(c.day_of_year == 172);
  const double ekh = 1000 * (0.8 + 15.5 * std::sqrt(std::sin(45 * kDeg)));
  const double edn = 127500 * (1 + 0.034 * std::cos(2 * kPi * 170 / 365)) *
                     std::exp(-0.21 / std::sin(45 * kDeg));
  CHECK_NEAR(c.diffuse_horizontal, ekh, 1e-6);
  CHECK_NEAR(c.diffuse_horizontal, 13830, 5);
  REQUIRE(c.sun.up);
  CHECK_NEAR(c.sun.direct_normal, edn, 1e-6);
  CHECK_NEAR(c.sun.direct_normal, 91590, 5);
  CHECK_NEAR(c.sun.altitude, 45 * kDeg, 1e-15);
  CHECK_NEAR(c.sun.azimuth, kPi, 1e-15);
  // RP-21: Lz = K Ekh / pi = 0.648 x 13.83 / pi = 2.85 kcd/m2
  CHECK_NEAR(c.sky->zenithLuminance(), 2850, 5);
  CHECK_NEAR(detailOf(c, "zenith_luminance_cd_m2"), c.sky->zenithLuminance(), 1e-9);
  // ground: rho_g (Ekh + Edn sin a) / pi
  const double global = ekh + edn * std::sin(45 * kDeg);
  CHECK_NEAR(c.global_horizontal, global, 1e-6);
  CHECK_NEAR(c.ground_luminance, 0.2 * global / kPi, 1e-6);
  CHECK(c.ground_reflectance == 0.2);
  CHECK_FALSE(c.description.empty());
  CHECK(c.description.find('\n') == std::string::npos);
}

TEST_CASE("daylight: iesna-partly-cloudy and iesna-overcast levels") {
  DaylightSpec s = withSun("iesna-partly-cloudy", 30, 90);
  setDate(s, 2023, 6, 21);
  DaylightConditions c = makeDaylight(s);
  CHECK_NEAR(c.diffuse_horizontal, 22800, 5);
  CHECK_NEAR(c.sun.direct_normal, 24890, 5);

  s.sky = "iesna-overcast";
  c = makeDaylight(s);
  CHECK_NEAR(c.diffuse_horizontal, 10800, 5);
  CHECK_FALSE(c.sun.up);
  CHECK(c.sun.direct_normal == 0);
  // No date: the annual-mean extraterrestrial illuminance.
  DaylightSpec n = withSun("iesna-clear", 45, 180);
  c = makeDaylight(n);
  CHECK(c.day_of_year == 0);
  CHECK_NEAR(c.sun.direct_normal, 127500 * std::exp(-0.21 / std::sin(45 * kDeg)), 1e-6);
  // iesna-overcast without any sun: the 10 klx reference level.
  DaylightSpec o;
  o.sky = "iesna-overcast";
  o.sky_given = true;
  c = makeDaylight(o);
  CHECK(c.diffuse_horizontal == 10000);
}

// ---------------------------------------------------------------------------------------------
// gensky zenith luminance (Radiance's gensky.c)

TEST_CASE("daylight: cie-overcast with a known sun: gensky Lz and E_h = 21.01 sin a + 0.30 klx") {
  const double alts[] = {5, 15, 30, 45, 60, 75, 90};
  for (const double alt : alts) {
    CAPTURE(alt);
    const DaylightConditions c = makeDaylight(withSun("cie-overcast", alt, 0));
    const double lz = 1000 * (8.6 * std::sin(alt * kDeg) + 0.123);
    CHECK_NEAR(c.sky->zenithLuminance(), lz, 1e-6 * lz);
    // Moon & Spencer: E_h = (7 pi / 9) Lz exactly
    CHECK_NEAR(c.diffuse_horizontal / c.sky->zenithLuminance(), 7 * kPi / 9, 1e-6);
    // (7 pi / 9) 8.6 = 21.0138 and (7 pi / 9) 0.123 = 0.30055: both coefficients to the printed
    // digits, i.e. within 5 lx per unit of sin a and 5 lx.
    CHECK_NEAR(c.diffuse_horizontal, 1000 * (21.01 * std::sin(alt * kDeg) + 0.30),
               5 * std::sin(alt * kDeg) + 5);
    CHECK_FALSE(c.sun.up);
  }
  // the table derived from gensky's formulas (overcast columns)
  struct Row {
    double alt, lz_kcd, eh_klx;
  };
  const Row rows[] = {
      {15, 2.349, 5.74}, {30, 4.423, 10.81}, {45, 6.204, 15.16},
      {60, 7.571, 18.50}, {75, 8.430, 20.60}};
  for (const Row& r : rows) {
    CAPTURE(r.alt);
    CHECK_NEAR(genskyOvercastZenithLuminance(r.alt * kDeg), r.lz_kcd * 1000, 0.5);
    const DaylightConditions c = makeDaylight(withSun("cie-overcast", r.alt, 0));
    CHECK_NEAR(c.diffuse_horizontal, r.eh_klx * 1000, 5);
  }
}

TEST_CASE("daylight: the default sky is cie-overcast at 10 000 lux whatever the sun") {
  const DaylightConditions c = makeDaylight(DaylightSpec{});
  REQUIRE(c.sky != nullptr);
  CHECK(c.sky->model().name() == "cie-overcast");
  CHECK(c.diffuse_horizontal == 10000);
  CHECK_FALSE(c.sun.up);
  CHECK_NEAR(c.ground_luminance, 0.2 * 10000 / kPi, 1e-9);
  CHECK_FALSE(c.description.empty());

  DaylightSpec s;  // no --sky, but a sun (even at night)
  s.sun_altitude = 30;
  s.sun_azimuth = 180;
  CHECK(makeDaylight(s).diffuse_horizontal == 10000);
  s.sun_altitude = -20;
  CHECK(makeDaylight(s).diffuse_horizontal == 10000);
  // explicit cie-overcast without a sun: the same 10 klx
  DaylightSpec e;
  e.sky_given = true;
  CHECK(makeDaylight(e).diffuse_horizontal == 10000);
}

TEST_CASE("daylight: cie-clear: gensky Lz (T = 2.45) and its horizontal illuminance") {
  struct Row {
    double alt, lz_kcd, eh_over_lz_gensky, eh_over_lz_exact;
    double lz_tol = 0.5;  // cd/m2: half a unit of the printed digit
  };
  // gensky's E_h / Lz (its polynomial normsc, tabulated from gensky.c), and the exact integral of
  // the Kittler distribution (our own tanh-sinh quadrature, independent of horizontalIntegral).
  const Row rows[] = {{15, 0.798, 7.208, 7.2051553},
                      {30, 1.281, 6.381, 6.3942891},
                      {45, 1.941, 4.848, 4.8485281},
                      {60, 3.084, 3.192, 3.1904920},
                      // The formula gives 6.20648 kcd/m2 at 75 deg; the table prints 6.207.
                      {75, 6.207, 1.848, 1.8503939, 0.6}};
  for (const Row& r : rows) {
    CAPTURE(r.alt);
    const double a = r.alt * kDeg;
    CHECK_NEAR(genskyClearZenithLuminance(a), r.lz_kcd * 1000, r.lz_tol);
    DaylightSpec s = withSun("cie-clear", r.alt, 135);
    setDate(s, 2023, 6, 21);
    const DaylightConditions c = makeDaylight(s);
    CHECK_NEAR(c.sky->zenithLuminance(), genskyClearZenithLuminance(a), 1e-6);
    const double ratio = c.diffuse_horizontal / c.sky->zenithLuminance();
    CHECK_NEAR(ratio, r.eh_over_lz_exact, 2e-4);
    // gensky's polynomial fit agrees with the exact integral to 0.25 %
    CHECK_NEAR(ratio, r.eh_over_lz_gensky, 0.0025 * r.eh_over_lz_gensky);
    // the sun from the IES clear formula
    REQUIRE(c.sun.up);
    CHECK_NEAR(c.sun.direct_normal, iesDirectNormalIlluminance(IesSky::Clear, a, 172), 1e-9);
  }
  // gensky clamps the altitude to 87 deg for the zenith luminance
  CHECK(genskyClearZenithLuminance(89 * kDeg) == genskyClearZenithLuminance(87 * kDeg));
  CHECK(genskyClearZenithLuminance(90 * kDeg) == genskyClearZenithLuminance(87 * kDeg));
  CHECK(genskyClearZenithLuminance(80 * kDeg) < genskyClearZenithLuminance(87 * kDeg));
  const DaylightConditions c = makeDaylight(withSun("cie-clear", 89, 0));
  CHECK(std::isfinite(c.diffuse_horizontal));
  CHECK_NEAR(c.sun.altitude, 89 * kDeg, 1e-15);  // the sun itself is not moved
}

// ---------------------------------------------------------------------------------------------
// Perez (Perez et al. 1990 and 1993)

TEST_CASE("daylight: perez from --dni/--dhi, worked example 1") {
  DaylightSpec s = withSun("perez", 50, 200);  // Z = 40 deg
  setDate(s, 2023, 6, 21);                     // J = 172
  s.dni = 600;
  s.dhi = 120;
  s.dew_point = 11;
  const DaylightConditions c = makeDaylight(s);
  REQUIRE(c.sky != nullptr);
  CHECK(c.sky->model().name() == "perez");
  CHECK_NEAR(c.diffuse_horizontal, 16182, 0.5);
  REQUIRE(c.sun.up);
  CHECK_NEAR(c.sun.direct_normal, 61653, 0.5);
  CHECK_NEAR(c.sky->zenithLuminance(), 3491, 0.5);
  CHECK(detailOf(c, "perez_bin") == 7);
  CHECK_NEAR(detailOf(c, "perez_epsilon"), 4.69219, 5e-6);
  CHECK_NEAR(detailOf(c, "perez_delta"), 0.11829, 5e-6);
  CHECK_NEAR(detailOf(c, "perez_k_diffuse_lm_w"), 134.851, 5e-4);
  CHECK_NEAR(detailOf(c, "perez_k_direct_lm_w"), 102.755, 5e-4);
  CHECK_NEAR(detailOf(c, "zenith_luminance_cd_m2"), 3491, 0.5);
  CHECK(hasDetail(c, "perez_a"));
  const double global = c.diffuse_horizontal + c.sun.direct_normal * std::sin(50 * kDeg);
  CHECK_NEAR(c.ground_luminance, 0.2 * global / kPi, 1e-6);
  CHECK(c.description.find("perez") != std::string::npos);

  // --direct-normal-lux overrides the sun; 0 removes it
  s.direct_normal_lux = 50000;
  CHECK_NEAR(makeDaylight(s).sun.direct_normal, 50000, 0);
  s.direct_normal_lux = 0;
  const DaylightConditions no_sun = makeDaylight(s);
  CHECK_FALSE(no_sun.sun.up);
  CHECK_NEAR(no_sun.global_horizontal, 16182, 0.5);
  // --diffuse-horizontal-lux rescales the same distribution
  s.direct_normal_lux.reset();
  s.diffuse_horizontal_lux = 20000;
  const DaylightConditions scaled = makeDaylight(s);
  CHECK(scaled.diffuse_horizontal == 20000);
  CHECK_NEAR(scaled.sky->zenithLuminance(), 3491 * 20000 / 16182.1, 0.5);
  CHECK_NEAR(scaled.sun.direct_normal, 61653, 0.5);
}

TEST_CASE("daylight: perez and the IES skies with the sun at the zenith") {
  DaylightSpec s = withSun("perez", 90, 0);
  s.dni = 850;
  s.dhi = 80;
  DaylightConditions c = makeDaylight(s);
  CHECK(std::isfinite(c.sky->zenithLuminance()));
  CHECK(c.sun.up);
  CHECK_NEAR(c.global_horizontal, c.diffuse_horizontal + c.sun.direct_normal, 1e-6);
  c = makeDaylight(withSun("iesna-clear", 90, 0));
  CHECK_NEAR(c.diffuse_horizontal, 16300, 5);
}

TEST_CASE("daylight: perez overcast example (bin 1, no direct)") {
  DaylightSpec s = withSun("perez", 30, 0);  // Z = 60 deg
  setDate(s, 2023, 12, 21);                  // J = 355
  s.dni = 0;
  s.dhi = 100;
  s.dew_point = 5;
  const DaylightConditions c = makeDaylight(s);
  CHECK(detailOf(c, "perez_bin") == 1);
  CHECK_NEAR(c.diffuse_horizontal, 12009, 0.5);
  CHECK_NEAR(c.sky->zenithLuminance(), 4257, 0.5);
  CHECK_FALSE(c.sun.up);
}

// ---------------------------------------------------------------------------------------------
// cie:N, uniform, none

TEST_CASE("daylight: cie:N without a sun, and uniform: 10 klx, no sun unless --direct-normal-lux") {
  for (const char* sky : {"cie:1", "cie:3", "cie:5", "uniform"}) {
    CAPTURE(sky);
    DaylightSpec s;
    s.sky = sky;
    s.sky_given = true;
    const DaylightConditions c = makeDaylight(s);  // sun-independent: no sun needed
    CHECK(c.diffuse_horizontal == 10000);
    CHECK_FALSE(c.sun.up);
  }
  DaylightSpec s = withSun("uniform", 40, 180);
  DaylightConditions c = makeDaylight(s);
  CHECK(c.diffuse_horizontal == 10000);
  CHECK_FALSE(c.sun.up);
  s.sky = "cie:12";
  s.direct_normal_lux = 70000;
  s.diffuse_horizontal_lux = 10000;
  c = makeDaylight(s);
  REQUIRE(c.sun.up);
  CHECK(c.sun.direct_normal == 70000);
  CHECK_NEAR(c.global_horizontal, 10000 + 70000 * std::sin(40 * kDeg), 1e-6);
  s.ground_reflectance = 0.5;
  c = makeDaylight(s);
  CHECK_NEAR(c.ground_luminance, 0.5 * (10000 + 70000 * std::sin(40 * kDeg)) / kPi, 1e-6);
  s.diffuse_horizontal_lux = 25000;
  CHECK(makeDaylight(s).diffuse_horizontal == 25000);
  CHECK_NEAR(makeDaylight(s).sky->diffuseHorizontal(), 25000, 0);
}

TEST_CASE("daylight: cie:N with the sun up takes IES RP-21's level and sun for its group") {
  // No date: the annual-mean extraterrestrial illuminance 127.5 klx (IES RP-21 formulas).
  const double a = 40 * kDeg;
  DaylightConditions c = makeDaylight(withSun("cie:12", 40, 180));
  CHECK(c.sky->model().name() == "cie:12");
  CHECK_NEAR(c.diffuse_horizontal, 1000 * (0.8 + 15.5 * std::sqrt(std::sin(a))), 1e-6);
  REQUIRE(c.sun.up);
  CHECK_NEAR(c.sun.direct_normal, 127500 * std::exp(-0.21 / std::sin(a)), 1e-6);
  c = makeDaylight(withSun("cie:8", 40, 180));
  CHECK_NEAR(c.diffuse_horizontal, 1000 * (0.3 + 45.0 * std::sin(a)), 1e-6);
  CHECK_NEAR(c.sun.direct_normal, 127500 * std::exp(-0.80 / std::sin(a)), 1e-6);
  c = makeDaylight(withSun("cie:2", 40, 180));
  CHECK_NEAR(c.diffuse_horizontal, 1000 * (0.3 + 21.0 * std::sin(a)), 1e-6);
  CHECK_FALSE(c.sun.up);
}

TEST_CASE("daylight: --sky none") {
  DaylightSpec s;
  s.sky = "none";
  s.sky_given = true;
  const DaylightConditions c = makeDaylight(s);
  CHECK(c.sky == nullptr);
  CHECK_FALSE(c.sun.up);
  CHECK(c.sun.direct_normal == 0);
  CHECK(c.diffuse_horizontal == 0);
  CHECK(c.global_horizontal == 0);
  CHECK(c.ground_luminance == 0);
  CHECK_FALSE(c.description.empty());
  s.diffuse_horizontal_lux = 100;
  CHECK_OPTION_ERROR(s, "--diffuse-horizontal-lux");
}

TEST_CASE("daylight: sun below the horizon") {
  // A sky that takes its level from the sun refuses a night sun...
  CHECK_OPTION_ERROR(withSun("iesna-clear", -5, 90), "--sun-altitude");
  CHECK_OPTION_ERROR(withSun("cie-clear", 0, 90), "--sun-altitude");
  CHECK_OPTION_ERROR(withSun("cie-overcast", -1, 90), "--sun-altitude");
  CHECK_OPTION_ERROR(withSun("iesna-overcast", -1, 90), "--sun-altitude");
  DaylightSpec p = withSun("perez", -2, 90);
  p.dni = 0;
  p.dhi = 10;
  CHECK_OPTION_ERROR(p, "--sun-altitude");
  p.diffuse_horizontal_lux = 1000;  // perez stays undefined below the horizon
  CHECK_OPTION_ERROR(p, "--sun-altitude");
  // ... and so does any sky shaped by the sun, even told its level: a clear sky with the sun
  // down would light a room at night as by day.
  DaylightSpec s = withSun("iesna-clear", -5, 90);
  s.diffuse_horizontal_lux = 500;
  CHECK_OPTION_ERROR(s, "--sun-altitude");
  CHECK_OPTION_ERROR(withSun("cie:12", -5, 90), "--sun-altitude");
  CHECK_OPTION_ERROR(withSun("cie:7", 0, 90), "--sun-altitude");
  // Skies that do not depend on the sun work at any sun altitude, at their default or given level.
  DaylightSpec o = withSun("cie:1", -5, 90);
  o.diffuse_horizontal_lux = 500;
  DaylightConditions c = makeDaylight(o);
  CHECK(c.diffuse_horizontal == 500);
  CHECK_FALSE(c.sun.up);
  CHECK_NEAR(c.ground_luminance, 0.2 * 500 / kPi, 1e-9);
  CHECK_NEAR(c.sun.altitude, -5 * kDeg, 1e-15);
  c = makeDaylight(withSun("cie:5", -5, 90));
  CHECK(c.diffuse_horizontal == 10000);
  CHECK_FALSE(c.sun.up);
  // a direct beam cannot come from below the horizon
  DaylightSpec d = withSun("uniform", -5, 90);
  d.direct_normal_lux = 1000;
  CHECK_OPTION_ERROR(d, "--direct-normal-lux");
  d.direct_normal_lux = 0;
  CHECK_FALSE(makeDaylight(d).sun.up);
}

// ---------------------------------------------------------------------------------------------
// Solar position through the SPA

TEST_CASE("daylight: SPA, Golden published case (Reda and Andreas 2004)") {
  // The published inputs, straight into the SPA.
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
  const SpaResult r = computeSpa(in);
  CHECK_NEAR(r.zenith, 50.1116, 1e-3);
  CHECK_NEAR(r.azimuth, 194.340241, 1e-3);

  // makeDaylight at 12:30 (the command line has no seconds): sea level, standard atmosphere,
  // estimated delta T. Its sun must be the SPA's for exactly those inputs.
  const DaylightSpec s = atPlace("iesna-clear", 39.742476, -105.1786, -7, 2003, 10, 17, 12, 30);
  const DaylightConditions c = makeDaylight(s);
  SpaInput std_in = in;
  std_in.second = 0;
  std_in.elevation = 0;
  std_in.pressure = 1013.25;
  std_in.temperature = 12;
  std_in.delta_t = estimateDeltaT(2003, 10);
  const SpaResult q = computeSpa(std_in);
  CHECK_NEAR(c.sun.altitude, q.e * kDeg, 1e-12);
  CHECK_NEAR(c.sun.azimuth, q.azimuth * kDeg, 1e-12);
  CHECK_NEAR(detailOf(c, "spa_zenith_deg"), q.zenith, 1e-12);
  CHECK_NEAR(detailOf(c, "spa_azimuth_deg"), q.azimuth, 1e-12);
  CHECK_NEAR(detailOf(c, "spa_delta_t_s"), estimateDeltaT(2003, 10), 1e-12);
  CHECK(c.day_of_year == 290);
  // The refraction is the standard atmosphere's (SPA step 12 with 1013.25 mbar, 12 deg C),
  // computed here from the unrefracted elevation, and the sun is the apparent one.
  const double e0 = q.e0;
  const double refraction = (1013.25 / 1010) * (283.0 / 285.0) * 1.02 /
                            (60 * std::tan((e0 + 10.3 / (e0 + 5.11)) * kDeg));
  CHECK_NEAR(c.sun.altitude / kDeg - e0, refraction, 1e-9);
  // 30 s earlier than the published instant and at sea level, the unrefracted elevation stays
  // within 0.03 deg of the published 39.872046.
  CHECK_NEAR(e0, 39.872046, 0.03);
}

TEST_CASE("daylight: SPA vectors at sea level, standard atmosphere (solposx)") {
  // These were computed with the same fixed choices as makeDaylight (elevation 0, 101325 Pa,
  // 12 deg C); their delta T of 67 s differs from ours by ~5 s, worth < 1e-4 deg.
  struct Case {
    int y, mo, d, h, mi;
    double lat, lon, apparent_elevation, azimuth;
  };
  const Case cases[] = {{2020, 10, 17, 12, 30, 45, 10, 32.24367654, 204.9188164},
                        {2020, 2, 29, 12, 30, 45, 10, 35.77992239, 197.67009996},
                        {2020, 10, 17, 12, 30, -45, 10, 50.12059933, 326.23446721},
                        {2020, 10, 17, 5, 50, 45, 10, 1.45847482, 104.53989829}};
  for (const Case& k : cases) {
    CAPTURE(k.lat);
    CAPTURE(k.h);
    const DaylightConditions c =
        makeDaylight(atPlace("cie:12", k.lat, k.lon, 0, k.y, k.mo, k.d, k.h, k.mi));
    CHECK_NEAR(c.sun.altitude / kDeg, k.apparent_elevation, 1e-3);
    CHECK_NEAR(c.sun.azimuth / kDeg, k.azimuth, 1e-3);
  }
}

TEST_CASE("daylight: 24:00 is the end of the day") {
  const DaylightConditions a = makeDaylight(atPlace("uniform", 45, 10, 0, 2023, 6, 21, 24, 0));
  const DaylightConditions b = makeDaylight(atPlace("uniform", 45, 10, 0, 2023, 6, 22, 0, 0));
  CHECK_NEAR(a.sun.altitude, b.sun.altitude, 1e-9);
  CHECK_NEAR(a.sun.azimuth, b.sun.azimuth, 1e-9);
}

// ---------------------------------------------------------------------------------------------
// Option validation: each class of error is an InputError whose one-line message names the option

TEST_CASE("daylight: out-of-range options") {
  // A sky that does not depend on the sun, so that the places and times that put it below the
  // horizon are only checked for their form here.
  DaylightSpec s = atPlace("cie:1", 95, 10, 0, 2023, 6, 21, 12, 0);
  CHECK(errorOf(s) == "option --lat: latitude 95 is outside -90..90");
  s.latitude = -90.5;
  CHECK_OPTION_ERROR(s, "--lat");
  s.latitude = std::nan("");
  CHECK_OPTION_ERROR(s, "--lat");
  s.latitude = 45;
  s.longitude = 181;
  CHECK_OPTION_ERROR(s, "--lon");
  s.longitude = 10;
  s.timezone = 14.5;
  CHECK_OPTION_ERROR(s, "--tz");
  s.timezone = -12.5;
  CHECK_OPTION_ERROR(s, "--tz");
  s.timezone = 14;
  CHECK(errorOf(s).empty());
  s.timezone = -12;
  CHECK(errorOf(s).empty());

  // dates, with the leap years
  DaylightSpec d = atPlace("cie:12", 45, 10, 0, 2023, 2, 29, 12, 0);
  CHECK_OPTION_ERROR(d, "--date");
  setDate(d, 2024, 2, 29);
  CHECK(errorOf(d).empty());
  setDate(d, 1900, 2, 29);
  CHECK_OPTION_ERROR(d, "--date");
  setDate(d, 2000, 2, 29);
  CHECK(errorOf(d).empty());
  setDate(d, 2023, 4, 31);
  CHECK_OPTION_ERROR(d, "--date");
  setDate(d, 2023, 13, 1);
  CHECK_OPTION_ERROR(d, "--date");
  setDate(d, 2023, 0, 1);
  CHECK_OPTION_ERROR(d, "--date");
  setDate(d, 2023, 1, 0);
  CHECK_OPTION_ERROR(d, "--date");
  setDate(d, 2024, 12, 31);
  CHECK(makeDaylight(d).day_of_year == 366);

  // times
  DaylightSpec t = atPlace("cie:1", 45, 10, 0, 2023, 6, 21, 24, 30);
  CHECK_OPTION_ERROR(t, "--time");
  t.hour = 25;
  t.minute = 0;
  CHECK_OPTION_ERROR(t, "--time");
  t.hour = 12;
  t.minute = 60;
  CHECK_OPTION_ERROR(t, "--time");
  t.hour = -1;
  t.minute = 0;
  CHECK_OPTION_ERROR(t, "--time");
  t.hour = 0;
  CHECK(errorOf(t).empty());

  // the sun given directly
  CHECK_OPTION_ERROR(withSun("cie:12", 91, 0), "--sun-altitude");
  CHECK_OPTION_ERROR(withSun("cie:12", -90.1, 0), "--sun-altitude");
  CHECK_OPTION_ERROR(withSun("cie:12", 45, 360), "--sun-azimuth");
  CHECK_OPTION_ERROR(withSun("cie:12", 45, -1), "--sun-azimuth");
  CHECK_OPTION_ERROR(withSun("cie:12", 45, INFINITY), "--sun-azimuth");
  CHECK(errorOf(withSun("cie:12", 90, 359.99)).empty());
  CHECK(errorOf(withSun("cie:1", -90, 0)).empty());

  // illuminances and irradiances
  DaylightSpec l = withSun("cie:12", 45, 0);
  l.diffuse_horizontal_lux = -1;
  CHECK_OPTION_ERROR(l, "--diffuse-horizontal-lux");
  l.diffuse_horizontal_lux = INFINITY;
  CHECK_OPTION_ERROR(l, "--diffuse-horizontal-lux");
  l.diffuse_horizontal_lux = 0;  // a black sky is allowed
  CHECK(errorOf(l).empty());
  l.diffuse_horizontal_lux.reset();
  l.direct_normal_lux = -5;
  CHECK_OPTION_ERROR(l, "--direct-normal-lux");
  l.direct_normal_lux = std::nan("");
  CHECK_OPTION_ERROR(l, "--direct-normal-lux");
  l.direct_normal_lux.reset();
  l.ground_reflectance = 1.5;
  CHECK_OPTION_ERROR(l, "--ground-reflectance");
  l.ground_reflectance = -0.1;
  CHECK_OPTION_ERROR(l, "--ground-reflectance");
  l.ground_reflectance = 1;
  CHECK(errorOf(l).empty());

  DaylightSpec p = withSun("perez", 45, 0);
  p.dni = -1;
  p.dhi = 100;
  CHECK_OPTION_ERROR(p, "--dni");
  p.dni = 2000;  // beyond the extraterrestrial irradiance
  CHECK_OPTION_ERROR(p, "--dni");
  p.dni = 500;
  p.dhi = std::nan("");
  CHECK_OPTION_ERROR(p, "--dhi");
  p.dhi = -3;
  CHECK_OPTION_ERROR(p, "--dhi");
  p.dhi = 0;  // a black sky under a risen sun
  CHECK_OPTION_ERROR(p, "--dhi");
  p.dhi = 100;
  p.dew_point = 80;
  CHECK_OPTION_ERROR(p, "--dew-point");
  p.dew_point = 11;
  CHECK(errorOf(p).empty());
}

TEST_CASE("daylight: missing and conflicting options") {
  // place and time go together; the first missing one is named
  DaylightSpec s = atPlace("cie:12", 45, 10, 0, 2023, 6, 21, 12, 0);
  s.hour.reset();
  s.minute.reset();
  CHECK_OPTION_ERROR(s, "--time");
  s = atPlace("cie:12", 45, 10, 0, 2023, 6, 21, 12, 0);
  s.timezone.reset();
  CHECK_OPTION_ERROR(s, "--tz");
  s = atPlace("cie:12", 45, 10, 0, 2023, 6, 21, 12, 0);
  s.latitude.reset();
  CHECK_OPTION_ERROR(s, "--lat");
  s = atPlace("cie:12", 45, 10, 0, 2023, 6, 21, 12, 0);
  s.longitude.reset();
  CHECK_OPTION_ERROR(s, "--lon");
  s = atPlace("cie:12", 45, 10, 0, 2023, 6, 21, 12, 0);
  s.year.reset();
  s.month.reset();
  s.day.reset();
  CHECK_OPTION_ERROR(s, "--date");
  // even for a sky that needs no sun: a half-given place is a mistake
  DaylightSpec u;
  u.sky = "uniform";
  u.sky_given = true;
  u.latitude = 45;
  CHECK_OPTION_ERROR(u, "--lon");

  // altitude and azimuth go together
  DaylightSpec a = withSun("cie:12", 45, 0);
  a.sun_azimuth.reset();
  CHECK_OPTION_ERROR(a, "--sun-azimuth");
  a = withSun("cie:12", 45, 0);
  a.sun_altitude.reset();
  CHECK_OPTION_ERROR(a, "--sun-altitude");

  // both ways of giving the sun: a conflict
  DaylightSpec both = atPlace("cie:12", 45, 10, 0, 2023, 6, 21, 12, 0);
  both.sun_altitude = 30;
  both.sun_azimuth = 180;
  CHECK_OPTION_ERROR(both, "--lat");
  // --date alone may come with the sun's angles, for the day of the year
  DaylightSpec dated = withSun("iesna-clear", 45, 180);
  setDate(dated, 2023, 1, 1);
  const DaylightConditions c = makeDaylight(dated);
  CHECK(c.day_of_year == 1);
  CHECK_NEAR(c.sun.direct_normal,
             iesDirectNormalIlluminance(IesSky::Clear, 45 * kDeg, 1), 1e-9);

  // sun-dependent skies without a sun
  for (const char* sky : {"cie-clear", "iesna-clear", "iesna-partly-cloudy", "cie:2", "cie:12"}) {
    CAPTURE(sky);
    DaylightSpec n;
    n.sky = sky;
    n.sky_given = true;
    CHECK_OPTION_ERROR(n, "--sky");
  }
  // sun-independent skies need none
  for (const char* sky : {"uniform", "cie-overcast", "iesna-overcast", "cie:1", "cie:3", "cie:5"}) {
    CAPTURE(sky);
    DaylightSpec n;
    n.sky = sky;
    n.sky_given = true;
    CHECK(errorOf(n).empty());
  }
  // perez needs --dni, --dhi and a sun
  DaylightSpec p = withSun("perez", 45, 0);
  CHECK_OPTION_ERROR(p, "--dni");
  p.dni = 500;
  CHECK_OPTION_ERROR(p, "--dhi");
  p.dhi = 100;
  CHECK(errorOf(p).empty());
  p.sun_altitude.reset();
  p.sun_azimuth.reset();
  CHECK_OPTION_ERROR(p, "--sky");
  // --dni/--dhi belong to perez only
  DaylightSpec o = withSun("cie-overcast", 45, 0);
  o.dni = 500;
  CHECK_OPTION_ERROR(o, "--dni");
  o.dni.reset();
  o.dhi = 100;
  CHECK_OPTION_ERROR(o, "--dhi");
  // a sun with no position
  DaylightSpec e;
  e.sky = "uniform";
  e.sky_given = true;
  e.direct_normal_lux = 50000;
  CHECK_OPTION_ERROR(e, "--direct-normal-lux");
  e.direct_normal_lux = 0;  // "no sun" needs no position
  CHECK(errorOf(e).empty());
  // unknown skies
  DaylightSpec k;
  k.sky = "cie:16";
  CHECK_OPTION_ERROR(k, "--sky");
  k.sky = "sunny";
  CHECK_OPTION_ERROR(k, "--sky");
}

TEST_CASE("daylight: a clear sky at night is refused, naming the sun's altitude, the date and the time") {
  // --sky cie:12 at 23:00 on 21 December in London: the sun is some 60 degrees down.
  DaylightSpec s;
  s.sky = "cie:12";
  s.sky_given = true;
  s.latitude = 51.5;
  s.longitude = -0.12;
  s.timezone = 0;
  setDate(s, 2026, 12, 21);
  s.hour = 23;
  s.minute = 0;
  const std::string msg = errorOf(s);
  CAPTURE(msg);
  CHECK(msg.find("the sun is at altitude -") != std::string::npos);
  CHECK(msg.find("2026-12-21 at 23:00") != std::string::npos);
  CHECK(msg.find("--sky none") != std::string::npos);
  CHECK(msg.find('\n') == std::string::npos);
}
