// IES LM-83-12 on hand-made inputs whose answers are known exactly: the 2 % shading rule at its
// edges (share and 1000 lx), the choice among window groups, flagged sensors, sDA with and
// without shades on a four-hour year, ASE at 1000 lx and 250 h with the shades ignored, and the
// occupied period on local clock time across the US and EU daylight-saving changes.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "annual/annual_glare.h"
#include "annual/clock_time.h"
#include "annual/epw.h"
#include "annual/lm83.h"
#include "annual/metrics.h"
#include "annual/standards_year.h"
#include "core/error.h"

using namespace dayflux::annual;

#define CHECK_NEAR(a, b, tol)                                                                 \
  CHECK_MESSAGE(std::abs((a) - (b)) <= (tol), #a " = " << (a) << ", expected " << (b) << " +- " \
                                                       << (tol))

namespace {

// `n` sensors at 0 lx except the listed (sensor, lx) pairs.
std::vector<float> lit(std::size_t n, std::vector<std::pair<std::size_t, float>> values) {
  std::vector<float> out(n, 0.0f);
  for (const auto& [s, e] : values) out[s] = e;
  return out;
}

ShadeChoice choose(const std::vector<float>& unshaded,
                   const std::vector<std::vector<float>>& groups,
                   const std::vector<bool>& counted = {}, std::span<const double> areas = {}) {
  std::vector<std::span<const float>> spans(groups.begin(), groups.end());
  return chooseShades(unshaded, spans, counted, {}, areas);
}

// A 365-day weather file with only what clockTimeStamps reads: dates, hours, time zone.
Epw syntheticYear(int year, double time_zone) {
  static constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  Epw epw;
  epw.location.time_zone = time_zone;
  for (int m = 1; m <= 12; ++m) {
    for (int d = 1; d <= kDays[m - 1]; ++d) {
      for (int h = 1; h <= 24; ++h) {
        EpwRecord r;
        r.year = year;
        r.month = m;
        r.day = d;
        r.hour = h;
        epw.records.push_back(r);
      }
    }
  }
  return epw;
}

std::size_t countOccupied(const std::vector<HourStamp>& stamps) {
  std::size_t n = 0;
  for (const auto& s : stamps) n += s.occupied ? 1 : 0;
  return n;
}

// The EPW hour labels (1..24, standard time) occupied on one date.
std::vector<int> occupiedOn(const std::vector<HourStamp>& stamps, int month, int day) {
  std::vector<int> hours;
  for (const auto& s : stamps) {
    if (s.month == month && s.day == day && s.occupied) hours.push_back(s.hour);
  }
  return hours;
}

std::vector<int> range(int first, int last) {
  std::vector<int> out;
  for (int h = first; h <= last; ++h) out.push_back(h);
  return out;
}

const std::vector<int> kStandardDay = range(9, 18);  // 08:00-18:00 standard: EPW 9..18
const std::vector<int> kSummerDay = range(8, 17);    // 08:00-18:00 daylight: EPW 8..17

bool contains(const std::vector<std::string>& lines, const std::string& part) {
  for (const auto& l : lines) {
    if (l.find(part) != std::string::npos) return true;
  }
  return false;
}

}  // namespace

// ---- the shading rule ----

