#include "annual/metrics.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"

namespace dayflux::annual {

namespace {

const char* const kThresholds = "annual metric thresholds";

double percent(double part, std::int64_t whole) {
  return whole > 0 ? 100.0 * part / static_cast<double>(whole) : 0.0;
}

}  // namespace

// ---- occupancy ----

void OccupancySchedule::validate() const {
  if (start_hour < 0 || end_hour > 24 || start_hour >= end_hour) {
    throw InputError("occupancy schedule", "",
                     "start hour " + std::to_string(start_hour) + " and end hour " +
                         std::to_string(end_hour) + " must satisfy 0 <= start < end <= 24");
  }
}

std::vector<HourStamp> hourStamps(const Epw& epw, const OccupancySchedule& schedule) {
  schedule.validate();
  std::vector<HourStamp> stamps;
  stamps.reserve(epw.records.size());
  for (const EpwRecord& r : epw.records) {
    stamps.push_back({r.month, r.day, r.hour, schedule.occupied(r.hour)});
  }
  return stamps;
}

std::vector<HourStamp> calendarYear(const OccupancySchedule& schedule, bool leap) {
  schedule.validate();
  static constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  std::vector<HourStamp> stamps;
  stamps.reserve(leap ? 8784 : 8760);
  for (int m = 1; m <= 12; ++m) {
    const int days = kDays[m - 1] + (m == 2 && leap ? 1 : 0);
    for (int d = 1; d <= days; ++d) {
      for (int h = 1; h <= 24; ++h) stamps.push_back({m, d, h, schedule.occupied(h)});
    }
  }
  return stamps;
}

// ---- options ----

void DaylightOptions::validate() const {
  const double all[] = {da_threshold, sda_target, udi_low, udi_high, udi_original_high, udi_split};
  for (double v : all) {
    if (!std::isfinite(v)) throw InputError(kThresholds, "", "a threshold is not a finite number");
  }
  std::ostringstream s;
  if (!(da_threshold > 0)) {
    s << "the DA threshold " << da_threshold << " lx must be positive";
  } else if (sda_target < 0 || sda_target > 100) {
    s << "the sDA target " << sda_target << " % must lie in 0..100";
  } else if (!(udi_low > 0 && udi_low <= udi_split && udi_split <= udi_original_high &&
               udi_original_high <= udi_high)) {
    // The bands are counted as disjoint intervals between these limits, so they must be in
    // order; a zero lower limit would put sun-down hours (0 lx) in the useful band.
    s << "UDI limits must satisfy 0 < low <= split <= original high <= high, got " << udi_low
      << ", " << udi_split << ", " << udi_original_high << ", " << udi_high << " lx";
  } else {
    return;
  }
  throw InputError(kThresholds, "", s.str());
}

void SunExposureOptions::validate() const {
  if (!std::isfinite(direct_threshold) || !(direct_threshold > 0) || hours <= 0) {
    std::ostringstream s;
    s << "ASE needs a positive direct illuminance threshold and hour count, got "
      << direct_threshold << " lx and " << hours << " h";
    throw InputError(kThresholds, "", s.str());
  }
}

// ---- DA, cDA, UDI ----

DaylightAccumulator::DaylightAccumulator(std::size_t sensors, const DaylightOptions& options)
    : options_(options), sensors_(sensors), counts_(sensors) {
  options_.validate();
}

void DaylightAccumulator::addHour(const HourStamp& hour, std::span<const float> illuminance) {
  DAYFLUX_CHECK_EQ(illuminance.size(), sensors_);
  if (!hour.occupied) return;
  ++occupied_;
  // Thresholds as doubles once per hour; the comparisons below are the whole inner loop.
  const double low = options_.udi_low, split = options_.udi_split;
  const double orig = options_.udi_original_high, high = options_.udi_high;
  const double t = options_.da_threshold, inv_t = 1.0 / options_.da_threshold;
  for (std::size_t s = 0; s < sensors_; ++s) {
    const double raw = illuminance[s];
    if (!std::isfinite(raw)) {
      std::ostringstream m;
      m << "illuminance " << raw << " at sensor " << s << " (month " << hour.month << " day "
        << hour.day << " hour " << hour.hour << ") is not finite";
      throw InternalError(m.str());
    }
    const double e = std::max(raw, 0.0);
    Counts& c = counts_[s];
    const int band = e < low ? 0 : e < split ? 1 : e <= orig ? 2 : e <= high ? 3 : 4;
    ++c.band[band];
    if (e >= t) {
      ++c.da;
      c.cda += 1.0;
    } else {
      c.cda += e * inv_t;
    }
  }
}

void DaylightAccumulator::addDarkHour(const HourStamp& hour) {
  if (!hour.occupied) return;
  ++occupied_;
  ++dark_;
}

PointDaylight DaylightAccumulator::point(std::size_t sensor) const {
  DAYFLUX_CHECK_LT(sensor, sensors_);
  const Counts& c = counts_[sensor];
  const std::int64_t n = occupied_;
  const double below = static_cast<double>(c.band[0]) + static_cast<double>(dark_);
  PointDaylight p;
  p.da = percent(c.da, n);
  p.cda = percent(c.cda, n);
  p.udi.fell_short = percent(below, n);
  p.udi.useful = percent(double(c.band[1]) + c.band[2] + c.band[3], n);
  p.udi.exceeded = percent(c.band[4], n);
  p.udi_original.fell_short = p.udi.fell_short;
  p.udi_original.useful = percent(double(c.band[1]) + c.band[2], n);
  p.udi_original.exceeded = percent(double(c.band[3]) + c.band[4], n);
  p.udi_supplementary = percent(c.band[1], n);
  p.udi_autonomous = percent(double(c.band[2]) + c.band[3], n);
  // Decided on the integers: count / n >= target / 100 <=> 100 count >= target n. This keeps
  // the sDA edge (1825 of 3650 hours, exactly 50 %) out of floating-point doubt.
  p.passes_sda = n > 0 && 100.0 * static_cast<double>(c.da) >= options_.sda_target * static_cast<double>(n);
  return p;
}

std::vector<PointDaylight> DaylightAccumulator::points() const {
  std::vector<PointDaylight> out;
  out.reserve(sensors_);
  for (std::size_t s = 0; s < sensors_; ++s) out.push_back(point(s));
  return out;
}

std::vector<bool> DaylightAccumulator::passesSda() const {
  std::vector<bool> out(sensors_);
  for (std::size_t s = 0; s < sensors_; ++s) out[s] = point(s).passes_sda;
  return out;
}

// ---- ASE ----

SunExposureAccumulator::SunExposureAccumulator(std::size_t sensors,
                                               const SunExposureOptions& options)
    : options_(options), hours_above_(sensors, 0) {
  options_.validate();
}

void SunExposureAccumulator::addHour(const HourStamp& hour,
                                     std::span<const float> direct_illuminance) {
  DAYFLUX_CHECK_EQ(direct_illuminance.size(), hours_above_.size());
  // LM-83's analysis period is the same 08:00-18:00 occupied period as sDA's (honeybee's LEED
  // code filters the direct table by that schedule too).
  if (!hour.occupied) return;
  ++occupied_;
  const double t = options_.direct_threshold;
  for (std::size_t s = 0; s < hours_above_.size(); ++s) {
    const double e = direct_illuminance[s];
    if (!std::isfinite(e)) {
      std::ostringstream m;
      m << "direct illuminance " << e << " at sensor " << s << " (month " << hour.month
        << " day " << hour.day << " hour " << hour.hour << ") is not finite";
      throw InternalError(m.str());
    }
    if (e > t) ++hours_above_[s];
  }
}

void SunExposureAccumulator::addDarkHour(const HourStamp& hour) {
  if (hour.occupied) ++occupied_;
}

bool SunExposureAccumulator::fails(std::size_t sensor) const {
  DAYFLUX_CHECK_LT(sensor, hours_above_.size());
  const std::int64_t n = hours_above_[sensor];
  return options_.comparison == AseHours::AtLeast ? n >= options_.hours : n > options_.hours;
}

std::vector<bool> SunExposureAccumulator::failing() const {
  std::vector<bool> out(hours_above_.size());
  for (std::size_t s = 0; s < out.size(); ++s) out[s] = fails(s);
  return out;
}

// ---- spatial ----

double spatialPercentage(const std::vector<bool>& flags, std::span<const double> areas,
                         const std::vector<bool>& counted) {
  if (!areas.empty()) DAYFLUX_CHECK_EQ(areas.size(), flags.size());
  if (!counted.empty()) DAYFLUX_CHECK_EQ(counted.size(), flags.size());
  double total = 0, set = 0;
  for (std::size_t i = 0; i < flags.size(); ++i) {
    if (!counted.empty() && !counted[i]) continue;
    double weight = 1;
    if (!areas.empty()) {
      DAYFLUX_CHECK(std::isfinite(areas[i]) && areas[i] >= 0);
      weight = areas[i];
    }
    total += weight;
    if (flags[i]) set += weight;
  }
  return total > 0 ? 100.0 * set / total : 0.0;
}

double spatialDaylightAutonomy(const DaylightAccumulator& acc, std::span<const double> areas,
                               const std::vector<bool>& counted) {
  return spatialPercentage(acc.passesSda(), areas, counted);
}

double annualSunlightExposure(const SunExposureAccumulator& acc, std::span<const double> areas,
                              const std::vector<bool>& counted) {
  return spatialPercentage(acc.failing(), areas, counted);
}

// ---- dense tables ----

namespace {

// Feeds a sensors x hours row-major table column by column; the column is gathered into one
// buffer so that the accumulators see the same contiguous per-hour span as when streaming.
template <typename Acc>
void feedTable(const IlluminanceTable& table, Acc& acc) {
  const std::size_t nh = table.hours.size();
  DAYFLUX_CHECK_EQ(table.values.size(), table.sensors * nh);
  std::vector<float> column(table.sensors);
  for (std::size_t h = 0; h < nh; ++h) {
    if (!table.hours[h].occupied) continue;
    for (std::size_t s = 0; s < table.sensors; ++s) column[s] = table.values[s * nh + h];
    acc.addHour(table.hours[h], column);
  }
  DAYFLUX_CHECK_GE(table.dark_occupied_hours, 0);
  const HourStamp dark{1, 1, 1, true};
  for (std::int64_t i = 0; i < table.dark_occupied_hours; ++i) acc.addDarkHour(dark);
}

}  // namespace

DaylightAccumulator computeDaylightMetrics(const IlluminanceTable& table,
                                           const DaylightOptions& options) {
  DaylightAccumulator acc(table.sensors, options);
  feedTable(table, acc);
  return acc;
}

SunExposureAccumulator computeSunExposure(const IlluminanceTable& direct_table,
                                          const SunExposureOptions& options) {
  SunExposureAccumulator acc(direct_table.sensors, options);
  feedTable(direct_table, acc);
  return acc;
}

}  // namespace dayflux::annual
