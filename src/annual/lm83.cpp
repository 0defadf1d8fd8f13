#include "annual/lm83.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "core/error.h"

namespace dayflux::annual {

namespace {

const char* const kShading = "LM-83 operable shading";

std::size_t checkedGroupCount(std::size_t groups) {
  if (groups > kMaxShadeGroups) {
    throw InputError(kShading, "",
                     std::to_string(groups) + " window groups with operable shades; at most " +
                         std::to_string(kMaxShadeGroups) +
                         " are supported (every combination of open and closed may be tried)");
  }
  return groups;
}

// A direct illuminance as the search uses it: finite (else our bug), never below 0 lx, so that
// closing a shade can only lower a point's value.
double directValue(float value, std::size_t sensor) {
  if (!std::isfinite(value)) {
    std::ostringstream m;
    m << "direct illuminance " << value << " at sensor " << sensor << " is not finite";
    throw InternalError(m.str());
  }
  return std::max(0.0, static_cast<double>(value));
}

// The hour's inputs, checked, and reduced to what can change the share: the counted sensors
// that are sunlit with every shade open (closing can only darken a point, so no other sensor
// can become sunlit), and the groups that reach at least one of them.
class ShareProblem {
 public:
  ShareProblem(std::span<const float> unshaded, std::span<const std::span<const float>> groups,
               std::span<const std::span<const float>> groups_closed, const std::vector<bool>& counted,
               std::span<const double> areas, const ShadingRule& rule)
      : unshaded_(unshaded), groups_(groups), closed_(groups_closed), rule_(rule) {
    checkSizes(counted, areas);
    for (std::size_t s = 0; s < unshaded.size(); ++s) addSensor(s, counted, areas);
    findReachingGroups();
  }

  std::size_t groupCount() const { return groups_.size(); }
  const std::vector<std::uint32_t>& reachingGroups() const { return reaching_; }

  // Weight of the candidate sensors at or above the threshold with the `closed` groups shut.
  double sunlitWeight(std::uint32_t closed) const {
    double weight = 0;
    for (std::size_t i = 0; i < candidates_.size(); ++i) {
      if (directAt(candidates_[i], closed) >= rule_.direct_threshold) weight += weights_[i];
    }
    return weight;
  }

  // The comparison on weights, not on rounded percentages: 1 of 50 points is exactly 2 %.
  bool withinLimit(double sunlit_weight) const {
    return 100.0 * sunlit_weight <= rule_.max_share * total_weight_;
  }
  double percent(double sunlit_weight) const {
    return total_weight_ > 0 ? 100.0 * sunlit_weight / total_weight_ : 0.0;
  }

 private:
  void checkSizes(const std::vector<bool>& counted, std::span<const double> areas) const {
    const std::size_t n = unshaded_.size();
    for (const auto& g : groups_) DAYFLUX_CHECK_EQ(g.size(), n);
    if (!closed_.empty()) DAYFLUX_CHECK_EQ(closed_.size(), groups_.size());
    for (const auto& g : closed_) DAYFLUX_CHECK_EQ(g.size(), n);
    if (!counted.empty()) DAYFLUX_CHECK_EQ(counted.size(), n);
    if (!areas.empty()) DAYFLUX_CHECK_EQ(areas.size(), n);
  }

  // Checks every value (also of sensors that do not count) so a NaN is never silently skipped.
  void addSensor(std::size_t s, const std::vector<bool>& counted, std::span<const double> areas) {
    const double all_open = directAt(s, 0);
    if (!counted.empty() && !counted[s]) return;
    double weight = 1;
    if (!areas.empty()) {
      DAYFLUX_CHECK(std::isfinite(areas[s]) && areas[s] >= 0);
      weight = areas[s];
    }
    total_weight_ += weight;
    if (weight > 0 && all_open >= rule_.direct_threshold) {
      candidates_.push_back(s);
      weights_.push_back(weight);
    }
  }

  void findReachingGroups() {
    for (std::size_t g = 0; g < groups_.size(); ++g) {
      const bool reaches = std::any_of(candidates_.begin(), candidates_.end(),
                                       [&](std::size_t s) { return groups_[g][s] > 0; });
      if (reaches) reaching_.push_back(static_cast<std::uint32_t>(g));
    }
  }

  // Summed in one fixed order for every combination, so that a point's value with a group
  // open is bit-for-bit the same in every subset that leaves that group open.
  double directAt(std::size_t s, std::uint32_t closed) const {
    double e = directValue(unshaded_[s], s);
    for (std::size_t g = 0; g < groups_.size(); ++g) {
      if (!(closed >> g & 1u)) {
        e += directValue(groups_[g][s], s);
      } else if (!closed_.empty()) {
        e += directValue(closed_[g][s], s);
      }
    }
    return e;
  }