TEST_CASE("lm83: shades close exactly when more than 2 % of 50 sensors reach 1000 lx") {
  const std::size_t n = 50;
  const std::vector<float> none(n, 0.0f);

  SUBCASE("1 of 50 at 1000 lx is 2 %: stays open") {
    const ShadeChoice c = choose(none, {lit(n, {{7, 1000.0f}})});
    CHECK(c.closed == 0u);
    CHECK(c.share_open == 2.0);
    CHECK(c.share_chosen == 2.0);
    CHECK(c.within_limit);
  }
  SUBCASE("2 of 50 at exactly 1000 lx is 4 %: closes") {
    const ShadeChoice c = choose(none, {lit(n, {{7, 1000.0f}, {8, 1000.0f}})});
    CHECK(c.closed == 1u);
    CHECK(c.share_open == 4.0);
    CHECK(c.share_chosen == 0.0);
    CHECK(c.within_limit);
  }
  SUBCASE("1 of 49 is 2.04 %: closes, though it rounds to 2 %") {
    const std::vector<float> none49(49, 0.0f);
    const ShadeChoice c = choose(none49, {lit(49, {{7, 1000.0f}})});
    CHECK(c.closed == 1u);
    CHECK_NEAR(c.share_open, 100.0 / 49.0, 1e-12);
  }
  SUBCASE("1000 lx and 999.9 lx: only one counts, stays open") {
    const ShadeChoice c = choose(none, {lit(n, {{7, 1000.0f}, {8, 999.9f}})});
    CHECK(c.closed == 0u);
    CHECK(c.share_open == 2.0);
  }
  SUBCASE("a point's direct sun is the unshaded windows' plus the open groups'") {
    // Sensor 8: 600 lx through an unshaded window + 400 lx through the group = 1000 lx.
    const ShadeChoice c = choose(lit(n, {{8, 600.0f}}), {lit(n, {{7, 1500.0f}, {8, 400.0f}})});
    CHECK(c.closed == 1u);
    CHECK(c.share_open == 4.0);
    CHECK(c.share_chosen == 0.0);  // closed: sensor 8 keeps 600 lx, below the threshold
  }
  SUBCASE("no sun: nothing closes") {
    const ShadeChoice c = choose(none, {none, none});
    CHECK(c.closed == 0u);
    CHECK(c.share_open == 0.0);
  }
}

TEST_CASE("lm83: of two groups, the one that brings the share down closes, the other stays open") {
  const std::size_t n = 50;
  const std::vector<float> none(n, 0.0f);
  // Group 0 lights one point (2 %), group 1 three (6 %): 8 % open. Closing group 0 leaves 6 %,
  // closing group 1 leaves 2 %: group 1 closes although group 0 has the lower bit.
  const auto g0 = lit(n, {{0, 5000.0f}});
  const auto g1 = lit(n, {{1, 5000.0f}, {2, 5000.0f}, {3, 5000.0f}});
  const ShadeChoice c = choose(none, {g0, g1});
  CHECK(c.closed == 0b10u);
  CHECK(c.share_open == 8.0);
  CHECK(c.share_chosen == 2.0);

  // The same with the groups swapped: the bit follows the offender.
  CHECK(choose(none, {g1, g0}).closed == 0b01u);
}

TEST_CASE("lm83: of two complying single groups the lower share wins; on a tie, the lower bit") {
  const std::size_t n = 100;  // 2 points = 2 %
  const std::vector<float> none(n, 0.0f);
  SUBCASE("lower share wins over lower bit") {
    // s0 by group 0; s1 by group 1; s2 needs both (600 + 600); s3 needs group 1 and the
    // unshaded window (500 + 500). Open: 4 %. Close group 0: s1, s3 = 2 % (complies);
    // close group 1: s0 = 1 % (complies, lower): group 1 closes.
    const auto unshaded = lit(n, {{3, 500.0f}});
    const auto g0 = lit(n, {{0, 2000.0f}, {2, 600.0f}});
    const auto g1 = lit(n, {{1, 2000.0f}, {2, 600.0f}, {3, 500.0f}});
    const ShadeChoice c = choose(unshaded, {g0, g1});
    CHECK(c.share_open == 4.0);
    CHECK(c.closed == 0b10u);
    CHECK(c.share_chosen == 1.0);
  }
  SUBCASE("equal shares: the lowest bitmask") {
    // s0 by group 0, s1 by group 1, s2 by both together: 3 % open; either closing leaves 1 %.
    const auto g0 = lit(n, {{0, 2000.0f}, {2, 600.0f}});
    const auto g1 = lit(n, {{1, 2000.0f}, {2, 600.0f}});
    const auto g2 = lit(n, {});  // reaches no sunlit point: never chosen
    const ShadeChoice c = choose(none, {g2, g0, g1});
    CHECK(c.share_open == 3.0);
    CHECK(c.closed == 0b010u);
    CHECK(c.share_chosen == 1.0);
  }
}

