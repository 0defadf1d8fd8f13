// EN 17037 daylight provision and exposure to sunlight; see en17037.h for what the standard asks
// and how far it was confirmed.
#include "annual/en17037.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "annual/metrics.h"
#include "core/error.h"
#include "sky/solar_position.h"

namespace dayflux::annual::en17037 {

std::vector<std::string> notConfirmed() {
  return {
      "daylight hours: the 4380 hours with the highest global horizontal illuminance, as "
      "honeybee-radiance ranks them; ClimateStudio and a summary of Annex B rank by diffuse "
      "horizontal illuminance instead; the standard's text was not seen",
      "daylight hours: 4380 also in a leap year (8784 hours), as honeybee does",
      "E_v,d,med: the median over the daylight hours, for an even count the mean of the two "
      "middle values",
      "illuminance method: hour-first (per hour over the plane, then >= half the daylight "
      "hours), read from ClimateStudio's description; honeybee counts point-first",
      "illuminance method: inclusive comparisons (E >= target, share >= 50 % / 95 %, hours >= "
      "half), as honeybee's DA and sDA compare",
      "roof openings: target over 95 % of the plane (Table A.2 as summarised)",
      "daylight-factor method: Table A.3 capital values as quoted by public code, three of them "
      "(Athens, London, Reykjavik) agreeing with a second summary; Table A.4 (roof openings with "
      "diffusing material) keys on the median global illuminance",
      "sunlight exposure: minimum sun altitude from Table D.1 known only for Athens 20 deg, "
      "London 12 deg, Reykjavik 6 deg (21 March, 1.5 h level); other latitudes interpolated",
      "sunlight exposure: reference point P in the plane of the opening's inside face, mid-width, "
      ">= 1.2 m above the floor and >= 0.3 m above the sill (Annex D as summarised); placed by "
      "the caller",
      "sunlight exposure: geometric sun altitude (no refraction), whole local standard day at "
      "1-minute steps; openings in different facades cumulate when the caller's visibility test "
      "unites them",
      "sunlight exposure levels 1.5 / 3 / 4 h inclusive (Table A.6 as summarised)",
      "glare: a level holds when DGP is greater than 0.45 / 0.40 / 0.35 in at most 5 % of the "
      "usage time (taken as the occupied hours, --occupancy), read from summaries of Annex C; the "
      "standard's wording (DGP exceeded, or reached) was not seen",
  };
}

// ---- daylight hours ----

std::vector<std::size_t> daylightHours(std::span<const double> global_horizontal_lux,
                                       std::size_t count) {
  for (double v : global_horizontal_lux) DAYFLUX_CHECK(std::isfinite(v));
  if (count > global_horizontal_lux.size()) {
    std::ostringstream s;
    s << "EN 17037 needs " << count << " daylight hours, the weather data hold "
      << global_horizontal_lux.size() << " hours";
    throw InputError("weather file", "", s.str());
  }
  std::vector<std::size_t> order(global_horizontal_lux.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  // Brightest first; the stable sort keeps equal values in time order, so the earlier wins.
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return global_horizontal_lux[a] > global_horizontal_lux[b];
  });
  order.resize(count);
  std::sort(order.begin(), order.end());
  return order;
}

