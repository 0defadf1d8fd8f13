#pragma once
// IES LM-83-12 sDA300/50% with operable shading, and ASE1000,250h (docs/method.md, Annual runs;
// docs/standards.md, LM-83).
//
// LM-83 computes sDA with the blinds operated hour by hour: in an occupied hour, when more than
// 2 % of the analysis points receive at least 1000 lx of direct sunlight, shades close (IES
// LM-83-12 section 2.2.6, as quoted by users: "blinds shall close whenever more than 2% of the
// analysis points receive direct sunlight"). ASE is computed with every shade open. This file
// holds the hourly decision (chooseShades) and the year's accumulator (Lm83Accumulator); the
// caller simulates the light and gives, per hour, the direct-sun illuminance per window group
// and the total illuminance with the chosen shade states.
//
// Not confirmed (the standard's text was not available): how LM-83 picks *which* shades close
// when the windows are in several groups; the closed shade's optical model (here: it passes no
// beam sunlight, only diffused light, which the caller's totals carry); the wording of ASE's
// hour count (taken as "more than 250 h", see Lm83Options). LM-83-22 (ANSI/IES, approved
// 10 August 2022, published February 2023) supersedes -12; its changes were not seen.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "annual/metrics.h"

namespace dayflux::annual {

// ---- the hourly shading decision ----

// One bit per group in ShadeChoice::closed, and the combination search below is exponential.
inline constexpr std::size_t kMaxShadeGroups = 16;

struct ShadingRule {
  double direct_threshold = 1000;  // lx, inclusive: a point at exactly 1000 lx is sunlit
  double max_share = 2;            // %, shades close when the sunlit share is MORE than this
  // Throws InputError("LM-83 operable shading", "", ...) unless the threshold is positive and
  // finite and the share lies in 0..100.
  void validate() const;
};

struct ShadeChoice {
  std::uint32_t closed = 0;  // bit g set: group g's shade is closed
  double share_open = 0;     // % of the counted points (area) at >= threshold, all shades open
  double share_chosen = 0;   // the same with the chosen shades closed
  // share_chosen <= max_share, decided on the weights (no rounding). False only when even
  // every shade closed leaves too much sun: beam through windows that have no shade.
  bool within_limit = true;
};

// Decides one hour. Per sensor: `unshaded_direct` is the beam-only illuminance (no sky, no
// interreflection) through windows without shades; `group_direct[g]` the same through group g's
// windows with its shade open, and `group_direct_closed[g]` (empty: none) with it closed: no beam
// through a diffusing shade (but an outdoor sensor's own sun), the beam through the tinted pane
// of switched glazing. A point's direct illuminance is unshaded + each group's open or closed
// beam; closing never adds beam. The share counts only sensors with `counted` set (empty:
// all; flagged sensors are out of numerator and denominator), weighted by `areas` (empty: equal).
//
// The combination (LM-83 does not say, as far as could be found):
//  - all-open share <= max_share: nothing closes;
//  - otherwise subsets are searched by increasing number of closed groups; among subsets of one
//    size the lowest resulting share wins, ties to the lowest bitmask; the first size that
//    reaches <= max_share is taken (fewest shades drawn, then least sun);
//  - when no subset reaches it (closing every group still leaves beam through unshaded windows
//    above the limit), every group closes and share_chosen reports the share left.
// honeybee-radiance-postprocess differs: for up to 6 groups (ies/lm.py) it tries every
// combination and keeps the compliant one with the *highest* remaining share, whatever the number
// of groups closed, ties to the combination that keeps the first-listed groups open; with more
// groups, and in its LEED code for any number above one, it closes groups greedily, the group
// lighting most points first, until the share is <= 2 %; where nothing complies its exhaustive
// path leaves all shades open and flags the hour. It also models a closed shade as a
// transmittance multiplier (0.02 in ies/lm.py, 0.05 in leed.py) on the direct light, not as
// removing it.
//
// Cost: the sensors that can change the share (counted, sunlit with all open) times the groups
// that reach them, per subset tried; at most 2^16 subsets, and none when closing every group
// would not help. Throws InputError("LM-83 operable shading", "", ...) for more than
// kMaxShadeGroups groups (naming the count), InternalError for sizes that disagree or a
// non-finite illuminance. Negative values (round-off) count as 0 lx.
ShadeChoice chooseShades(std::span<const float> unshaded_direct,
                         std::span<const std::span<const float>> group_direct,
                         const std::vector<bool>& counted, const ShadingRule& rule = {},
                         std::span<const double> areas = {},
                         std::span<const std::span<const float>> group_direct_closed = {});

// ---- the year ----

inline constexpr const char* kLm83Edition = "IES LM-83-12";

struct Lm83Options {
  DaylightOptions daylight;  // sDA300/50%: DA >= 300 lx, a point passes at DA >= 50 %
  // ASE1000,250h: an hour counts at direct > 1000 lx (strict), a point fails with MORE than
  // 250 such hours, LM-83's wording as usually quoted. metrics.h defaults to AtLeast (fail at
  // 250) to match honeybee and LEED tools; LM-83 compliance uses MoreThan, and the result lists
  // AtLeast as a departure.
  SunExposureOptions sun_exposure{1000, 250, AseHours::MoreThan};
  ShadingRule shading;
  void validate() const;
};

struct Lm83Result {
  std::string edition = kLm83Edition;
  // False when the model has no window group with a shade: sDA is then plain sDA, not LM-83's
  // (use sdaLabel, which says so).
  bool operable_shading = false;
  double sda = 0;  // % of the counted points (area) with DA >= target, shades as chosen
  double ase = 0;  // % of the counted points (area) failing ASE, shades open
  std::vector<double> da;                // per point, %, shades as chosen
  std::vector<bool> passes_sda;           // per point, DA >= target, decided on the counts
  std::vector<std::uint32_t> ase_hours;  // per point: occupied hours above the direct threshold
  std::vector<bool> fails_ase;           // per point, by the options' hour rule
  std::vector<std::int64_t> group_closed_hours;  // per group: occupied hours it was closed
  std::int64_t hours_any_closed = 0;  // occupied hours with at least one shade closed
  // Occupied hours where even every shade closed left more than max_share of the points in
  // direct sun (ShadeChoice::within_limit false); 0 without shade groups, where there is
  // nothing to close.
  std::int64_t hours_over_limit = 0;
  std::int64_t occupied_hours = 0;  // including the sun-down ones
  double da_threshold = 300, sda_target = 50;  // for the label
  // What differs from LM-83-12 in this result: options off the standard's values, no shading,
  // hours the rule could not satisfy. The caller adds its own (e.g. standard time used where
  // the site observes daylight saving).
  std::vector<std::string> departures;
};

// "sDA300/50% (IES LM-83-12, operable shading)" or, without shade groups,
// "sDA300/50% computed without operable shading".
std::string sdaLabel(const Lm83Result& result);

// Fed hour by hour; keeps counters only (DaylightAccumulator and SunExposureAccumulator inside).
class Lm83Accumulator {
 public:
  // Throws InputError as chooseShades for more than kMaxShadeGroups groups, and for invalid
  // options.
  Lm83Accumulator(std::size_t sensors, std::size_t groups, const Lm83Options& options = {});