TEST_CASE("lm83: when no single group suffices, the fewest groups that do close") {
  const std::size_t n = 50;
  const std::vector<float> none(n, 0.0f);
  SUBCASE("both must close") {
    const auto g0 = lit(n, {{0, 3000.0f}, {1, 3000.0f}});
    const auto g1 = lit(n, {{2, 3000.0f}, {3, 3000.0f}});
    const ShadeChoice c = choose(none, {g0, g1});
    CHECK(c.share_open == 8.0);
    CHECK(c.closed == 0b11u);
    CHECK(c.share_chosen == 0.0);
    CHECK(c.within_limit);
  }
  SUBCASE("two of three, the pair with the least sun") {
    // 3 + 4 + 1 points = 16 %. Singles leave 10, 8, 14 %. Pairs: {0,1} leaves 1 point (2 %),
    // {0,2} 4 points, {1,2} 3 points: {0,1}, and group 2 stays open.
    const auto g0 = lit(n, {{0, 2000.0f}, {1, 2000.0f}, {2, 2000.0f}});
    const auto g1 = lit(n, {{3, 2000.0f}, {4, 2000.0f}, {5, 2000.0f}, {6, 2000.0f}});
    const auto g2 = lit(n, {{7, 2000.0f}});
    const ShadeChoice c = choose(none, {g0, g1, g2});
    CHECK(c.share_open == 16.0);
    CHECK(c.closed == 0b011u);
    CHECK(c.share_chosen == 2.0);
  }
}

TEST_CASE("lm83: sun through unshaded windows alone above 2 %: every group closes, share told") {
  const std::size_t n = 50;
  const auto unshaded = lit(n, {{0, 2000.0f}, {1, 2000.0f}, {2, 2000.0f}});  // 6 % regardless
  const auto g0 = lit(n, {{3, 2000.0f}});
  const auto g1 = lit(n, {{4, 2000.0f}});
  const auto g2 = lit(n, {});  // even the group that reaches no point closes
  const ShadeChoice c = choose(unshaded, {g0, g1, g2});
  CHECK(c.share_open == 10.0);
  CHECK(c.closed == 0b111u);
  CHECK(c.share_chosen == 6.0);
  CHECK_FALSE(c.within_limit);
}

TEST_CASE("lm83: flagged sensors are out of the share, areas weight it") {
  // 51 sensors, two sunlit, one of them flagged: 1 of 50 counted = 2 %, open. Counting all 51
  // it would be 2 of 51 = 3.9 %, closed.
  const std::size_t n = 51;
  const std::vector<float> none(n, 0.0f);
  const auto g0 = lit(n, {{0, 1200.0f}, {50, 1200.0f}});
  std::vector<bool> counted(n, true);
  counted[50] = false;
  const ShadeChoice flagged = choose(none, {g0}, counted);
  CHECK(flagged.closed == 0u);
  CHECK(flagged.share_open == 2.0);
  const ShadeChoice all = choose(none, {g0});
  CHECK(all.closed == 1u);
  CHECK_NEAR(all.share_open, 200.0 / 51.0, 1e-12);

  // Areas: the sunlit point carries 1 % or 97 % of the floor.
  const std::vector<double> areas = {1, 1, 1, 97};
  const std::vector<float> dark4(4, 0.0f);
  CHECK(choose(dark4, {lit(4, {{0, 5000.0f}})}, {}, areas).closed == 0u);
  const ShadeChoice big = choose(dark4, {lit(4, {{3, 5000.0f}})}, {}, areas);
  CHECK(big.closed == 1u);
  CHECK(big.share_open == 97.0);
}

TEST_CASE("lm83: more than 16 groups is an input error naming the count; bad sizes are ours") {
  const std::vector<float> none(4, 0.0f);
  const std::vector<std::vector<float>> seventeen(17, none);
  try {
    choose(none, seventeen);
    FAIL("expected an InputError");
  } catch (const dayflux::InputError& e) {
    CHECK(std::string(e.what()).find("17") != std::string::npos);
  }
  CHECK_NOTHROW(choose(none, std::vector<std::vector<float>>(16, none)));
  CHECK_THROWS_AS(Lm83Accumulator(4, 17), dayflux::InputError);
  CHECK_THROWS_AS(choose(none, {std::vector<float>(3, 0.0f)}), dayflux::InternalError);
  CHECK_THROWS_AS(choose(none, {none}, std::vector<bool>(3, true)), dayflux::InternalError);
  CHECK_THROWS_AS(choose(none, {lit(4, {{1, NAN}})}), dayflux::InternalError);
  ShadingRule bad;
  bad.max_share = -1;
  CHECK_THROWS_AS(bad.validate(), dayflux::InputError);
}

