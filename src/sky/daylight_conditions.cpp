#include "sky/daylight_conditions.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include "core/error.h"
#include "sky/perez.h"
#include "sky/solar_position.h"

namespace dayflux::sky {

namespace {

// The level of a sky with no availability model of its own, and of the default sky (docs/method.md,
// section 4.2): 10 klx, the customary reference overcast sky of daylight-factor work.
constexpr double kDefaultDiffuseLux = 10000.0;
// gensky's default turbidity (Radiance gensky, CIE clear sky).
constexpr double kGenskyTurbidity = 2.45;
// I_sc times the largest E0 of the year (perihelion, early January): no direct normal irradiance
// at the ground can exceed it.
constexpr double kMaxDni = kPerezSolarConstant * 1.0344;

std::string num(double v, int precision = 6) {
  std::ostringstream s;
  s << std::setprecision(precision) << v;
  return s.str();
}

std::string twoDigits(int v) {
  std::ostringstream s;
  s << std::setw(2) << std::setfill('0') << v;
  return s.str();
}

[[noreturn]] void fail(const std::string& option, const std::string& what) {
  throw InputError("option " + option, "", what);
}

void checkRange(const std::string& option, const std::string& quantity, double v, double lo,
                double hi) {
  if (!std::isfinite(v)) fail(option, quantity + " " + num(v) + " is not a finite number");
  if (v < lo || v > hi)
    fail(option, quantity + " " + num(v) + " is outside " + num(lo) + ".." + num(hi));
}

void checkNonNegative(const std::string& option, const std::string& quantity, double v) {
  if (!std::isfinite(v)) fail(option, quantity + " " + num(v) + " is not a finite number");
  if (v < 0) fail(option, quantity + " " + num(v) + " is negative");
}

bool isLeapYear(int y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

int daysInMonth(int y, int m) {
  static constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return m == 2 && isLeapYear(y) ? 29 : kDays[m - 1];
}

bool hasDate(const DaylightSpec& s) { return s.year || s.month || s.day; }
bool hasTime(const DaylightSpec& s) { return s.hour || s.minute; }

std::string dateText(const DaylightSpec& s) {
  return std::to_string(*s.year) + "-" + twoDigits(*s.month) + "-" + twoDigits(*s.day);
}

// Each option on its own: finite and in range. Combinations are checked later.
void validateOptions(const DaylightSpec& s) {
  if (s.latitude) checkRange("--lat", "latitude", *s.latitude, -90, 90);
  if (s.longitude) checkRange("--lon", "longitude", *s.longitude, -180, 180);
  if (s.timezone) checkRange("--tz", "time zone", *s.timezone, -12, 14);
  if (hasDate(s)) {
    if (!s.year || !s.month || !s.day) fail("--date", "incomplete date (expected YYYY-MM-DD)");
    // The SPA's stated range of validity; dates are proleptic Gregorian, as dayOfYear counts them.
    if (*s.year < -2000 || *s.year > 6000)
      fail("--date", "year " + std::to_string(*s.year) +
                         " is outside -2000..6000 (the solar position algorithm's range)");
    if (*s.month < 1 || *s.month > 12)
      fail("--date", "month " + std::to_string(*s.month) + " is outside 1..12");
    const int days = daysInMonth(*s.year, *s.month);
    if (*s.day < 1 || *s.day > days) {
      std::string why = "date " + dateText(s) + " does not exist";
      if (*s.month == 2 && *s.day == 29)
        why += " (" + std::to_string(*s.year) + " is not a leap year)";
      else
        why += " (month " + std::to_string(*s.month) + " has " + std::to_string(days) + " days)";
      fail("--date", why);
    }
  }
  if (hasTime(s)) {
    if (!s.hour || !s.minute) fail("--time", "incomplete time (expected HH:MM)");
    const int h = *s.hour, m = *s.minute;
    // 24:00 is the end of the day (ISO 8601), as EPW files label their last hour.
    if (h < 0 || h > 24 || m < 0 || m > 59 || (h == 24 && m != 0))
      fail("--time", "time " + twoDigits(h) + ":" + twoDigits(m) + " is outside 00:00..24:00");
  }
  if (s.sun_altitude) checkRange("--sun-altitude", "sun altitude", *s.sun_altitude, -90, 90);
  if (s.sun_azimuth) {
    const double a = *s.sun_azimuth;
    if (!std::isfinite(a))
      fail("--sun-azimuth", "sun azimuth " + num(a) + " is not a finite number");
    if (a < 0 || a >= 360)
      fail("--sun-azimuth", "sun azimuth " + num(a) + " is outside 0..360 (360 excluded)");
  }
  if (s.diffuse_horizontal_lux)
    checkNonNegative("--diffuse-horizontal-lux", "diffuse horizontal illuminance",
                     *s.diffuse_horizontal_lux);
  if (s.direct_normal_lux)
    checkNonNegative("--direct-normal-lux", "direct normal illuminance", *s.direct_normal_lux);
  if (s.dni) {
    checkNonNegative("--dni", "direct normal irradiance", *s.dni);
    if (*s.dni > kMaxDni)
      fail("--dni", "direct normal irradiance " + num(*s.dni) +
                        " W/m2 exceeds the extraterrestrial irradiance (" + num(kMaxDni, 4) +
                        " W/m2 at most)");
  }
  if (s.dhi) checkNonNegative("--dhi", "diffuse horizontal irradiance", *s.dhi);
  // Observed surface dew points lie within about -90..35 deg C.
  checkRange("--dew-point", "dew point", s.dew_point, -90, 40);
  checkRange("--ground-reflectance", "ground reflectance", s.ground_reflectance, 0, 1);
}

struct SunInfo {
  bool known = false;
  double altitude = 0, azimuth = 0;  // radians; azimuth compass
  int day_of_year = 0;               // 0: no date
  std::string from;                  // the option that set the sun, named in errors about it
  bool from_spa = false;
  SpaResult spa;
  double delta_t = 0;
};

const char* const kSunOptions =
    "give --sun-altitude/--sun-azimuth or --lat/--lon/--tz/--date/--time";

SunInfo resolveSun(const DaylightSpec& s) {
  SunInfo sun;
  if (hasDate(s)) sun.day_of_year = dayOfYear(*s.year, *s.month, *s.day);
  const bool direct = s.sun_altitude || s.sun_azimuth;
  if (direct) {
    if (!s.sun_altitude) fail("--sun-altitude", "missing: --sun-azimuth needs --sun-altitude too");
    if (!s.sun_azimuth) fail("--sun-azimuth", "missing: --sun-altitude needs --sun-azimuth too");
    // --date alone does not place the sun (no time, no place), so it may stay for the day of
    // the year; any other place/time option would give a second, conflicting sun.
    const char* other = s.latitude ? "--lat" : s.longitude ? "--lon" : s.timezone ? "--tz"
                      : hasTime(s) ? "--time" : nullptr;
    if (other)
      fail(other, "conflicts with --sun-altitude/--sun-azimuth: give the sun either directly or "
                  "by place and time, not both");
    sun.known = true;
    sun.altitude = *s.sun_altitude * kDeg;
    sun.azimuth = *s.sun_azimuth * kDeg;
    sun.from = "--sun-altitude";
    return sun;
  }
  const bool any = s.latitude || s.longitude || s.timezone || hasDate(s) || hasTime(s);
  if (!any) return sun;
  const std::string together =
      "missing: the sun position from place and time needs --lat, --lon, --tz, --date and --time "
      "together";
  if (!s.latitude) fail("--lat", together);
  if (!s.longitude) fail("--lon", together);
  if (!s.timezone) fail("--tz", together);
  if (!hasDate(s)) fail("--date", together);
  if (!hasTime(s)) fail("--time", together);

  SpaInput in;
  in.year = *s.year;
  in.month = *s.month;
  in.day = *s.day;
  in.hour = *s.hour;  // 24:00 is fine: the SPA adds the hours to the day as a fraction
  in.minute = *s.minute;
  in.second = 0;
  in.timezone = *s.timezone;
  in.latitude = *s.latitude;
  in.longitude = *s.longitude;
  // No site elevation or weather is given on the command line: sea level and the standard
  // atmosphere for the refraction. They move the apparent altitude by ~0.005 deg at most above
  // 10 deg, far below anything a sky model resolves.
  in.elevation = 0;
  in.pressure = 1013.25;
  in.temperature = 12;
  in.delta_t = estimateDeltaT(in.year, in.month);
  sun.delta_t = in.delta_t;
  sun.spa = computeSpa(in);
  sun.from_spa = true;
  sun.known = true;
  // The apparent (refracted) elevation: the direction the light comes from.
  sun.altitude = sun.spa.e * kDeg;
  double az = std::fmod(sun.spa.azimuth, 360.0);
  if (az < 0) az += 360;
  sun.azimuth = az * kDeg;
  sun.from = "--time";
  return sun;
}

[[noreturn]] void sunNotUp(const SunInfo& sun, const std::string& what, const DaylightSpec& spec) {
  std::string when;
  if (spec.year && spec.month && spec.day) {
    char buf[64];
    std::snprintf(buf, sizeof buf, " on %04d-%02d-%02d", *spec.year, *spec.month, *spec.day);
    when = buf;
    if (spec.hour && spec.minute) {
      std::snprintf(buf, sizeof buf, " at %02d:%02d", *spec.hour, *spec.minute);
      when += buf;
    }
  }
  fail(sun.from, "the sun is at altitude " + num(sun.altitude / kDeg, 4) + " deg" + when +
                     ", not above the horizon; " + what);
}

}  // namespace

double iesExtraterrestrialIlluminance(int day_of_year) {
  if (day_of_year <= 0) return 127500.0;  // annual mean: the cosine averages to zero
  return 127500.0 * (1 + 0.034 * std::cos(2 * kPi * (day_of_year - 2) / 365.0));
}

double iesDirectNormalIlluminance(IesSky sky, double sun_altitude, int day_of_year) {
  if (sky == IesSky::Overcast || sun_altitude <= 0) return 0.0;
  const double c = sky == IesSky::Clear ? 0.21 : 0.80;
  // RP-21's air mass is the plane-parallel 1 / sin(altitude); the exponential sends Edn to 0 as
  // the sun sets, so no refinement near the horizon is needed.
  const double m = 1 / std::sin(sun_altitude);
  return iesExtraterrestrialIlluminance(day_of_year) * std::exp(-c * m);
}

double iesSkyHorizontalIlluminance(IesSky sky, double sun_altitude) {
  const double s = std::max(0.0, std::sin(sun_altitude));
  switch (sky) {
    case IesSky::Clear: return 1000.0 * (0.8 + 15.5 * std::sqrt(s));
    case IesSky::PartlyCloudy: return 1000.0 * (0.3 + 45.0 * s);
    case IesSky::Overcast: return 1000.0 * (0.3 + 21.0 * s);
  }
  return 0.0;
}

double genskyOvercastZenithLuminance(double sun_altitude) {
  return std::max(0.0, 1000.0 * (8.6 * std::sin(sun_altitude) + 0.123));
}

double genskyClearZenithLuminance(double sun_altitude, double turbidity) {
  const double a = std::min(sun_altitude, 87.0 * kDeg);
  return std::max(0.0, 1000.0 * ((1.376 * turbidity - 1.81) * std::tan(a) + 0.38));
}

// The choices the models themselves leave open (the table of docs/method.md, section 4.2):
//  - No --sky: cie-overcast at 10 klx diffuse horizontal, no sun, whatever the sun position.
//    An explicit --sky cie-overcast with a known sun uses gensky's Lz instead.
//  - No sun position: fine for the skies whose shape ignores the sun (uniform, cie-overcast,
//    iesna-overcast, cie:1/3/5); their level is then the 10 klx reference. Any other sky is an
//    InputError on --sky.
//  - uniform: 10 klx unless --diffuse-horizontal-lux; no sun unless --direct-normal-lux.
//  - cie:N with the sun up: IES RP-21's level and sun for the type's group (1-5 overcast, 6-10
//    partly cloudy, 11-15 clear); without a sun position, 10 klx and no sun.
//  - IES skies without a date: the annual-mean extraterrestrial illuminance, 127.5 klx (the
//    result does not hinge on a hidden day). Perez without a date: E0 = 1.
//  - cie-clear: gensky's zenith luminance for the sky, the IES RP-21 clear-sky Edn for the sun.
//  - Sun at or below the horizon: never a sun. A sky whose level comes from the sun's altitude
//    (cie-overcast when asked for, cie-clear, iesna-*) needs --diffuse-horizontal-lux then, and
//    perez is refused outright: an error names the mistake (usually a wrong --tz or --time)
//    where a black sky would only give zeros. --direct-normal-lux > 0 with the sun down is an
//    error too.
//  - --date may accompany --sun-altitude/--sun-azimuth, for the day of the year only.
DaylightConditions makeDaylight(const DaylightSpec& spec) {
  validateOptions(spec);
  const SunInfo sun = resolveSun(spec);

  DaylightConditions out;
  out.ground_reflectance = spec.ground_reflectance;
  out.day_of_year = sun.day_of_year;
  auto detail = [&](const std::string& name, double value) {
    out.details.emplace_back(name, value);
  };
  const std::string& name = spec.sky;

  if (name == "none") {
    // Luminous surfaces only. Options that set a daylight level have nothing to act on; saying
    // so beats ignoring them.
    if (spec.diffuse_horizontal_lux) fail("--diffuse-horizontal-lux", "--sky none has no daylight");
    if (spec.direct_normal_lux) fail("--direct-normal-lux", "--sky none has no daylight");
    if (spec.dni) fail("--dni", "--sky none has no daylight");
    if (spec.dhi) fail("--dhi", "--sky none has no daylight");
    out.description = "no daylight (--sky none): luminous surfaces only";
    return out;
  }
  if (name != "perez") {
    if (spec.dni) fail("--dni", "only --sky perez uses --dni/--dhi (this sky is " + name + ")");
    if (spec.dhi) fail("--dhi", "only --sky perez uses --dni/--dhi (this sky is " + name + ")");
  }

  // ---- the sky's shape ----
  std::shared_ptr<const SkyModel> model;
  std::optional<PerezParameters> perez;
  if (name == "perez") {
    if (!spec.dni) fail("--dni", "--sky perez needs --dni and --dhi (W/m2)");
    if (!spec.dhi) fail("--dhi", "--sky perez needs --dni and --dhi (W/m2)");
    if (!sun.known)
      fail("--sky", std::string("perez depends on the sun's position: ") + kSunOptions);
    // The Perez parameters (air mass, the Z^3 term of the clearness, the coefficient
    // polynomials in Z) are defined only for a sun above the horizon; gendaylit refuses such
    // input too. A zero sky instead would make every result silently black.
    if (sun.altitude <= 0)
      sunNotUp(sun, "the perez sky is defined only for a sun above it (use --sky none for a "
                    "night scene)", spec);
    // A black sky under a risen sun is not weather, and epsilon divides by dhi.
    if (*spec.dhi <= 0)
      fail("--dhi", "diffuse horizontal irradiance must be above 0 with the sun up (the Perez "
                    "clearness divides by it)");
    perez = perezFromIrradiance(*spec.dni, *spec.dhi, std::max(0.0, kPi / 2 - sun.altitude),
                                sun.day_of_year, spec.dew_point);
    if (!(perez->integral > 0))
      fail("--dhi", "the Perez model has no positive luminance anywhere for epsilon " +
                        num(perez->epsilon, 4) + ", delta " + num(perez->delta, 4) +
                        " (check --dni/--dhi)");
    model = std::make_shared<PerezSky>(perez->coefficients, sun.altitude, sun.azimuth);
  } else {
    // The models that ignore the sun are built the same way; for those that do not, a missing
    // sun is refused just below, so the stand-in position never shapes a sky.
    model = makeSkyModel(name, sun.known ? sun.altitude : kPi / 2, sun.known ? sun.azimuth : 0.0);
    if (model->sunDirection() && !sun.known)
      fail("--sky", name + " depends on the sun's position: " + kSunOptions);
    // A sky shaped by the sun (or, for the IESNA skies, defined by it) means nothing with the sun
    // down, whatever level it is given: solving one would give a daytime room at night.
    const bool needs_sun = model->sunDirection() || name.rfind("iesna-", 0) == 0;
    if (needs_sun && sun.known && sun.altitude <= 0)
      sunNotUp(sun, "the " + name + " sky needs the sun above the horizon; use --sky none for a "
                    "night scene, or a sky that does not depend on the sun (--sky cie-overcast "
                    "--diffuse-horizontal-lux E) for a given level", spec);
  }

  // ---- its level (diffuse horizontal illuminance) and the sun's direct normal illuminance ----
  const bool default_sky = !spec.sky_given && name == "cie-overcast";
  const bool sun_up = sun.known && sun.altitude > 0;
  const std::string level_from_sun_altitude =
      "the " + name + " sky takes its daylight level from the sun's altitude: give "
      "--diffuse-horizontal-lux, or --sky none for a night scene";
  double diffuse = kDefaultDiffuseLux;
  std::string level_source = "default level";
  double edn = 0;
  std::string sun_source;
  auto fromZenithLuminance = [&](double lz) {
    detail("gensky_zenith_luminance_cd_m2", lz);
    // The level follows from Lz through the model's own shape: E = Lz * integral / lv(zenith).
    return lz * horizontalIntegral(*model) / model->relativeLuminance({0, 0, 1});
  };
  auto ies = [&](IesSky kind, const char* label) {
    if (!spec.diffuse_horizontal_lux) {
      if (!sun_up) sunNotUp(sun, level_from_sun_altitude, spec);
      diffuse = iesSkyHorizontalIlluminance(kind, sun.altitude);
      level_source = "IES RP-21";
    }
    if (kind != IesSky::Overcast)
      detail("ies_extraterrestrial_lux", iesExtraterrestrialIlluminance(sun.day_of_year));
    if (sun_up) detail("ies_sky_horizontal_lux", iesSkyHorizontalIlluminance(kind, sun.altitude));
    if (kind != IesSky::Overcast && sun_up) {
      edn = iesDirectNormalIlluminance(kind, sun.altitude, sun.day_of_year);
      sun_source = label;
    }
  };

  if (name == "perez") {
    diffuse = perez->diffuse_illuminance;
    level_source = "Perez efficacy";
    edn = perez->direct_illuminance;
    sun_source = "Perez efficacy";
  } else if (name == "cie-overcast") {
    // gensky's overcast zenith luminance with a known sun; the default sky, or no sun, keeps
    // the 10 klx reference level.
    if (!spec.diffuse_horizontal_lux && !default_sky && sun.known) {
      if (!sun_up) sunNotUp(sun, level_from_sun_altitude, spec);
      diffuse = fromZenithLuminance(genskyOvercastZenithLuminance(sun.altitude));
      level_source = "gensky zenith luminance";
    }
  } else if (name == "cie-clear") {
    // gensky's clear zenith luminance (turbidity 2.45, altitude clamped to 87 deg in the
    // formula only: the sky's shape and the sun keep the true position, since only tan(a) is
    // singular). gensky's own sun level is replaced by the IES clear-sky Edn, the direct beam
    // that goes with the same Kittler sky in RP-21.
    if (!spec.diffuse_horizontal_lux) {
      if (!sun_up) sunNotUp(sun, level_from_sun_altitude, spec);
      diffuse = fromZenithLuminance(genskyClearZenithLuminance(sun.altitude, kGenskyTurbidity));
      level_source = "gensky zenith luminance";
    }
    if (sun_up) {
      edn = iesDirectNormalIlluminance(IesSky::Clear, sun.altitude, sun.day_of_year);
      sun_source = "IES RP-21 clear";
      detail("ies_extraterrestrial_lux", iesExtraterrestrialIlluminance(sun.day_of_year));
    }
  } else if (name == "iesna-clear") {
    ies(IesSky::Clear, "IES RP-21 clear");
  } else if (name == "iesna-partly-cloudy") {
    ies(IesSky::PartlyCloudy, "IES RP-21 partly cloudy");
  } else if (name == "iesna-overcast") {
    // Without a sun the RP-21 formula has no altitude to work from: the 10 klx reference level.
    if (sun.known || spec.diffuse_horizontal_lux) ies(IesSky::Overcast, "");
  } else if (name.rfind("cie:", 0) == 0 && sun_up) {
    // The CIE general sky standardises relative luminance only. With a sun above the horizon a
    // designer asking for a clear type expects the sunlit room, so the level and the sun come
    // from IES RP-21's availability for the type's group (ISO 15469's descriptions: 1-5
    // overcast, 6-10 intermediate, 11-15 clear). Without a sun position it stays the 10 klx
    // reference with no sun.
    const int type = std::stoi(name.substr(4));
    if (type <= 5) {
      ies(IesSky::Overcast, "");
    } else if (type <= 10) {
      ies(IesSky::PartlyCloudy, "IES RP-21 partly cloudy (cie types 6-10)");
    } else {
      ies(IesSky::Clear, "IES RP-21 clear (cie types 11-15)");
    }
  }
  // uniform has no availability model of its own: 10 klx unless told, and no sun unless
  // --direct-normal-lux gives one.
  if (spec.diffuse_horizontal_lux) {
    diffuse = *spec.diffuse_horizontal_lux;
    level_source = "--diffuse-horizontal-lux";
  }

  if (spec.direct_normal_lux) {
    if (*spec.direct_normal_lux > 0) {
      if (!sun.known)
        fail("--direct-normal-lux", std::string("the sun needs a position: ") + kSunOptions);
      if (!sun_up)
        fail("--direct-normal-lux", "the sun is at altitude " + num(sun.altitude / kDeg, 4) +
                                        " deg, not above the horizon: it cannot shine");
    }
    edn = *spec.direct_normal_lux;
    sun_source = "--direct-normal-lux";
  }

  // ---- assemble ----
  out.sky = std::make_shared<const Sky>(model, diffuse);
  out.diffuse_horizontal = diffuse;
  if (sun.known) {
    out.sun.altitude = sun.altitude;
    out.sun.azimuth = sun.azimuth;
  }
  out.sun.up = sun_up && edn > 0;
  out.sun.direct_normal = out.sun.up ? edn : 0.0;
  out.global_horizontal =
      diffuse + (out.sun.up ? out.sun.direct_normal * std::sin(sun.altitude) : 0.0);
  out.ground_luminance = spec.ground_reflectance * out.global_horizontal / kPi;

  // ---- report ----
  std::vector<std::pair<std::string, double>> model_details = std::move(out.details);
  out.details.clear();
  detail("diffuse_horizontal_lux", out.diffuse_horizontal);
  detail("direct_normal_lux", out.sun.direct_normal);
  detail("global_horizontal_lux", out.global_horizontal);
  detail("zenith_luminance_cd_m2", out.sky->zenithLuminance());
  detail("ground_reflectance", out.ground_reflectance);
  detail("ground_luminance_cd_m2", out.ground_luminance);
  if (sun.known) {
    detail("sun_altitude_deg", sun.altitude / kDeg);
    detail("sun_azimuth_deg", sun.azimuth / kDeg);
  }
  if (sun.day_of_year > 0) detail("day_of_year", sun.day_of_year);
  if (sun.from_spa) {
    detail("spa_zenith_deg", sun.spa.zenith);
    detail("spa_azimuth_deg", sun.spa.azimuth);
    detail("spa_elevation_unrefracted_deg", sun.spa.e0);
    detail("spa_delta_t_s", sun.delta_t);
    detail("spa_equation_of_time_min", sun.spa.eot);
  }
  // 1 when the level is the 10 klx reference rather than a model's or the user's.
  if (level_source == "default level") detail("default_level", 1);
  for (auto& d : model_details) out.details.push_back(std::move(d));
  if (perez) {
    const PerezParameters& p = *perez;
    detail("perez_dni_w_m2", p.dni);
    detail("perez_dhi_w_m2", p.dhi);
    detail("perez_dew_point_c", p.dew_point);
    detail("perez_air_mass", p.air_mass);
    detail("perez_eccentricity", p.eccentricity);
    detail("perez_epsilon", p.epsilon);
    detail("perez_delta", p.delta);
    detail("perez_delta_model", p.delta_model);
    detail("perez_bin", p.bin);
    detail("perez_a", p.coefficients.a);
    detail("perez_b", p.coefficients.b);
    detail("perez_c", p.coefficients.c);
    detail("perez_d", p.coefficients.d);
    detail("perez_e", p.coefficients.e);
    detail("perez_precipitable_water_cm", p.precipitable_water);
    detail("perez_k_global_lm_w", p.k_global);
    detail("perez_k_diffuse_lm_w", p.k_diffuse);
    detail("perez_k_direct_lm_w", p.k_direct);
    detail("perez_global_horizontal_lux", p.global_illuminance);
    detail("perez_diffuse_horizontal_lux", p.diffuse_illuminance);
    detail("perez_direct_normal_lux", p.direct_illuminance);
    detail("perez_zenith_luminance_efficacy_cd_m2", p.zenith_luminance_efficacy);
  }

  std::ostringstream d;
  d << std::fixed;
  d << model->name() << " sky";
  if (perez)
    d << std::setprecision(3) << " (epsilon " << perez->epsilon << ", delta " << perez->delta
      << ", bin " << perez->bin << ")";
  d << std::setprecision(0) << ", " << diffuse << " lx diffuse horizontal (" << level_source
    << ")";
  if (out.sun.up) {
    d << std::setprecision(2) << ", sun at altitude " << sun.altitude / kDeg << " deg azimuth "
      << sun.azimuth / kDeg << " deg, " << std::setprecision(0) << out.sun.direct_normal
      << " lx direct normal (" << sun_source << ")";
  } else if (sun.known && !sun_up) {
    d << std::setprecision(2) << ", sun below the horizon (altitude " << sun.altitude / kDeg
      << " deg)";
  } else if (sun.known && (name == "uniform" || name == "cie:1" || name == "cie:2" ||
                            name == "cie:3" || name == "cie:4" || name == "cie:5") &&
             !spec.direct_normal_lux) {
    d << ", no sun (" << name << " has none unless --direct-normal-lux gives it)";
  } else {
    d << ", no sun";
  }
  out.description = d.str();
  return out;
}

std::string daylightFactorUnavailable(const DaylightConditions& d) {
  if (!d.sky) return "no daylight sky (--sky none)";
  if (d.diffuse_horizontal <= 0) return "the sky's horizontal illuminance is zero";
  if (d.sky->model().sunDirection()) {
    return "the " + d.sky->model().name() +
           " sky's luminance depends on the sun's position; daylight factors are defined under "
           "overcast or uniform skies (--sky cie-overcast)";
  }
  if (d.sun.up) {
    return "the sky has a sun; daylight factors are defined under overcast or uniform skies "
           "with no sun";
  }
  return "";
}

}  // namespace dayflux::sky
