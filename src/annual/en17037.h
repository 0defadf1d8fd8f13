#pragma once
// EN 17037:2018+A1:2021 "Daylight in buildings": daylight provision (illuminance method and
// daylight-factor method) and exposure to sunlight.
//
// The standard's own text was not available. What is here was read from honeybee-radiance and
// honeybee-radiance-postprocess (their source), ClimateStudio's documentation and secondary
// summaries of the standard (docs/standards.md, EN 17037, lists them). Every point that rests
// on a reading rather than on the standard itself is in notConfirmed(), which the output prints.
//
// Daylight provision, illuminance method: the hours are the year's "daylight hours", the 4380
// brightest (daylightHours). For each such hour the reference plane is checked: is the target
// illuminance reached over 50 % of it, and the minimum target over 95 %? A level holds when each
// of the two is so for at least half the daylight hours (2190 of 4380). This is the hour-first
// order, as the standard reads; honeybee evaluates point-first (per point over the hours, then
// over the plane), which gives other answers on some rooms, so both are offered.
//
// Protection from glare: DGP (from the views' fisheyes, annual/annual_glare.h) exceeded for at
// most 5 % of the usage time, thresholds 0.45 / 0.40 / 0.35. View out is not part of this module.
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "annual/epw.h"
#include "sky/direction.h"

namespace dayflux::annual::en17037 {

// What the results rest on that was not confirmed against the standard's text; printed with the
// results so that a reader can weigh them.
std::vector<std::string> notConfirmed();

// ---- daylight hours ----

// Half of a 365-day year: the standard's number of daylight hours.
inline constexpr std::size_t kDaylightHours = 4380;

// The indices, in time order, of the `count` hours with the highest exterior illuminance
// (honeybee ranks the EPW's global horizontal illuminance; see notConfirmed). Ties go to the
// earlier hour, as a stable sort from the brightest down keeps them, so the choice among the
// many hours of equal (often zero) illuminance at the edge is deterministic. Throws InternalError
// for a non-finite value and InputError when the year has fewer than `count` hours.
std::vector<std::size_t> daylightHours(std::span<const double> global_horizontal_lux,
                                       std::size_t count = kDaylightHours);

// The median of the diffuse horizontal illuminance over `hours` (indices into the series): the
// E_v,d,med of the daylight-factor method when `hours` are the daylight hours. For an even count,
// 4380 among them, the mean of the two middle values. Throws InternalError for no hours, an
// index outside the series or a non-finite value.
double medianDiffuseHorizontal(std::span<const double> diffuse_horizontal_lux,
                               std::span<const std::size_t> hours);

// ---- levels ----

// A recommendation level of daylight provision: the target illuminance over part of the plane
// and, for vertical and inclined openings, the minimum target over 95 % of it (lx).
struct Level {
  const char* name = nullptr;
  double target = 0, minimum = 0;
};
inline constexpr std::array<Level, 3> kLevels{{
    {"minimum", 300, 100},
    {"medium", 500, 300},
    {"high", 750, 500},
}};

enum class Recommendation { NotMet, Minimum, Medium, High };
// "high", "medium", "minimum" or "not met".
const char* levelName(Recommendation level);

// The shares of the reference plane each criterion asks for. Roof openings (horizontal openings,
// wholly above the reference plane) ask for the target over 95 % of the plane; their minimum
// target then adds nothing, as E >= target implies E >= minimum.
enum class Openings { VerticalOrInclined, RoofOpenings };
inline constexpr double kTargetSharePct = 50;
inline constexpr double kRoofTargetSharePct = 95;
inline constexpr double kMinimumSharePct = 95;
double targetSharePct(Openings openings);

// The reference plane's points as the caller's grid has them (the 0.5 m band along the walls
// already left out). `areas`: one weight per point (>= 0), empty for equal weights. `counted`:
// one flag per point, empty for all; a point not counted (a flagged sensor) is in neither the
// numerator nor the denominator of a share.
struct PlaneOptions {
  Openings openings = Openings::VerticalOrInclined;
  std::vector<double> areas;
  std::vector<bool> counted;
};

// ---- illuminance method ----

struct HourCounts {
  Level level;
  std::int64_t target_hours = 0;   // hours with E >= target over >= the target share
  std::int64_t minimum_hours = 0;  // hours with E >= minimum target over >= 95 %
  bool met = false;                // both counts >= half the daylight hours
};

struct IlluminanceResult {
  std::int64_t daylight_hours = 0;  // hours fed
  std::array<HourCounts, 3> levels;
  Recommendation highest = Recommendation::NotMet;
};

// Per level, the share of the plane (%) whose points reach the target (the minimum target) for
// >= 50 % of the hours, or, in the daylight-factor method, whose DF reaches D_T (D_TM).
struct PlaneShares {
  Level level;
  double target_share = 0;
  double minimum_share = 0;
  bool met = false;  // target_share >= target share asked, minimum_share >= 95 %
};

struct PlaneResult {
  std::array<PlaneShares, 3> levels;
  Recommendation highest = Recommendation::NotMet;
};

// Fed the reference plane's illuminance hour by hour, for the daylight hours only. Every
// comparison is inclusive: E >= target counts, a share of exactly 50 % (95 %) counts, and 2190
// hours of 4380 count.
class IlluminanceMethod {
 public:
  // Throws InternalError when `areas` or `counted` is given with another size than `points`,
  // or an area is negative or not finite.
  explicit IlluminanceMethod(std::size_t points, PlaneOptions options = {});