TEST_CASE("lm83: sixteen groups, fifteen of which must close") {
  // Each group lights one of 16 points out of 50; only one may stay lit (2 %). The search goes
  // through every size from 1 to 15 (65 534 subsets), the worst case short of all closing.
  const std::size_t n = 50;
  const std::vector<float> none(n, 0.0f);
  std::vector<std::vector<float>> groups;
  for (std::size_t g = 0; g < 16; ++g) groups.push_back(lit(n, {{g, 3000.0f}}));
  const ShadeChoice c = choose(none, groups);
  CHECK(c.share_open == 32.0);
  CHECK(c.share_chosen == 2.0);
  // All size-15 subsets leave 2 %: the lowest mask is the one that leaves group 15 open.
  CHECK(c.closed == 0x7FFFu);
}

// ---- the year ----

TEST_CASE("lm83: sDA with operable shades <= sDA without, on a four-hour year") {
  // Four sensors, one group; every sunlit hour has s0 in sun (25 % of the points): shades close.
  //   hour     direct (s0)   totals open               totals closed
  //   sunny    5000          8000, 600, 400, 200       500, 250, 150, 80
  //   overcast    0           700, 350, 310, 100       (open)
  //   sunny    5000          as above                  as above
  //   overcast    0           900, 400, 250, 120       (open)
  // Open:   DA = 100, 100, 75, 0    -> sDA 3/4 = 75 %
  // Shaded: DA = 100, 50, 25, 0     -> s1 at exactly 50 % passes: sDA 2/4 = 50 %
  const std::vector<float> sun = {5000, 0, 0, 0}, no_sun = {0, 0, 0, 0};
  const std::vector<float> sunny_open = {8000, 600, 400, 200}, sunny_closed = {500, 250, 150, 80};
  const std::vector<float> overcast1 = {700, 350, 310, 100}, overcast2 = {900, 400, 250, 120};
  struct Hour {
    const std::vector<float>& direct;
    const std::vector<float>& open;
    const std::vector<float>& closed;
  };
  const std::vector<Hour> year = {{sun, sunny_open, sunny_closed},
                                  {no_sun, overcast1, overcast1},
                                  {sun, sunny_open, sunny_closed},
                                  {no_sun, overcast2, overcast2}};
  Lm83Accumulator lm83(4, 1);
  DaylightAccumulator unshaded(4);
  const HourStamp occupied{6, 21, 12, true};
  for (const Hour& h : year) {
    const std::vector<std::span<const float>> groups = {h.direct};
    const ShadeChoice c = chooseShades(no_sun, groups, {});
    lm83.addHour(occupied, c, c.closed ? h.closed : h.open, h.direct);
    unshaded.addHour(occupied, h.open);
  }
  // An unoccupied hour with sun and absurd totals: it must not count, nor close anything.
  const std::vector<float> absurd(4, 1e6f);
  lm83.addHour({6, 21, 3, false}, ShadeChoice{1, 100, 0, true}, absurd, absurd);

  const Lm83Result r = lm83.result();
  CHECK(r.operable_shading);
  CHECK(r.edition == "IES LM-83-12");
  CHECK(r.occupied_hours == 4);
  CHECK(r.da == std::vector<double>{100, 50, 25, 0});
  CHECK(r.sda == 50.0);
  CHECK(spatialDaylightAutonomy(unshaded) == 75.0);
  CHECK(r.sda <= spatialDaylightAutonomy(unshaded));
  CHECK(r.group_closed_hours == std::vector<std::int64_t>{2});
  CHECK(r.hours_any_closed == 2);
  CHECK(r.hours_over_limit == 0);
  CHECK(r.ase_hours == std::vector<std::uint32_t>{2, 0, 0, 0});
  CHECK(r.ase == 0.0);
  CHECK(r.departures.empty());
  CHECK(sdaLabel(r) == "sDA300/50% (IES LM-83-12, operable shading)");
}