  // One hour: the choice chooseShades made, the caller's total illuminance with those shades
  // (for sDA), and the direct-sun illuminance with every shade open (for ASE, which LM-83 takes
  // with shades open whatever the hour's choice). Unoccupied hours are skipped. InternalError for
  // a wrong size, a non-finite value or a closed bit beyond the groups.
  void addHour(const HourStamp& hour, const ShadeChoice& choice,
               std::span<const float> total_with_choice, std::span<const float> direct_all_open);
  // An occupied hour with the sun down: 0 lx for DA, no sun for ASE, no shade closed.
  void addDarkHour(const HourStamp& hour);

  // sDA and ASE over the counted points (empty: all), weighted by `areas` (empty: equal).
  Lm83Result result(std::span<const double> areas = {},
                    const std::vector<bool>& counted = {}) const;

  const DaylightAccumulator& daylight() const { return daylight_; }
  const SunExposureAccumulator& sunExposure() const { return sun_exposure_; }

 private:
  void countShades(const ShadeChoice& choice);
  std::vector<std::string> departures() const;

  Lm83Options options_;
  DaylightAccumulator daylight_;
  SunExposureAccumulator sun_exposure_;
  std::vector<std::int64_t> group_closed_hours_;
  std::int64_t hours_any_closed_ = 0;
  std::int64_t hours_over_limit_ = 0;
};

}  // namespace dayflux::annual
