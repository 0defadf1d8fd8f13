#pragma once
// Climate-based daylight metrics from hourly sensor illuminances (docs/method.md, Annual runs;
// IES LM-83-12, Rogers 2006, Nabil and Mardaljevic 2005): DA, cDA, UDI per point; sDA and ASE
// over a grid.
//
// The hourly table (sensors x hours) of an annual run can be large, so the metrics are
// accumulators fed one hour at a time: per sensor they keep a few counters and never the
// illuminances. A dense-table front end (computeDaylightMetrics) is there for small tables and
// the tests.
//
// Hours are the EPW's: a stamp's `hour` (1..24) *ends* the interval, hour 9 is 08:00-09:00 local
// standard time. Only occupied hours count; an occupied hour with the sun down counts as 0 lx at
// every sensor (addDarkHour), so it lowers DA and falls into UDI's "fell short" bin, as honeybee
// does with its sun-down occupied hours.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "annual/epw.h"

namespace dayflux::annual {

struct HourStamp {
  int month = 1, day = 1;
  int hour = 1;  // 1..24, EPW convention: the interval hour-1 .. hour, local standard time
  bool occupied = false;
};

// Occupied from start_hour:00 to end_hour:00 local standard time, every day. The default
// 08:00-18:00 is LM-83's (and honeybee's occupancy_schedule_8_to_6): intervals starting at
// 8, 9, ..., 17, i.e. EPW hours 9..18, 10 h/day, 3650 h in a 365-day year.
struct OccupancySchedule {
  int start_hour = 8;
  int end_hour = 18;
  // Throws InputError("occupancy schedule", "", ...) unless 0 <= start_hour < end_hour <= 24.
  void validate() const;
  bool occupied(int epw_hour) const {
    const int starts = epw_hour - 1;  // the interval starts one hour before its label
    return starts >= start_hour && starts < end_hour;
  }
  int hoursPerDay() const { return end_hour - start_hour; }
};

// Stamps for every record of a weather file, in its order.
std::vector<HourStamp> hourStamps(const Epw& epw, const OccupancySchedule& schedule = {});
// Stamps for a calendar year without a weather file: 8760 hours (8784 when leap).
std::vector<HourStamp> calendarYear(const OccupancySchedule& schedule = {}, bool leap = false);

// ---- DA, cDA, UDI ----

struct DaylightOptions {
  double da_threshold = 300;     // lx; DA counts E >= threshold (inclusive, honeybee da_array2d)
  double sda_target = 50;        // %; a point passes sDA when DA >= target (inclusive)
  double udi_low = 100;          // lx; below: "fell short"
  double udi_high = 3000;        // lx; honeybee's upper limit, above (strict): "exceeded"
  double udi_original_high = 2000;  // lx; Nabil & Mardaljevic's original upper limit
  double udi_split = 300;        // lx; splits useful into supplementary [low, split) and
                                 // autonomous [split, high]
  // Throws InputError("annual metric thresholds", "", ...) unless all are finite and
  // 0 < udi_low <= udi_split <= udi_original_high <= udi_high, da_threshold > 0, 0..100 target.
  void validate() const;
};

// Percentages of the occupied hours; each set of three sums to 100 %.
struct UdiBins {
  double fell_short = 0;  // E < low, including occupied hours with the sun down
  double useful = 0;      // low <= E <= high (both inclusive, honeybee udi_array2d)
  double exceeded = 0;    // E > high
};

struct PointDaylight {
  double da = 0;   // % of occupied hours with E >= da_threshold
  double cda = 0;  // % : mean over occupied hours of min(1, E / da_threshold)
  UdiBins udi;           // low..udi_high (100-3000 lx by default)
  UdiBins udi_original;  // low..udi_original_high (100-2000 lx)
  double udi_supplementary = 0;  // % with low <= E < split (100-300 lx)
  double udi_autonomous = 0;     // % with split <= E <= high (300-3000 lx)
  bool passes_sda = false;       // da >= sda_target, decided on the counts (no rounding)
};

class DaylightAccumulator {
 public:
  explicit DaylightAccumulator(std::size_t sensors, const DaylightOptions& options = {});

  // One hour's total illuminance at every sensor (lx), in sensor order. Unoccupied hours are
  // skipped (they may be fed or not). Throws InternalError for a wrong size or a non-finite
  // value; a negative value (solver round-off) counts as 0 lx.
  void addHour(const HourStamp& hour, std::span<const float> illuminance);
  // An hour with the sun below the horizon: 0 lx everywhere, without building the array.
  void addDarkHour(const HourStamp& hour);