TEST_CASE("lm83: ASE ignores the shades, counts > 1000 lx and fails at more than 250 h") {
  // s0: 1001 lx for 250 h (passes in LM-83 mode); s1: 1001 lx for 251 h (fails);
  // s2: exactly 1000 lx every hour (never counts). 260 occupied hours; the shades close in
  // every other hour in one run and never in the other: ASE must not see the difference.
  std::vector<HourStamp> hours;
  for (const HourStamp& h : calendarYear()) {
    if (h.occupied && hours.size() < 260) hours.push_back(h);
  }
  Lm83Accumulator shaded(3, 1), open(3, 1);
  Lm83Options honeybee_count;
  honeybee_count.sun_exposure.comparison = AseHours::AtLeast;
  Lm83Accumulator at_least(3, 1, honeybee_count);
  const std::vector<float> total = {500, 500, 500};
  for (std::size_t i = 0; i < hours.size(); ++i) {
    const std::vector<float> direct = {i < 250 ? 1001.0f : 0.0f, i < 251 ? 1001.0f : 0.0f, 1000.0f};
    const ShadeChoice closed{1, 66.7, 0, true};
    shaded.addHour(hours[i], i % 2 ? closed : ShadeChoice{}, total, direct);
    open.addHour(hours[i], ShadeChoice{}, total, direct);
    at_least.addHour(hours[i], ShadeChoice{}, total, direct);
  }
  const Lm83Result a = shaded.result(), b = open.result(), c = at_least.result();
  CHECK(a.ase_hours == std::vector<std::uint32_t>{250, 251, 0});
  CHECK(b.ase_hours == a.ase_hours);
  CHECK_NEAR(a.ase, 100.0 / 3.0, 1e-12);
  CHECK(b.ase == a.ase);
  CHECK(a.group_closed_hours == std::vector<std::int64_t>{130});
  CHECK(b.group_closed_hours == std::vector<std::int64_t>{0});
  // honeybee's count fails s0 too, and the result says it is not LM-83's.
  CHECK_NEAR(c.ase, 200.0 / 3.0, 1e-12);
  CHECK(contains(c.departures, "250 h or more"));
  CHECK(a.departures.empty());
}

TEST_CASE("lm83: without window groups the result says sDA was computed without shading") {
  Lm83Accumulator acc(2, 0);
  const std::vector<float> total = {400, 100}, direct = {2000, 0};
  acc.addHour({3, 1, 12, true}, ShadeChoice{}, total, direct);
  acc.addDarkHour({3, 1, 20, true});
  const Lm83Result r = acc.result();
  CHECK_FALSE(r.operable_shading);
  CHECK(sdaLabel(r) == "sDA300/50% computed without operable shading");
  CHECK(contains(r.departures, "without operable shading"));
  CHECK(r.occupied_hours == 2);
  CHECK(r.da == std::vector<double>{50, 0});
  CHECK(r.sda == 50.0);
  CHECK(r.group_closed_hours.empty());
  // A closed bit with no group to close is our bug.
  CHECK_THROWS_AS(acc.addHour({3, 1, 13, true}, ShadeChoice{1, 0, 0, true}, total, direct),
                  dayflux::InternalError);
}

TEST_CASE("lm83: departures: options off LM-83 and hours the rule could not satisfy") {
  Lm83Options options;
  options.daylight.da_threshold = 250;
  options.shading.max_share = 5;
  Lm83Accumulator acc(2, 2, options);
  const std::vector<float> total = {400, 100}, direct = {2000, 2000};
  acc.addHour({3, 1, 12, true}, ShadeChoice{0b11, 100, 100, false}, total, direct);
  acc.addHour({3, 1, 13, true}, ShadeChoice{0b10, 100, 0, true}, total, direct);
  const Lm83Result r = acc.result();
  CHECK(r.hours_over_limit == 1);
  CHECK(r.hours_any_closed == 2);
  CHECK(r.group_closed_hours == std::vector<std::int64_t>{1, 2});
  CHECK(contains(r.departures, "sDA at 250 lx"));
  CHECK(contains(r.departures, "above 5 %"));
  CHECK(contains(r.departures, "1 occupied hour(s)"));
  CHECK(sdaLabel(r) == "sDA250/50% (IES LM-83-12, operable shading)");
}

// ---- local clock time ----

