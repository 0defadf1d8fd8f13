#pragma once
// From the command line's sky options to the light that falls on the site: the sky (absolute
// luminance), the sun (direction and direct normal illuminance) and the virtual ground.
// Every model either takes --diffuse-horizontal-lux / --direct-normal-lux, or its own
// daylight-availability formulas (IES RP-21 for the IESNA skies; gensky's zenith luminance for
// the traditional CIE skies; the Perez luminous efficacy model for perez from --dni/--dhi).
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sky/sky_model.h"

namespace dayflux::sky {

struct DaylightSpec {
  std::string sky = "cie-overcast";
  // Place and local standard time (all or none of lat/lon/tz/date/time). --date alone may
  // accompany --sun-altitude/--sun-azimuth: it then only gives the day of the year.
  std::optional<double> latitude, longitude, timezone;
  std::optional<int> year, month, day;  // --date YYYY-MM-DD
  std::optional<int> hour, minute;      // --time HH:MM
  // Or the sun directly (degrees; azimuth compass bearing).
  std::optional<double> sun_altitude, sun_azimuth;
  std::optional<double> diffuse_horizontal_lux, direct_normal_lux;
  std::optional<double> dni, dhi;  // W/m2, for perez
  double dew_point = 11.0;         // deg C, precipitable water for the Perez efficacy
  double ground_reflectance = 0.2;
  // True when --sky was on the command line. Without it the sky is cie-overcast at 10 000 lux
  // diffuse horizontal whatever the sun (docs/method.md, section 4.2); an explicit --sky
  // cie-overcast with a known sun takes gensky's zenith luminance instead. Any other sky name
  // counts as given.
  bool sky_given = false;
};

struct SunState {
  bool up = false;            // altitude > 0 and direct normal illuminance > 0
  double altitude = 0;        // radians
  double azimuth = 0;         // compass radians
  double direct_normal = 0;   // lux
  Enu direction() const { return enuFromAltAz(altitude, azimuth); }
};

struct DaylightConditions {
  std::shared_ptr<const Sky> sky;  // null for --sky none
  SunState sun;
  double diffuse_horizontal = 0;   // lux, sky only: the daylight factor's reference
  double global_horizontal = 0;    // lux, sky + sun
  double ground_luminance = 0;     // cd/m2 = rho_g E_global,h / pi
  double ground_reflectance = 0.2;
  std::string description;         // one line for logs and summary.json
  int day_of_year = 0;             // 0 when no date was given
  // Model-specific parameters (Perez epsilon/delta/bin, zenith luminance, efficacies, SPA
  // zenith...) as name/value pairs for summary.json.
  std::vector<std::pair<std::string, double>> details;
};

// Throws InputError("option --x", "", what) for missing, conflicting or out-of-range options.
DaylightConditions makeDaylight(const DaylightSpec& spec);

// A daylight factor (illuminance over the unobstructed horizontal illuminance of the same sky)
// means something only under a sky whose distribution does not depend on the sun and with no
// sun: the uniform sky, the traditional CIE overcast sky, the azimuthally uniform CIE general
// skies (types 1, 3, 5), the IESNA overcast sky. Empty where it is defined; otherwise the
// reason, for summary.json.
std::string daylightFactorUnavailable(const DaylightConditions& daylight);

// ---- daylight availability formulas used by makeDaylight (exposed for the tests) ----

// IES RP-21-1984, daylight availability. Illuminances in lux, sun altitude in radians.
enum class IesSky { Clear, PartlyCloudy, Overcast };
// Extraterrestrial illuminance 127.5 [1 + 0.034 cos(2 pi (J - 2) / 365)] klx for day of year J;
// J = 0 (no date known) gives the annual mean, 127.5 klx.
double iesExtraterrestrialIlluminance(int day_of_year);
// Direct normal Edn = Ext exp(-c m), m = 1 / sin(altitude), c = 0.21 (clear), 0.80 (partly
// cloudy); 0 for the overcast sky and for a sun at or below the horizon.
double iesDirectNormalIlluminance(IesSky sky, double sun_altitude, int day_of_year);
// Unobstructed horizontal sky illuminance Ekh: clear 0.8 + 15.5 sqrt(sin a), partly cloudy
// 0.3 + 45.0 sin a, overcast 0.3 + 21.0 sin a (klx); sin a taken as 0 below the horizon.
double iesSkyHorizontalIlluminance(IesSky sky, double sun_altitude);

// Radiance gensky's zenith luminance (cd/m2), never negative:
// overcast 8.6 sin a + 0.123 kcd/m2; clear (1.376 T - 1.81) tan a + 0.38 kcd/m2 with the
// altitude clamped to 87 deg as gensky does (tan a grows without bound at the zenith).
double genskyOvercastZenithLuminance(double sun_altitude);
double genskyClearZenithLuminance(double sun_altitude, double turbidity = 2.45);

}  // namespace dayflux::sky