  // One daylight hour at every point (lx), in point order. Throws InternalError for a wrong size
  // or a non-finite value; a negative value (solver round-off) is below every target, as 0 lx.
  void addHour(std::span<const float> reference_plane_lux);

  std::size_t points() const { return point_hours_.size(); }
  std::int64_t hours() const { return hours_; }

  // The standard's order: per hour over the plane, then over the hours.
  IlluminanceResult hourFirst() const;
  // honeybee's order, for comparison: per point over the hours (at target for >= 50 % of them),
  // then over the plane (target share, and 95 % for the minimum target).
  PlaneResult pointFirst() const;

 private:
  // Per point, the hours at or above each level's target [2 l] and minimum target [2 l + 1].
  using Thresholds = std::array<double, 2 * kLevels.size()>;
  using PointHours = std::array<std::uint32_t, 2 * kLevels.size()>;
  static Thresholds thresholds();

  void countPlaneShares(const Thresholds& reached_weight);

  PlaneOptions options_;
  std::vector<double> weights_;  // per point: its area, or 1; 0 when not counted
  double total_weight_ = 0;
  std::vector<PointHours> point_hours_;
  std::array<std::int64_t, kLevels.size()> target_hours_{};
  std::array<std::int64_t, kLevels.size()> minimum_hours_{};
  std::int64_t hours_ = 0;
};

// ---- daylight-factor method ----

// D_T = E_T / E_v,d,med x 100 and D_TM = E_TM / E_v,d,med x 100 (%). For roof openings with
// diffusing material the standard's Table A.4 keys the same conversion on the median *global*
// illuminance (as read); pass that one then.
struct DaylightFactorTargets {
  Level level;
  double target_df = 0;   // D_T, %
  double minimum_df = 0;  // D_TM, %
};
// Throws InputError for a median that is not a positive number of lux.
std::array<DaylightFactorTargets, 3> dfTargets(double median_diffuse_lux);

// A level holds when DF >= D_T over the target share of the plane (50 %, roof openings 95 %)
// and DF >= D_TM over 95 % of it. `df` is one daylight factor (%) per point.
PlaneResult evaluateDaylightFactor(std::span<const double> df, double median_diffuse_lux,
                                   const PlaneOptions& options = {});

// The E_v,d,med of the CEN capitals (Table A.3 as quoted; see notConfirmed), for a site without
// a weather file.
struct CapitalClimate {
  const char* city;
  double latitude;
  double median_diffuse_lux;
};
std::span<const CapitalClimate> tableA3Capitals();

// ---- exposure to sunlight ----

struct SunlightSite {
  double latitude = 0;   // degrees, north positive
  double longitude = 0;  // degrees, east positive
  double time_zone = 0;  // hours east of UTC of the local standard time
  double elevation = 0;  // metres
};
SunlightSite sunlightSite(const EpwLocation& location);

// Throws InputError("option --sunlight-date", ...) unless the date is a real date from 1 February
// to 21 March, both included.
void validateSunlightDate(int year, int month, int day);

// Hours of the day during which the sun stands at or above `minimum_altitude_deg` and
// `sun_visible` (the caller's trace from the reference point towards the sun, true when nothing
// blocks it) says it is seen. The day is the local standard calendar day, sampled every
// `step_minutes` at the middle of each step. Throws as validateSunlightDate; InputError for a
// minimum altitude outside -90..90 degrees; InternalError for a step not in (0, 60] minutes.
double sunlightExposureHours(const SunlightSite& site, int year, int month, int day,
                             const std::function<bool(const sky::Enu&)>& sun_visible,
                             double minimum_altitude_deg, double step_minutes = 1);

// Sunlight hours asked for by level: minimum, medium, high.
inline constexpr std::array<double, 3> kSunlightHours{1.5, 3.0, 4.0};
Recommendation sunlightLevel(double hours);

// The minimum sun altitude (degrees) for a latitude, interpolated between the few values of the
// standard's Table D.1 that were found (for 21 March and the 1.5 h level). A stand-in until the
// table is confirmed: the caller should let the user give the value instead.
double minimumSunAltitudeDeg(double latitude_deg);

// ---- protection from glare ----

// A level's DGP that must not be exceeded for more than kGlareTimeSharePct of the usage time:
// minimum, medium, high (kLevels' order).
inline constexpr std::array<double, 3> kGlareDgp{0.45, 0.40, 0.35};
inline constexpr double kGlareTimeSharePct = 5;

struct GlareCriterion {
  Recommendation level = Recommendation::NotMet;
  std::array<double, 3> percent_above{};  // % of the hours with DGP above each kGlareDgp
  std::size_t hours = 0;
};

// The glare level of a view from its DGP in every hour of the usage time: a level holds when DGP
// exceeds (is greater than) its threshold in at most 5 % of the hours. No hours: not met. Throws
// InternalError for a NaN.
GlareCriterion glareCriterion(std::span<const float> dgp_per_usage_hour);

}  // namespace dayflux::annual::en17037