TEST_CASE("lm83: 08:00-18:00 clock time is 3650 h in a 365-day year under every rule") {
  for (const double zone : {-5.0, 0.0, 1.0, 2.0}) {
    const Epw epw = syntheticYear(2023, zone);
    for (const DstRule rule : {DstRule::None, DstRule::UnitedStates, DstRule::EuropeanUnion}) {
      CAPTURE(zone);
      CAPTURE(dstRuleName(rule));
      CHECK(countOccupied(clockTimeStamps(epw, {}, rule, 2023)) == 3650);
    }
  }
  // Without daylight saving the stamps are hourStamps' exactly.
  const Epw epw = syntheticYear(2023, -5);
  const auto none = clockTimeStamps(epw, {}, DstRule::None, 2023);
  const auto standard = hourStamps(epw);
  REQUIRE(none.size() == standard.size());
  for (std::size_t i = 0; i < none.size(); ++i) CHECK(none[i].occupied == standard[i].occupied);
  // A round-the-clock schedule stays round the clock.
  CHECK(countOccupied(clockTimeStamps(epw, {0, 24}, DstRule::UnitedStates, 2023)) == 8760);
}

TEST_CASE("lm83: US clock time across 12 March and 5 November 2023") {
  const Epw epw = syntheticYear(2023, -5);
  const auto stamps = clockTimeStamps(epw, {}, DstRule::UnitedStates, 2023);
  CHECK(occupiedOn(stamps, 1, 15) == kStandardDay);
  CHECK(occupiedOn(stamps, 3, 11) == kStandardDay);
  CHECK(occupiedOn(stamps, 3, 12) == kSummerDay);  // the change day: 08:00 is after 02:00
  CHECK(occupiedOn(stamps, 7, 1) == kSummerDay);
  CHECK(occupiedOn(stamps, 11, 4) == kSummerDay);
  CHECK(occupiedOn(stamps, 11, 5) == kStandardDay);  // back at 01:00 standard
  CHECK(occupiedOn(stamps, 12, 31) == kStandardDay);

  // The change hours themselves (standard hour starts): spring from 02:00, autumn until 01:00.
  CHECK_FALSE(inDaylightSaving(DstRule::UnitedStates, 2023, 3, 12, 1, -5));
  CHECK(inDaylightSaving(DstRule::UnitedStates, 2023, 3, 12, 2, -5));
  CHECK(inDaylightSaving(DstRule::UnitedStates, 2023, 11, 4, 23, -5));
  CHECK(inDaylightSaving(DstRule::UnitedStates, 2023, 11, 5, 0, -5));
  CHECK_FALSE(inDaylightSaving(DstRule::UnitedStates, 2023, 11, 5, 1, -5));
  CHECK(clockHourStart(DstRule::UnitedStates, 2023, 3, 12, 1, -5) == 1);
  CHECK(clockHourStart(DstRule::UnitedStates, 2023, 3, 12, 2, -5) == 3);   // 02:00 skipped
  CHECK(clockHourStart(DstRule::UnitedStates, 2023, 11, 5, 0, -5) == 1);   // 01:00 daylight
  CHECK(clockHourStart(DstRule::UnitedStates, 2023, 11, 5, 1, -5) == 1);   // 01:00 again
  CHECK(clockHourStart(DstRule::UnitedStates, 2023, 11, 4, 23, -5) == 0);  // next day's 00:00

  // A night schedule 00:00-04:00 sees the switch inside the day. 12 March: standard 00-01 and
  // 01-02 are clock 00 and 01, 02-03 is clock 03 (the clock skips 02:00), so only three hours of
  // that clock day; its record hour 24 is already clock 00:00-01:00 of 13 March. The clock day of
  // 5 November has five: 00:00 (record 4 November hour 24), 01:00 twice, 02:00, 03:00.
  const auto night = clockTimeStamps(epw, {0, 4}, DstRule::UnitedStates, 2023);
  CHECK(occupiedOn(night, 3, 11) == range(1, 4));
  CHECK(occupiedOn(night, 3, 12) == std::vector<int>{1, 2, 3, 24});
  CHECK(occupiedOn(night, 11, 4) == std::vector<int>{1, 2, 3, 24});
  CHECK(occupiedOn(night, 11, 5) == range(1, 4));

  // The reference year decides the weekdays: 2024 changes on 10 March and 3 November.
  const auto y2024 = clockTimeStamps(epw, {}, DstRule::UnitedStates, 2024);
  CHECK(occupiedOn(y2024, 3, 9) == kStandardDay);
  CHECK(occupiedOn(y2024, 3, 10) == kSummerDay);
  CHECK(occupiedOn(y2024, 11, 2) == kSummerDay);
  CHECK(occupiedOn(y2024, 11, 3) == kStandardDay);
  CHECK(occupiedOn(stamps, 3, 10) == kStandardDay);  // in 2023, 10 March is a Friday
  // 2026: 1 March and 1 November are Sundays, so the changes are on 8 March and 1 November.
  const auto y2026 = clockTimeStamps(epw, {}, DstRule::UnitedStates, 2026);
  CHECK(occupiedOn(y2026, 3, 7) == kStandardDay);
  CHECK(occupiedOn(y2026, 3, 8) == kSummerDay);
  CHECK(occupiedOn(y2026, 10, 31) == kSummerDay);
  CHECK(occupiedOn(y2026, 11, 1) == kStandardDay);
}