  std::span<const float> unshaded_;
  std::span<const std::span<const float>> groups_, closed_;
  const ShadingRule& rule_;
  std::vector<std::size_t> candidates_;
  std::vector<double> weights_;
  std::vector<std::uint32_t> reaching_;  // group indices, ascending
  double total_weight_ = 0;
};

std::uint32_t allGroups(std::size_t groups) {
  return groups == 0 ? 0u : static_cast<std::uint32_t>((std::uint64_t{1} << groups) - 1);
}

// Spreads a subset of the reaching groups (bit i = i-th reaching group) over the group bits.
// Order-preserving: a lower subset maps to a lower mask, so ties can be broken on either.
std::uint32_t groupMask(std::uint32_t subset, const std::vector<std::uint32_t>& reaching) {
  std::uint32_t mask = 0;
  for (std::size_t i = 0; i < reaching.size(); ++i) {
    if (subset >> i & 1u) mask |= 1u << reaching[i];
  }
  return mask;
}

// The next larger integer with the same number of set bits (Gosper's hack), or 0 past the end.
std::uint32_t nextSameSize(std::uint32_t subset, std::size_t bits) {
  const std::uint32_t lowest = subset & (~subset + 1);
  const std::uint32_t ripple = subset + lowest;
  const std::uint32_t next = (((ripple ^ subset) >> 2) / lowest) | ripple;
  return next < (std::uint32_t{1} << bits) && ripple != 0 ? next : 0;
}

struct Candidate {
  std::uint32_t closed = 0;
  double sunlit_weight = 0;
};

// The best compliant way to close exactly `size` of the reaching groups, if any: the lowest
// sunlit weight, ties to the lowest mask (subsets come in increasing order, so the first one
// found keeps a tie).
std::optional<Candidate> bestOfSize(const ShareProblem& problem, std::size_t size) {
  const auto& reaching = problem.reachingGroups();
  std::optional<Candidate> best;
  for (std::uint32_t subset = (1u << size) - 1; subset != 0;
       subset = nextSameSize(subset, reaching.size())) {
    const std::uint32_t mask = groupMask(subset, reaching);
    const double weight = problem.sunlitWeight(mask);
    if (!problem.withinLimit(weight)) continue;
    if (!best || weight < best->sunlit_weight) best = Candidate{mask, weight};
  }
  return best;
}

// Fewest closed groups first; the caller has made sure that closing them all complies.
Candidate searchCombinations(const ShareProblem& problem) {
  const std::size_t n = problem.reachingGroups().size();
  for (std::size_t size = 1; size <= n; ++size) {
    if (auto best = bestOfSize(problem, size)) return *best;
  }
  DAYFLUX_CHECK(false);  // closing every reaching group complies: the loop returns at size n
  return {};
}

ShadeChoice makeChoice(const ShareProblem& problem, double open_weight, const Candidate& chosen) {
  ShadeChoice choice;
  choice.closed = chosen.closed;
  choice.share_open = problem.percent(open_weight);
  choice.share_chosen = problem.percent(chosen.sunlit_weight);
  choice.within_limit = problem.withinLimit(chosen.sunlit_weight);
  return choice;
}

}  // namespace

void ShadingRule::validate() const {
  if (!std::isfinite(direct_threshold) || !(direct_threshold > 0) || !(max_share >= 0) ||
      !(max_share <= 100)) {
    std::ostringstream s;
    s << "the direct-sun threshold " << direct_threshold << " lx must be positive and the share "
      << max_share << " % must lie in 0..100";
    throw InputError(kShading, "", s.str());
  }
}

ShadeChoice chooseShades(std::span<const float> unshaded_direct,
                         std::span<const std::span<const float>> group_direct,
                         const std::vector<bool>& counted, const ShadingRule& rule,
                         std::span<const double> areas,
                         std::span<const std::span<const float>> group_direct_closed) {
  checkedGroupCount(group_direct.size());
  rule.validate();
  const ShareProblem problem(unshaded_direct, group_direct, group_direct_closed, counted, areas, rule);
  const double open_weight = problem.sunlitWeight(0);
  if (problem.withinLimit(open_weight)) return makeChoice(problem, open_weight, {0, open_weight});
  // Closing can only lower the share, so if closing everything does not reach the limit no
  // combination does: skip the search and close everything, reporting what is left.
  const std::uint32_t all = allGroups(problem.groupCount());
  const double all_closed_weight = problem.sunlitWeight(all);
  if (!problem.withinLimit(all_closed_weight)) {
    return makeChoice(problem, open_weight, {all, all_closed_weight});
  }
  return makeChoice(problem, open_weight, searchCombinations(problem));
}

// ---- the year ----

void Lm83Options::validate() const {
  daylight.validate();
  sun_exposure.validate();
  shading.validate();
}

std::string sdaLabel(const Lm83Result& result) {
  std::ostringstream s;
  s << "sDA" << result.da_threshold << "/" << result.sda_target << "%";
  if (result.operable_shading) {
    s << " (" << result.edition << ", operable shading)";
  } else {
    s << " computed without operable shading";
  }
  return s.str();
}

Lm83Accumulator::Lm83Accumulator(std::size_t sensors, std::size_t groups,
                                 const Lm83Options& options)
    : options_(options),
      daylight_(sensors, options.daylight),
      sun_exposure_(sensors, options.sun_exposure),
      group_closed_hours_(checkedGroupCount(groups), 0) {
  options_.validate();
}

void Lm83Accumulator::addHour(const HourStamp& hour, const ShadeChoice& choice,
                              std::span<const float> total_with_choice,
                              std::span<const float> direct_all_open) {
  DAYFLUX_CHECK_EQ(choice.closed & ~allGroups(group_closed_hours_.size()), 0u);
  daylight_.addHour(hour, total_with_choice);
  sun_exposure_.addHour(hour, direct_all_open);
  if (hour.occupied) countShades(choice);
}

void Lm83Accumulator::addDarkHour(const HourStamp& hour) {
  daylight_.addDarkHour(hour);
  sun_exposure_.addDarkHour(hour);
}

void Lm83Accumulator::countShades(const ShadeChoice& choice) {
  for (std::size_t g = 0; g < group_closed_hours_.size(); ++g) {
    if (choice.closed >> g & 1u) ++group_closed_hours_[g];
  }
  if (choice.closed != 0) ++hours_any_closed_;
  if (!choice.within_limit && !group_closed_hours_.empty()) ++hours_over_limit_;
}

std::vector<std::string> Lm83Accumulator::departures() const {
  std::vector<std::string> out;
  const DaylightOptions& d = options_.daylight;
  const SunExposureOptions& a = options_.sun_exposure;
  const ShadingRule& r = options_.shading;
  std::ostringstream s;
  if (group_closed_hours_.empty()) {
    out.push_back(
        "no window group has an operable shade: sDA computed without operable shading "
        "(LM-83 operates shades wherever direct sun enters)");
  }
  if (d.da_threshold != 300 || d.sda_target != 50) {
    s << "sDA at " << d.da_threshold << " lx / " << d.sda_target << " % instead of 300 lx / 50 %";
    out.push_back(s.str());
    s.str("");
  }
  if (a.direct_threshold != 1000 || a.hours != 250) {
    s << "ASE at " << a.direct_threshold << " lx / " << a.hours << " h instead of 1000 lx / 250 h";
    out.push_back(s.str());
    s.str("");
  }
  if (a.comparison == AseHours::AtLeast) {
    out.push_back(
        "ASE fails a point at 250 h or more (honeybee/LEED tools' count), LM-83 says "
        "more than 250 h");
  }
  if (r.direct_threshold != 1000 || r.max_share != 2) {
    s << "shades close above " << r.max_share << " % of the points at " << r.direct_threshold
      << " lx instead of 2 % at 1000 lx";
    out.push_back(s.str());
    s.str("");
  }
  if (hours_over_limit_ > 0) {
    s << hours_over_limit_ << " occupied hour(s) with more than " << r.max_share
      << " % of the points in direct sun even with every shade closed (sun through windows "
         "without shades)";
    out.push_back(s.str());
  }
  return out;
}

Lm83Result Lm83Accumulator::result(std::span<const double> areas,
                                   const std::vector<bool>& counted) const {
  Lm83Result out;
  out.operable_shading = !group_closed_hours_.empty();
  out.sda = spatialDaylightAutonomy(daylight_, areas, counted);
  out.ase = annualSunlightExposure(sun_exposure_, areas, counted);
  for (const PointDaylight& p : daylight_.points()) {
    out.da.push_back(p.da);
    out.passes_sda.push_back(p.passes_sda);
  }
  for (std::size_t s = 0; s < sun_exposure_.sensors(); ++s)
    out.ase_hours.push_back(sun_exposure_.hoursAbove(s));
  out.fails_ase = sun_exposure_.failing();
  out.group_closed_hours = group_closed_hours_;
  out.hours_any_closed = hours_any_closed_;
  out.hours_over_limit = hours_over_limit_;
  out.occupied_hours = daylight_.occupiedHours();
  out.da_threshold = options_.daylight.da_threshold;
  out.sda_target = options_.daylight.sda_target;
  out.departures = departures();
  return out;
}

}  // namespace dayflux::annual