double medianDiffuseHorizontal(std::span<const double> diffuse_horizontal_lux,
                               std::span<const std::size_t> hours) {
  DAYFLUX_CHECK(!hours.empty());
  std::vector<double> values;
  values.reserve(hours.size());
  for (std::size_t h : hours) {
    DAYFLUX_CHECK_LT(h, diffuse_horizontal_lux.size());
    DAYFLUX_CHECK(std::isfinite(diffuse_horizontal_lux[h]));
    values.push_back(diffuse_horizontal_lux[h]);
  }
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// ---- levels ----

const char* levelName(Recommendation level) {
  switch (level) {
    case Recommendation::High: return "high";
    case Recommendation::Medium: return "medium";
    case Recommendation::Minimum: return "minimum";
    case Recommendation::NotMet: break;
  }
  return "not met";
}

double targetSharePct(Openings openings) {
  return openings == Openings::RoofOpenings ? kRoofTargetSharePct : kTargetSharePct;
}

namespace {

// The levels are cumulative: a level counts only when every lower one holds too.
template <typename Levels>
Recommendation highestMet(const Levels& levels) {
  Recommendation highest = Recommendation::NotMet;
  for (std::size_t l = 0; l < levels.size() && levels[l].met; ++l) {
    highest = static_cast<Recommendation>(l + 1);
  }
  return highest;
}

// The same formula as spatialPercentage (metrics.h), so that every share here, per hour or per
// plane, rounds alike; exact whenever the share itself is (10 of 20 points is 50 exactly).
double sharePct(double reached, double total) { return total > 0 ? 100.0 * reached / total : 0.0; }

// "At least half the hours", in integers so that 2190 of 4380 holds exactly.
bool halfOrMore(std::int64_t count, std::int64_t of) { return of > 0 && 2 * count >= of; }

void checkPlaneOptions(std::size_t points, const PlaneOptions& options) {
  if (!options.areas.empty()) DAYFLUX_CHECK_EQ(options.areas.size(), points);
  if (!options.counted.empty()) DAYFLUX_CHECK_EQ(options.counted.size(), points);
  for (double a : options.areas) DAYFLUX_CHECK(std::isfinite(a) && a >= 0);
}

PlaneShares planeShares(const Level& level, const std::vector<bool>& at_target,
                        const std::vector<bool>& at_minimum, const PlaneOptions& options) {
  PlaneShares s{level};
  s.target_share = spatialPercentage(at_target, options.areas, options.counted);
  s.minimum_share = spatialPercentage(at_minimum, options.areas, options.counted);
  s.met = s.target_share >= targetSharePct(options.openings) &&
          s.minimum_share >= kMinimumSharePct;
  return s;
}

}  // namespace

// ---- illuminance method ----

IlluminanceMethod::IlluminanceMethod(std::size_t points, PlaneOptions options)
    : options_(std::move(options)), weights_(points, 1.0), point_hours_(points) {
  checkPlaneOptions(points, options_);
  for (std::size_t p = 0; p < points; ++p) {
    if (!options_.areas.empty()) weights_[p] = options_.areas[p];
    if (!options_.counted.empty() && !options_.counted[p]) weights_[p] = 0;
    total_weight_ += weights_[p];
  }
}

IlluminanceMethod::Thresholds IlluminanceMethod::thresholds() {
  Thresholds t{};
  for (std::size_t l = 0; l < kLevels.size(); ++l) {
    t[2 * l] = kLevels[l].target;
    t[2 * l + 1] = kLevels[l].minimum;
  }
  return t;
}

void IlluminanceMethod::addHour(std::span<const float> reference_plane_lux) {
  DAYFLUX_CHECK_EQ(reference_plane_lux.size(), point_hours_.size());
  static const Thresholds kThresholds = thresholds();
  Thresholds reached_weight{};
  for (std::size_t p = 0; p < point_hours_.size(); ++p) {
    const double lux = reference_plane_lux[p];
    if (!std::isfinite(lux)) {
      std::ostringstream m;
      m << "illuminance " << lux << " at point " << p << " of daylight hour " << hours_
        << " is not finite";
      throw InternalError(m.str());
    }
    for (std::size_t t = 0; t < kThresholds.size(); ++t) {
      if (lux < kThresholds[t]) continue;
      reached_weight[t] += weights_[p];
      ++point_hours_[p][t];
    }
  }
  countPlaneShares(reached_weight);
  ++hours_;
}

void IlluminanceMethod::countPlaneShares(const Thresholds& reached_weight) {
  const double target_share = targetSharePct(options_.openings);
  for (std::size_t l = 0; l < kLevels.size(); ++l) {
    if (sharePct(reached_weight[2 * l], total_weight_) >= target_share) ++target_hours_[l];
    if (sharePct(reached_weight[2 * l + 1], total_weight_) >= kMinimumSharePct) {
      ++minimum_hours_[l];
    }
  }
}

IlluminanceResult IlluminanceMethod::hourFirst() const {
  IlluminanceResult r;
  r.daylight_hours = hours_;
  for (std::size_t l = 0; l < kLevels.size(); ++l) {
    HourCounts& c = r.levels[l];
    c.level = kLevels[l];
    c.target_hours = target_hours_[l];
    c.minimum_hours = minimum_hours_[l];
    c.met = halfOrMore(c.target_hours, hours_) && halfOrMore(c.minimum_hours, hours_);
  }
  r.highest = highestMet(r.levels);
  return r;
}

// honeybee-radiance-postprocess (en17037.py) computes per point the DA at each threshold, then
// the share of points with DA >= 50 % for the target but DA >= 95 % for the minimum target, and
// leaves the verdict to the user. Here both criteria take the point at >= 50 % of the hours and
// the plane shares of the standard, so that only the order differs from hourFirst().
PlaneResult IlluminanceMethod::pointFirst() const {
  PlaneResult r;
  const std::size_t n = point_hours_.size();
  for (std::size_t l = 0; l < kLevels.size(); ++l) {
    std::vector<bool> at_target(n), at_minimum(n);
    for (std::size_t p = 0; p < n; ++p) {
      at_target[p] = halfOrMore(point_hours_[p][2 * l], hours_);
      at_minimum[p] = halfOrMore(point_hours_[p][2 * l + 1], hours_);
    }
    r.levels[l] = planeShares(kLevels[l], at_target, at_minimum, options_);
  }
  r.highest = highestMet(r.levels);
  return r;
}

// ---- daylight-factor method ----

std::array<DaylightFactorTargets, 3> dfTargets(double median_diffuse_lux) {
  if (!(std::isfinite(median_diffuse_lux) && median_diffuse_lux > 0)) {
    std::ostringstream s;
    s << "the median external diffuse illuminance must be a positive number of lux, got "
      << median_diffuse_lux;
    throw InputError("EN 17037 daylight factor method", "", s.str());
  }
  std::array<DaylightFactorTargets, 3> targets;
  for (std::size_t l = 0; l < kLevels.size(); ++l) {
    // Multiplied before dividing, so that round figures stay exact (300 lx of 15000 is 2 %).
    targets[l] = {kLevels[l], kLevels[l].target * 100 / median_diffuse_lux,
                  kLevels[l].minimum * 100 / median_diffuse_lux};
  }
  return targets;
}

PlaneResult evaluateDaylightFactor(std::span<const double> df, double median_diffuse_lux,
                                   const PlaneOptions& options) {
  checkPlaneOptions(df.size(), options);
  for (double d : df) DAYFLUX_CHECK(std::isfinite(d));
  PlaneResult r;
  const auto targets = dfTargets(median_diffuse_lux);
  for (std::size_t l = 0; l < targets.size(); ++l) {
    std::vector<bool> at_target(df.size()), at_minimum(df.size());
    for (std::size_t p = 0; p < df.size(); ++p) {
      at_target[p] = df[p] >= targets[l].target_df;
      at_minimum[p] = df[p] >= targets[l].minimum_df;
    }
    r.levels[l] = planeShares(kLevels[l], at_target, at_minimum, options);
  }
  r.highest = highestMet(r.levels);
  return r;
}

std::span<const CapitalClimate> tableA3Capitals() {
  static constexpr CapitalClimate kCapitals[] = {
      {"Nicosia", 34.88, 18100},    {"Valletta", 35.54, 16500},   {"Athens", 37.90, 19400},
      {"Lisbon", 38.73, 18220},     {"Ankara", 40.12, 19000},     {"Madrid", 40.45, 16900},
      {"Rome", 41.80, 19200},       {"Skopje", 42.00, 15400},     {"Sofia", 42.73, 18700},
      {"Bucharest", 44.50, 18200},  {"Zagreb", 45.48, 17000},     {"Ljubljana", 46.22, 17000},
      {"Bern", 46.25, 16000},       {"Budapest", 47.48, 18100},   {"Vienna", 48.12, 16000},
      {"Bratislava", 48.20, 16300}, {"Paris", 48.73, 15900},      {"Luxembourg", 49.36, 16000},
      {"Prague", 50.10, 14900},     {"Brussels", 50.90, 15000},   {"London", 51.51, 14100},
      {"Warsaw", 52.17, 14700},     {"Amsterdam", 52.30, 14400},  {"Berlin", 52.47, 13900},
      {"Dublin", 53.43, 14900},     {"Vilnius", 54.88, 15300},    {"Copenhagen", 55.63, 14200},
      {"Riga", 56.57, 13600},       {"Tallinn", 59.25, 13600},    {"Stockholm", 59.65, 12100},
      {"Oslo", 59.90, 12400},       {"Helsinki", 60.32, 13500},   {"Reykjavik", 64.13, 11500},
  };
  return kCapitals;
}

// ---- exposure to sunlight ----

SunlightSite sunlightSite(const EpwLocation& location) {
  return {location.latitude, location.longitude, location.time_zone, location.elevation};
}

namespace {

constexpr double kMinutesPerDay = 24 * 60;

bool isLeapYear(int year) { return (year % 4 == 0 && year % 100 != 0) || year % 400 == 0; }

bool inSunlightWindow(int year, int month, int day) {
  if (month == 2) return day >= 1 && day <= (isLeapYear(year) ? 29 : 28);
  return month == 3 && day >= 1 && day <= 21;
}

sky::SpaResult sunAt(const SunlightSite& site, int year, int month, int day, double minute) {
  sky::SpaInput in;
  in.year = year;
  in.month = month;
  in.day = day;
  in.hour = static_cast<int>(minute / 60);
  in.minute = static_cast<int>(minute - 60.0 * in.hour);
  in.second = (minute - 60.0 * in.hour - in.minute) * 60;
  in.timezone = site.time_zone;
  in.latitude = site.latitude;
  in.longitude = site.longitude;
  in.elevation = site.elevation;
  in.delta_t = sky::estimateDeltaT(year, month);
  return sky::computeSpa(in);
}

}  // namespace

void validateSunlightDate(int year, int month, int day) {
  if (inSunlightWindow(year, month, day)) return;
  std::ostringstream s;
  s << "EN 17037 assesses sunlight on a day from 1 February to 21 March; got " << year << "-"
    << month << "-" << day;
  throw InputError("option --sunlight-date", "", s.str());
}

double sunlightExposureHours(const SunlightSite& site, int year, int month, int day,
                             const std::function<bool(const sky::Enu&)>& sun_visible,
                             double minimum_altitude_deg, double step_minutes) {
  validateSunlightDate(year, month, day);
  if (!(minimum_altitude_deg >= -90 && minimum_altitude_deg <= 90)) {
    throw InputError("sunlight exposure", "", "the minimum sun altitude must be -90..90 degrees");
  }
  DAYFLUX_CHECK(step_minutes > 0 && step_minutes <= 60);
  double minutes = 0;
  for (double start = 0; start < kMinutesPerDay; start += step_minutes) {
    const double length = std::min(step_minutes, kMinutesPerDay - start);
    const sky::SpaResult spa = sunAt(site, year, month, day, start + length / 2);
    // The geometric altitude, as the standard's own solar-position formulae (Annex D) give it.
    if (spa.e0 < minimum_altitude_deg) continue;
    if (sun_visible(sky::enuFromAltAz(spa.e0 * sky::kDeg, spa.azimuth * sky::kDeg))) {
      minutes += length;
    }
  }
  return minutes / 60;
}

Recommendation sunlightLevel(double hours) {
  Recommendation level = Recommendation::NotMet;
  for (std::size_t l = 0; l < kSunlightHours.size() && hours >= kSunlightHours[l]; ++l) {
    level = static_cast<Recommendation>(l + 1);
  }
  return level;
}

double minimumSunAltitudeDeg(double latitude_deg) {
  // (latitude, minimum altitude) of Table D.1's Athens, London and Reykjavik. Outside them the
  // nearest value holds; the southern hemisphere mirrors the northern (our assumption).
  static constexpr std::array<std::array<double, 2>, 3> kKnown{{
      {37.90, 20}, {51.51, 12}, {64.13, 6},
  }};
  const double lat = std::abs(latitude_deg);
  if (lat <= kKnown.front()[0]) return kKnown.front()[1];
  for (std::size_t i = 1; i < kKnown.size(); ++i) {
    if (lat > kKnown[i][0]) continue;
    const double f = (lat - kKnown[i - 1][0]) / (kKnown[i][0] - kKnown[i - 1][0]);
    return kKnown[i - 1][1] + f * (kKnown[i][1] - kKnown[i - 1][1]);
  }
  return kKnown.back()[1];
}

// ---- protection from glare ----

GlareCriterion glareCriterion(std::span<const float> dgp_per_usage_hour) {
  GlareCriterion c;
  c.hours = dgp_per_usage_hour.size();
  if (c.hours == 0) return c;
  std::array<std::size_t, 3> above{};
  for (float v : dgp_per_usage_hour) {
    if (std::isnan(v)) throw InternalError("EN 17037 glare: a DGP is NaN");
    // In float, as the DGP is kept: 0.40f lies above the double 0.40 and is not "exceeding" it.
    for (std::size_t l = 0; l < kGlareDgp.size(); ++l) above[l] += v > float(kGlareDgp[l]) ? 1 : 0;
  }
  for (std::size_t l = 0; l < kGlareDgp.size(); ++l) {
    c.percent_above[l] = 100.0 * double(above[l]) / double(c.hours);
    // Compared in whole hours: at most 5 % of them, without rounding the share.
    if (double(above[l]) * 100.0 <= kGlareTimeSharePct * double(c.hours)) c.level = Recommendation(l + 1);
  }
  return c;
}

}  // namespace dayflux::annual::en17037