TEST_CASE("lm83: EU clock time across 26 March and 29 October 2023, by time zone") {
  const Epw paris = syntheticYear(2023, 1);
  const auto stamps = clockTimeStamps(paris, {}, DstRule::EuropeanUnion, 2023);
  CHECK(occupiedOn(stamps, 3, 25) == kStandardDay);
  CHECK(occupiedOn(stamps, 3, 26) == kSummerDay);
  CHECK(occupiedOn(stamps, 10, 28) == kSummerDay);
  CHECK(occupiedOn(stamps, 10, 29) == kStandardDay);
  CHECK(occupiedOn(stamps, 3, 12) == kStandardDay);  // the US date means nothing here

  // 01:00 UTC is 01:00 standard in London, 02:00 in Paris, 03:00 in Helsinki.
  const DstRule eu = DstRule::EuropeanUnion;
  CHECK_FALSE(inDaylightSaving(eu, 2023, 3, 26, 0, 0));
  CHECK(inDaylightSaving(eu, 2023, 3, 26, 1, 0));
  CHECK_FALSE(inDaylightSaving(eu, 2023, 3, 26, 1, 1));
  CHECK(inDaylightSaving(eu, 2023, 3, 26, 2, 1));
  CHECK_FALSE(inDaylightSaving(eu, 2023, 3, 26, 2, 2));
  CHECK(inDaylightSaving(eu, 2023, 3, 26, 3, 2));
  CHECK(inDaylightSaving(eu, 2023, 10, 29, 0, 0));
  CHECK_FALSE(inDaylightSaving(eu, 2023, 10, 29, 1, 0));
  CHECK(inDaylightSaving(eu, 2023, 10, 29, 1, 1));
  CHECK_FALSE(inDaylightSaving(eu, 2023, 10, 29, 2, 1));
  CHECK(inDaylightSaving(eu, 2023, 10, 29, 2, 2));
  CHECK_FALSE(inDaylightSaving(eu, 2023, 10, 29, 3, 2));

  // 2024: 31 March and 27 October.
  const auto y2024 = clockTimeStamps(paris, {}, eu, 2024);
  CHECK(occupiedOn(y2024, 3, 30) == kStandardDay);
  CHECK(occupiedOn(y2024, 3, 31) == kSummerDay);
  CHECK(occupiedOn(y2024, 10, 26) == kSummerDay);
  CHECK(occupiedOn(y2024, 10, 27) == kStandardDay);
}

TEST_CASE("lm83: parseDstRule takes none, us, eu and names them when it refuses") {
  for (const DstRule rule : {DstRule::None, DstRule::UnitedStates, DstRule::EuropeanUnion}) {
    CHECK(parseDstRule(dstRuleName(rule)) == rule);
  }
  for (const std::string bad : {"US", "dst", "", "europe"}) {
    CAPTURE(bad);
    try {
      parseDstRule(bad);
      FAIL("expected an InputError");
    } catch (const dayflux::InputError& e) {
      const std::string what = e.what();
      CHECK(what.find("option --dst") == 0);
      CHECK(what.find("'" + bad + "'") != std::string::npos);
      CHECK(what.find("none") != std::string::npos);
      CHECK(what.find("us (") != std::string::npos);
      CHECK(what.find("eu (") != std::string::npos);
    }
  }
  CHECK(describeDaylightSaving(DstRule::UnitedStates, 2023).find("2023") != std::string::npos);
  CHECK(describeDaylightSaving(DstRule::None, 2023).find("none") != std::string::npos);
}