  std::size_t sensors() const { return sensors_; }
  std::int64_t occupiedHours() const { return occupied_; }
  std::int64_t darkOccupiedHours() const { return dark_; }
  // Occupied hours at or above the DA threshold, for exact comparisons.
  std::int64_t hoursAtThreshold(std::size_t sensor) const { return counts_[sensor].da; }

  // Every value is 0 (and passes_sda false) while no occupied hour has been fed.
  PointDaylight point(std::size_t sensor) const;
  std::vector<PointDaylight> points() const;
  std::vector<bool> passesSda() const;
  const DaylightOptions& options() const { return options_; }

 private:
  struct Counts {
    // UDI bands, disjoint: [0, low), [low, split), [split, original_high],
    // (original_high, high], (high, inf). Sun-down hours go to band 0 at the end.
    std::uint32_t band[5] = {0, 0, 0, 0, 0};
    std::uint32_t da = 0;
    double cda = 0;  // sum of min(1, E / threshold)
  };
  DaylightOptions options_;
  std::size_t sensors_;
  std::vector<Counts> counts_;
  std::int64_t occupied_ = 0;
  std::int64_t dark_ = 0;
};

// ---- ASE ----

// LM-83 is usually quoted as "more than 250 hours" (IES LM-83-12; the wording is unconfirmed);
// honeybee-radiance-postprocess fails a point at 250 or more (its ase_array2d used "more than"
// in earlier versions). AtLeast is the default so results match honeybee/LEED tools.
enum class AseHours { AtLeast, MoreThan };

struct SunExposureOptions {
  double direct_threshold = 1000;  // lx; an hour counts when direct-sun E > threshold (strict)
  int hours = 250;                 // the temporal threshold
  AseHours comparison = AseHours::AtLeast;
  // Throws InputError("annual metric thresholds", "", ...) for a non-positive threshold or hours.
  void validate() const;
};

// Fed the *direct-sun-only* illuminance (no sky, no interreflections, blinds open) of occupied
// hours; counts per sensor the hours above the threshold.
class SunExposureAccumulator {
 public:
  explicit SunExposureAccumulator(std::size_t sensors, const SunExposureOptions& options = {});
  void addHour(const HourStamp& hour, std::span<const float> direct_illuminance);
  void addDarkHour(const HourStamp& hour);  // nothing to count; keeps occupiedHours() complete

  std::size_t sensors() const { return hours_above_.size(); }
  std::int64_t occupiedHours() const { return occupied_; }
  std::uint32_t hoursAbove(std::size_t sensor) const { return hours_above_[sensor]; }
  bool fails(std::size_t sensor) const;
  std::vector<bool> failing() const;
  const SunExposureOptions& options() const { return options_; }

 private:
  SunExposureOptions options_;
  std::vector<std::uint32_t> hours_above_;
  std::int64_t occupied_ = 0;
};

// ---- spatial ----

// Percentage (0..100) of the points whose flag is set, or of their area where `areas` (one per
// point, >= 0) is given. 0 for no points or zero total area. `counted` (one per point; empty:
// all) says which points are in the grid at all: a flagged sensor (radiosity/sensors.h) is not,
// so it is in neither the numerator nor the denominator.
double spatialPercentage(const std::vector<bool>& flags, std::span<const double> areas = {},
                         const std::vector<bool>& counted = {});
// sDA300/50%: share of the counted points (area) with DA >= target.
double spatialDaylightAutonomy(const DaylightAccumulator& acc, std::span<const double> areas = {},
                               const std::vector<bool>& counted = {});
// ASE1000,250h: share of the counted points (area) that fail.
double annualSunlightExposure(const SunExposureAccumulator& acc, std::span<const double> areas = {},
                              const std::vector<bool>& counted = {});

// ---- dense tables ----

// A whole table in memory: values[s * hours.size() + h] is sensor s at hour h (sensors x hours,
// row-major, as dctimestep writes it). Sun-down hours may be present as zeros, or left out and
// counted in `dark_occupied_hours` (as honeybee keeps only sun-up hours).
struct IlluminanceTable {
  std::size_t sensors = 0;
  std::vector<HourStamp> hours;
  std::vector<float> values;
  std::int64_t dark_occupied_hours = 0;
};

DaylightAccumulator computeDaylightMetrics(const IlluminanceTable& table,
                                           const DaylightOptions& options = {});
SunExposureAccumulator computeSunExposure(const IlluminanceTable& direct_table,
                                          const SunExposureOptions& options = {});

}  // namespace dayflux::annual