TEST_CASE("lm83: a closed group that still passes beam (switched glazing) counts its closed beam") {
  // 50 points, 2 % = 1 point. Group A's open beam puts 2000 lx on points 0..3; closed (a tinted
  // pane) it still puts 1200 lx on point 0 and 600 lx on points 1..3.
  const std::vector<float> unshaded(50, 0.0f);
  std::vector<float> open(50, 0.0f), tinted(50, 0.0f);
  for (int p = 0; p < 4; ++p) open[p] = 2000;
  tinted[0] = 1200;
  for (int p = 1; p < 4; ++p) tinted[p] = 600;
  const std::vector<std::span<const float>> groups{open}, closed{tinted};
  const ShadeChoice one = chooseShades(unshaded, groups, {}, {}, {}, closed);
  CHECK(one.closed == 1u);
  CHECK(one.within_limit);
  CHECK(one.share_open == doctest::Approx(8.0));
  CHECK(one.share_chosen == doctest::Approx(2.0));  // point 0 is still sunlit, exactly at the limit
  // A second point left at 1000 lx (inclusive) behind the tint: 4 %, nothing complies.
  tinted[1] = 1000;
  const ShadeChoice over = chooseShades(unshaded, groups, {}, {}, {}, closed);
  CHECK(over.closed == 1u);
  CHECK(!over.within_limit);
  CHECK(over.share_chosen == doctest::Approx(4.0));
  // Without the closed beams a closed group passes none (a diffusing shade).
  CHECK(chooseShades(unshaded, groups, {}).share_chosen == 0);
}

TEST_CASE("lm83: the sets' sum gives the rule each group's closed beam") {
  // One operable group in two sets (open, closed). Its closed set still has beam (switched
  // glazing) on point 0 of 50: the rule, fed by combineSets, counts it.
  dayflux::Scene scene;
  scene.shade_groups.push_back({"tint", 0, 0, true, "test"});
  std::vector<CoefficientSet> sets(2);
  sets[0].group = sets[1].group = 0;
  sets[1].closed = true;
  std::vector<float> open_direct(50, 0.0f), closed_direct(50, 0.0f);
  for (int p = 0; p < 4; ++p) open_direct[p] = 2000;
  closed_direct[0] = 1200;
  const std::vector<std::vector<float>> totals{open_direct, closed_direct}, directs{open_direct, closed_direct};
  const HourLight light = combineSets(scene, sets, totals, directs, {}, ShadingRule{});
  CHECK(light.choice.closed == 1u);
  CHECK(light.choice.share_chosen == doctest::Approx(2.0));
  CHECK(light.chosen[0] == 1200);
  CHECK(light.all_open[0] == 2000);
}

TEST_CASE("lm83: which sets make the room for a choice of closed groups (fixed group first, operable second)") {
  // Groups: 0 fixed, 1 operable, 2 operable; ShadeChoice's bit k is the k-th operable group (1, 2).
  dayflux::Scene scene;
  scene.shade_groups = {{"fixed", 0.1, 0.5, false, "t"}, {"east", 0.1, 0.5, true, "t"}, {"west", 0.1, 0.5, true, "t"}};
  const std::vector<int> operable = operableGroups(scene);
  REQUIRE(operable == std::vector<int>{1, 2});
  auto set = [](int group, bool closed) {
    CoefficientSet s;
    s.group = group;
    s.closed = closed;
    return s;
  };
  for (uint32_t closed = 0; closed < 4; ++closed) {
    CAPTURE(closed);
    CHECK(setInUse(scene, set(-1, false), operable, closed));  // windows without a shade
    CHECK(setInUse(scene, set(0, true), operable, closed));    // a fixed shade is always drawn
    CHECK(setInUse(scene, set(1, false), operable, closed) == !(closed & 1u));
    CHECK(setInUse(scene, set(1, true), operable, closed) == bool(closed & 1u));
    CHECK(setInUse(scene, set(2, false), operable, closed) == !(closed & 2u));
    CHECK(setInUse(scene, set(2, true), operable, closed) == bool(closed & 2u));
  }
}
