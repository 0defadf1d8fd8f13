// EN 17037 daylight provision and exposure to sunlight on hand-made cases whose answers are known
// exactly: a room at the medium level's 2190-hour edge and one hour short of it, the hour-first
// and point-first orders parting on a diagonal pattern, E_v,d,med of a synthetic year counted by
// hand, the daylight-factor targets, roof openings, and sunlight hours against the sunrise
// hour-angle formula.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "annual/en17037.h"
#include "annual/metrics.h"
#include "core/error.h"
#include "sky/direction.h"
#include "sky/solar_position.h"

using namespace dayflux::annual;
using namespace dayflux::annual::en17037;
using dayflux::sky::Enu;
using dayflux::sky::kDeg;
using dayflux::sky::kPi;

#define CHECK_NEAR(a, b, tol)                                                                 \
  CHECK_MESSAGE(std::abs((a) - (b)) <= (tol), #a " = " << (a) << ", expected " << (b) << " +- " \
                                                       << (tol))

namespace {

// A synthetic year: the hour of the day t (0..23) sets a level 0..11 rising to noon and falling
// after it (t < 12 ? t : 23 - t), each level twice a day, 730 hours a year. Global horizontal is
// 1000 lx per level, diffuse 500 lx per level.
int levelOfHour(const HourStamp& stamp) {
  const int t = stamp.hour - 1;
  return t < 12 ? t : 23 - t;
}

struct SyntheticYear {
  std::vector<double> global, diffuse;
};

SyntheticYear syntheticYear() {
  SyntheticYear y;
  for (const HourStamp& s : calendarYear()) {
    y.global.push_back(1000.0 * levelOfHour(s));
    y.diffuse.push_back(500.0 * levelOfHour(s));
  }
  return y;
}

// 20 points. Points 0..9 at 500 lx (the medium target) over exactly 50 % of the plane, unless
// the target is not reached this hour: then point 9 is at 499 lx (45 %). Points 10..18 at 300 lx
// (medium's minimum target) and point 19 at 299 lx, so 95 % reach it, unless the minimum is not
// reached: then point 18 is at 299 lx too (90 %). Nothing reaches high's 750 lx.
std::vector<float> roomHour(bool target_reached, bool minimum_reached) {
  std::vector<float> e(20, 300.0f);
  for (int p = 0; p < 10; ++p) e[p] = 500.0f;
  if (!target_reached) e[9] = 499.0f;
  e[19] = 299.0f;
  if (!minimum_reached) e[18] = 299.0f;
  return e;
}

IlluminanceMethod roomYear(int target_hours, int minimum_hours) {
  IlluminanceMethod room(20);
  for (int h = 0; h < 4380; ++h) room.addHour(roomHour(h < target_hours, h < minimum_hours));
  return room;
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

// The sun's hour angle (deg) at which it stands at `altitude_deg`, from
// cos H = (sin h - sin phi sin delta) / (cos phi cos delta).
double hourAngleAtAltitude(double latitude_deg, double declination_deg, double altitude_deg) {
  const double phi = latitude_deg * kDeg, delta = declination_deg * kDeg;
  const double c = (std::sin(altitude_deg * kDeg) - std::sin(phi) * std::sin(delta)) /
                   (std::cos(phi) * std::cos(delta));
  return std::acos(c) / kDeg;
}

// The hour angle (deg) at which the sun crosses the east-west line (azimuth 90 or 270 deg):
// cos H = tan delta / tan phi.
double hourAngleOnPrimeVertical(double latitude_deg, double declination_deg) {
  return std::acos(std::tan(declination_deg * kDeg) / std::tan(latitude_deg * kDeg)) / kDeg;
}

double declinationAtNoon(const SunlightSite& site, int year, int month, int day) {
  dayflux::sky::SpaInput in;
  in.year = year;
  in.month = month;
  in.day = day;
  in.hour = 12;
  in.timezone = site.time_zone;
  in.latitude = site.latitude;
  in.longitude = site.longitude;
  in.delta_t = dayflux::sky::estimateDeltaT(year, month);
  return dayflux::sky::computeSpa(in).delta;
}

bool southFacing(const Enu& sun) {
  return std::abs(dayflux::sky::azimuthOf(sun) - kPi) <= kPi / 2;
}

constexpr double kTwoMinutes = 2.0 / 60;

}  // namespace

TEST_CASE("en17037: daylight hours are the 4380 brightest, in time order, ties to the earlier") {
  const SyntheticYear year = syntheticYear();
  const auto hours = daylightHours(year.global);
  // Levels 6..11 (hours of the day 6..17) are 6 x 730 = 4380 hours exactly.
  REQUIRE(hours.size() == 4380);
  CHECK(hours.front() == 6);
  CHECK(hours[11] == 17);
  CHECK(hours[12] == 24 + 6);
  CHECK(hours.back() == 8759 - 6);
  CHECK(std::adjacent_find(hours.begin(), hours.end(), std::greater_equal<>()) == hours.end());

  // One hour more must come from level 5 (hours of the day 5 and 18): the earliest, hour 5.
  const auto one_more = daylightHours(year.global, 4381);
  REQUIRE(one_more.size() == 4381);
  CHECK(one_more.front() == 5);
  CHECK(one_more[13] == 24 + 6);  // day 0: 5, then 6..17, then day 1 from hour 6
  CHECK(std::find(one_more.begin(), one_more.end(), std::size_t(18)) == one_more.end());

  CHECK_THROWS_AS(daylightHours(std::vector<double>(100, 1.0)), dayflux::InputError);
  CHECK_THROWS_AS(daylightHours(std::vector<double>{1.0, NAN}, 1), dayflux::InternalError);
}

TEST_CASE("en17037: E_v,d,med is the median over the daylight hours, not over the year") {
  const SyntheticYear year = syntheticYear();
  const auto hours = daylightHours(year.global);
  // Sorted, levels 6, 7, 8 fill positions 0..2189 and level 9 starts at 2190: the two middle
  // values are levels 8 and 9, 4000 and 4500 lx.
  CHECK(medianDiffuseHorizontal(year.diffuse, hours) == 4250.0);

  // Over all 8760 hours the middle ones are levels 5 and 6: 2750 lx, well below.
  std::vector<std::size_t> all(8760);
  for (std::size_t h = 0; h < all.size(); ++h) all[h] = h;
  CHECK(medianDiffuseHorizontal(year.diffuse, all) == 2750.0);

  // An odd count takes the middle value itself.
  const std::vector<double> d{7, 1, 5, 3, 9};
  CHECK(medianDiffuseHorizontal(d, std::vector<std::size_t>{0, 1, 2}) == 5.0);
  CHECK(medianDiffuseHorizontal(d, std::vector<std::size_t>{0, 1, 2, 3}) == 4.0);

  CHECK_THROWS_AS(medianDiffuseHorizontal(d, std::vector<std::size_t>{}), dayflux::InternalError);
  CHECK_THROWS_AS(medianDiffuseHorizontal(d, std::vector<std::size_t>{5}), dayflux::InternalError);
}

TEST_CASE("en17037: a room that just meets medium, 2190 of 4380 hours on both criteria") {
  const IlluminanceResult r = roomYear(2190, 2190).hourFirst();
  REQUIRE(r.daylight_hours == 4380);
  CHECK(r.levels[0].target_hours == 4380);
  CHECK(r.levels[0].minimum_hours == 4380);
  CHECK(r.levels[0].met);
  CHECK(r.levels[1].target_hours == 2190);
  CHECK(r.levels[1].minimum_hours == 2190);
  CHECK(r.levels[1].met);
  CHECK(r.levels[2].target_hours == 0);
  CHECK_FALSE(r.levels[2].met);
  CHECK(r.highest == Recommendation::Medium);
  CHECK(std::string(levelName(r.highest)) == "medium");
}

TEST_CASE("en17037: a room one hour short of medium on either criterion falls to minimum") {
  const IlluminanceResult target_short = roomYear(2189, 2190).hourFirst();
  CHECK(target_short.levels[1].target_hours == 2189);
  CHECK(target_short.levels[1].minimum_hours == 2190);
  CHECK_FALSE(target_short.levels[1].met);
  CHECK(target_short.highest == Recommendation::Minimum);

  const IlluminanceResult minimum_short = roomYear(2190, 2189).hourFirst();
  CHECK(minimum_short.levels[1].target_hours == 2190);
  CHECK(minimum_short.levels[1].minimum_hours == 2189);
  CHECK_FALSE(minimum_short.levels[1].met);
  CHECK(minimum_short.highest == Recommendation::Minimum);
}

TEST_CASE("en17037: hour-first and point-first part on a diagonal pattern") {
  // 4 points, 4 hours, the minimum level: lit points at 400 lx (>= 300), the others at 150 lx,
  // which keeps the 100 lx minimum target over the whole plane every hour.
  const auto hour = [](std::vector<int> lit) {
    std::vector<float> e(4, 150.0f);
    for (int p : lit) e[p] = 400.0f;
    return e;
  };

  // Half the plane lit in hours 0 and 1, a different half each time, nothing in hours 2 and 3.
  // Hour-first: 2 of 4 hours with 50 % of the plane at target, met. Point-first: every point is
  // lit 1 hour of 4, none reaches 50 % of the hours, not met.
  IlluminanceMethod halves(4);
  halves.addHour(hour({0, 1}));
  halves.addHour(hour({2, 3}));
  halves.addHour(hour({}));
  halves.addHour(hour({}));
  CHECK(halves.hourFirst().levels[0].target_hours == 2);
  CHECK(halves.hourFirst().highest == Recommendation::Minimum);
  CHECK(halves.pointFirst().levels[0].target_share == 0.0);
  CHECK(halves.pointFirst().highest == Recommendation::NotMet);

  // The diagonal: point 0 lit in hours 0 and 1, point 1 in hours 2 and 3, points 2 and 3 never.
  // Point-first: points 0 and 1 are lit half the hours, 50 % of the plane, met. Hour-first: every
  // hour has a quarter of the plane lit, no hour counts, not met.
  IlluminanceMethod diagonal(4);
  diagonal.addHour(hour({0}));
  diagonal.addHour(hour({0}));
  diagonal.addHour(hour({1}));
  diagonal.addHour(hour({1}));
  CHECK(diagonal.hourFirst().levels[0].target_hours == 0);
  CHECK(diagonal.hourFirst().highest == Recommendation::NotMet);
  CHECK(diagonal.pointFirst().levels[0].target_share == 50.0);
  CHECK(diagonal.pointFirst().levels[0].minimum_share == 100.0);
  CHECK(diagonal.pointFirst().highest == Recommendation::Minimum);

  // On the medium edge room the two orders agree.
  CHECK(roomYear(2190, 2190).pointFirst().highest == Recommendation::Medium);
}

TEST_CASE("en17037: roof openings ask for the target over 95 % of the plane") {
  // 20 points, 10 hours. 19 points at 300 lx (95 %) in hours 0..4, 18 (90 %) in hours 5..9; the
  // rest at 299 lx, everything above the 100 lx minimum target.
  const auto run = [](Openings openings, int hours_at_95) {
    IlluminanceMethod room(20, PlaneOptions{openings, {}, {}});
    for (int h = 0; h < 10; ++h) {
      std::vector<float> e(20, 300.0f);
      e[19] = 299.0f;
      if (h >= hours_at_95) e[18] = 299.0f;
      room.addHour(e);
    }
    return room;
  };
  const IlluminanceResult roof = run(Openings::RoofOpenings, 5).hourFirst();
  CHECK(roof.levels[0].target_hours == 5);
  CHECK(roof.highest == Recommendation::Minimum);
  CHECK(run(Openings::RoofOpenings, 5).pointFirst().highest == Recommendation::Minimum);

  const IlluminanceResult roof_short = run(Openings::RoofOpenings, 4).hourFirst();
  CHECK(roof_short.levels[0].target_hours == 4);
  CHECK(roof_short.highest == Recommendation::NotMet);

  // The same room under vertical openings only asks for 50 %: every hour counts.
  CHECK(run(Openings::VerticalOrInclined, 4).hourFirst().levels[0].target_hours == 10);
  CHECK(run(Openings::VerticalOrInclined, 4).hourFirst().highest == Recommendation::Minimum);
}

TEST_CASE("en17037: area weights and flagged points enter the shares") {
  // Point 0 at 300 lx, point 1 at 100 lx: the minimum target over all of it, the target over
  // point 0's share of the area.
  const std::vector<float> e{300.0f, 100.0f};
  IlluminanceMethod big_lit(2, PlaneOptions{Openings::VerticalOrInclined, {3, 1}, {}});
  big_lit.addHour(e);
  CHECK(big_lit.hourFirst().highest == Recommendation::Minimum);
  CHECK(big_lit.pointFirst().levels[0].target_share == 75.0);
  IlluminanceMethod small_lit(2, PlaneOptions{Openings::VerticalOrInclined, {1, 3}, {}});
  small_lit.addHour(e);
  CHECK(small_lit.hourFirst().highest == Recommendation::NotMet);

  // A dark flagged point is not part of the plane.
  const std::vector<float> with_flagged{300.0f, 300.0f, 0.0f};
  IlluminanceMethod all(3);
  all.addHour(with_flagged);
  CHECK(all.hourFirst().highest == Recommendation::NotMet);  // 2 of 3 < 95 % at 100 lx
  IlluminanceMethod masked(3, PlaneOptions{Openings::VerticalOrInclined, {}, {true, true, false}});
  masked.addHour(with_flagged);
  CHECK(masked.hourFirst().highest == Recommendation::Minimum);
  CHECK(masked.pointFirst().highest == Recommendation::Minimum);
}

TEST_CASE("en17037: bad input to the illuminance method is refused") {
  IlluminanceMethod room(3);
  CHECK_THROWS_AS(room.addHour(std::vector<float>{1, 2}), dayflux::InternalError);
  CHECK_THROWS_AS(room.addHour(std::vector<float>{1, NAN, 2}), dayflux::InternalError);
  CHECK_THROWS_AS(IlluminanceMethod(3, PlaneOptions{Openings::VerticalOrInclined, {1, 2}, {}}),
                  dayflux::InternalError);
  CHECK_THROWS_AS(IlluminanceMethod(2, PlaneOptions{Openings::VerticalOrInclined, {1, -1}, {}}),
                  dayflux::InternalError);
  // Negative round-off is accepted and reaches no target; no hour fed meets nothing.
  CHECK(IlluminanceMethod(1).hourFirst().highest == Recommendation::NotMet);
  room.addHour(std::vector<float>{-0.01f, 300.0f, 300.0f});
  CHECK(room.hourFirst().levels[0].minimum_hours == 0);
}

TEST_CASE("en17037: daylight-factor targets from the median diffuse illuminance") {
  const auto t = dfTargets(15000);
  CHECK(t[0].target_df == 2.0);  // 300 lx of 15 000 lx
  CHECK_NEAR(t[0].minimum_df, 100.0 / 150.0, 1e-12);
  CHECK_NEAR(t[1].target_df, 500.0 / 150.0, 1e-12);
  CHECK(t[1].minimum_df == 2.0);
  CHECK(t[2].target_df == 5.0);

  // The conversion reproduces the Table A.3 figures quoted for three capitals (to 0.1 %).
  const auto rounded = [](double v) { return std::round(v * 10) / 10; };
  const auto capital = [](const char* name) {
    for (const CapitalClimate& c : tableA3Capitals()) {
      if (std::string(c.city) == name) return c.median_diffuse_lux;
    }
    return 0.0;
  };
  CHECK(tableA3Capitals().size() == 33);
  CHECK(rounded(dfTargets(capital("Athens"))[0].target_df) == doctest::Approx(1.5));
  CHECK(rounded(dfTargets(capital("Athens"))[0].minimum_df) == doctest::Approx(0.5));
  CHECK(rounded(dfTargets(capital("London"))[0].target_df) == doctest::Approx(2.1));
  CHECK(rounded(dfTargets(capital("London"))[0].minimum_df) == doctest::Approx(0.7));
  CHECK(rounded(dfTargets(capital("Reykjavik"))[0].target_df) == doctest::Approx(2.6));
  CHECK(rounded(dfTargets(capital("Reykjavik"))[0].minimum_df) == doctest::Approx(0.9));

  CHECK_THROWS_AS(dfTargets(0), dayflux::InputError);
  CHECK_THROWS_AS(dfTargets(NAN), dayflux::InputError);
}

TEST_CASE("en17037: the daylight-factor method at its 50 % and 95 % edges") {
  // Median 10 000 lx: minimum D_T 3 %, D_TM 1 %; medium 5 % and 3 %.
  const auto plane = [](double df9, double df18) {
    std::vector<double> df(20, 1.0);
    for (int p = 0; p < 10; ++p) df[p] = 3.0;
    df[9] = df9;
    df[18] = df18;
    df[19] = 0.99;
    return df;
  };
  const PlaneResult edge = evaluateDaylightFactor(plane(3.0, 1.0), 10000);
  CHECK(edge.levels[0].target_share == 50.0);
  CHECK(edge.levels[0].minimum_share == 95.0);
  CHECK(edge.levels[0].met);
  CHECK_FALSE(edge.levels[1].met);
  CHECK(edge.highest == Recommendation::Minimum);

  CHECK(evaluateDaylightFactor(plane(2.99, 1.0), 10000).highest == Recommendation::NotMet);
  CHECK(evaluateDaylightFactor(plane(3.0, 0.99), 10000).highest == Recommendation::NotMet);
  // Roof openings: 50 % at D_T is not enough.
  const PlaneOptions roof{Openings::RoofOpenings, {}, {}};
  CHECK(evaluateDaylightFactor(plane(3.0, 1.0), 10000, roof).highest == Recommendation::NotMet);
  CHECK(evaluateDaylightFactor(std::vector<double>(20, 3.0), 10000, roof).highest ==
        Recommendation::Minimum);
}

TEST_CASE("en17037: sunlight on a south-facing opening at 52 N, 21 March") {
  const SunlightSite site{52, 0, 0, 0};
  const double delta = declinationAtNoon(site, 2023, 3, 21);
  REQUIRE(std::abs(delta) < 1);  // near the equinox

  // Above the horizon and south of the east-west line: the sun rises a little north of east and
  // reaches azimuth 90 deg before it reaches any height, so the prime vertical bounds the time.
  const double h_horizon = std::min(hourAngleAtAltitude(52, delta, 0),
                                    hourAngleOnPrimeVertical(52, delta));
  const double at_horizon = sunlightExposureHours(site, 2023, 3, 21, southFacing, 0);
  CHECK_NEAR(at_horizon, 2 * h_horizon / 15, kTwoMinutes);
  CHECK_NEAR(at_horizon, 12.0, 0.1);

  // With London's 12 deg minimum altitude the sun counts from H where it reaches 12 deg.
  const double h_12 = hourAngleAtAltitude(52, delta, 12);
  const double above_12 = sunlightExposureHours(site, 2023, 3, 21, southFacing, 12);
  CHECK_NEAR(above_12, 2 * h_12 / 15, kTwoMinutes);
  CHECK(above_12 < at_horizon - 2);
  CHECK(sunlightLevel(above_12) == Recommendation::High);

  // A step that does not divide the day gives the same within a step.
  CHECK_NEAR(sunlightExposureHours(site, 2023, 3, 21, southFacing, 12, 7), above_12, 7.0 / 60);
}

TEST_CASE("en17037: sunlight at the equator on 21 March, unobstructed") {
  const SunlightSite site{0, 0, 0, 0};
  const double delta = declinationAtNoon(site, 2023, 3, 21);
  const auto always = [](const Enu&) { return true; };
  // At the equator cos H = sin h_min / cos delta: 12 h above the horizon, about 10 h above 15 deg.
  CHECK_NEAR(sunlightExposureHours(site, 2023, 3, 21, always, 0), 12.0, kTwoMinutes);
  CHECK_NEAR(sunlightExposureHours(site, 2023, 3, 21, always, 15),
             2 * hourAngleAtAltitude(0, delta, 15) / 15, kTwoMinutes);
  CHECK_NEAR(sunlightExposureHours(site, 2023, 3, 21, always, 15), 10.0, 0.02);
}

TEST_CASE("en17037: no sun seen gives 0 h; dates outside 1 February .. 21 March are refused") {
  const SunlightSite site{52, 0, 0, 0};
  const auto never = [](const Enu&) { return false; };
  CHECK(sunlightExposureHours(site, 2023, 3, 21, never, 0) == 0.0);
  CHECK(sunlightLevel(0) == Recommendation::NotMet);

  const auto always = [](const Enu&) { return true; };
  CHECK(sunlightExposureHours(site, 2023, 2, 1, always, 0) > 8);
  CHECK(sunlightExposureHours(site, 2024, 2, 29, always, 0) > 10);
  for (auto [y, m, d] : {std::array{2023, 1, 31}, std::array{2023, 3, 22}, std::array{2023, 2, 29},
                         std::array{2023, 2, 0}, std::array{2023, 6, 21}}) {
    const std::string what =
        messageOf([&] { sunlightExposureHours(site, y, m, d, always, 0); });
    CHECK_MESSAGE(what.find("--sunlight-date") != std::string::npos, y << "-" << m << "-" << d);
    CHECK_THROWS_AS(validateSunlightDate(y, m, d), dayflux::InputError);
  }
  CHECK_THROWS_AS(sunlightExposureHours(site, 2023, 3, 21, always, NAN), dayflux::InputError);
  CHECK_THROWS_AS(sunlightExposureHours(site, 2023, 3, 21, always, 0, 0), dayflux::InternalError);
}

TEST_CASE("en17037: sunlight levels, level names and the minimum sun altitude by latitude") {
  CHECK(sunlightLevel(1.49) == Recommendation::NotMet);
  CHECK(sunlightLevel(1.5) == Recommendation::Minimum);
  CHECK(sunlightLevel(2.99) == Recommendation::Minimum);
  CHECK(sunlightLevel(3.0) == Recommendation::Medium);
  CHECK(sunlightLevel(4.0) == Recommendation::High);
  CHECK(std::string(levelName(Recommendation::High)) == "high");
  CHECK(std::string(levelName(Recommendation::Minimum)) == "minimum");
  CHECK(std::string(levelName(Recommendation::NotMet)) == "not met");

  CHECK(minimumSunAltitudeDeg(37.90) == 20.0);
  CHECK(minimumSunAltitudeDeg(51.51) == 12.0);
  CHECK(minimumSunAltitudeDeg(64.13) == 6.0);
  CHECK_NEAR(minimumSunAltitudeDeg((37.90 + 51.51) / 2), 16.0, 1e-12);
  CHECK(minimumSunAltitudeDeg(30) == 20.0);
  CHECK(minimumSunAltitudeDeg(70) == 6.0);
  CHECK(minimumSunAltitudeDeg(-51.51) == 12.0);

  CHECK(notConfirmed().size() >= 5);
}

// ---- protection from glare ----

namespace {

// `n` hours at DGP 0.2 with the first values replaced by `worse`.
std::vector<float> dgpHours(std::size_t n, std::vector<float> worse) {
  std::vector<float> v(n, 0.2f);
  std::copy(worse.begin(), worse.end(), v.begin());
  return v;
}

}  // namespace

TEST_CASE("EN 17037 glare: a level holds when its DGP is exceeded in at most 5 % of the usage time") {
  // 100 hours: 5 above 0.45 is 5 % (allowed); one more between 0.40 and 0.45 makes 6 % above 0.40.
  const auto minimum = glareCriterion(dgpHours(100, {0.46f, 0.5f, 0.9f, 0.47f, 0.46f, 0.42f}));
  CHECK(minimum.hours == 100);
  CHECK(minimum.level == Recommendation::Minimum);
  CHECK(minimum.percent_above[0] == doctest::Approx(5.0));
  CHECK(minimum.percent_above[1] == doctest::Approx(6.0));
  CHECK(minimum.percent_above[2] == doctest::Approx(6.0));
  // A sixth hour above 0.45: none of the levels.
  CHECK(glareCriterion(dgpHours(100, {0.46f, 0.5f, 0.9f, 0.47f, 0.46f, 0.46f})).level == Recommendation::NotMet);
  // 40 hours: 2 above 0.35 (5 %) is high; 3 (7.5 %) only medium.
  CHECK(glareCriterion(dgpHours(40, {0.36f, 0.39f})).level == Recommendation::High);
  const auto medium = glareCriterion(dgpHours(40, {0.36f, 0.39f, 0.37f}));
  CHECK(medium.level == Recommendation::Medium);
  CHECK(medium.percent_above[2] == doctest::Approx(7.5));
}

TEST_CASE("EN 17037 glare: a DGP at a threshold does not exceed it; no hours meet nothing") {
  // Every hour exactly at 0.45, 0.40 or 0.35 (as float, as the year keeps them): not above.
  CHECK(glareCriterion(std::vector<float>(20, 0.35f)).level == Recommendation::High);
  const auto at_040 = glareCriterion(std::vector<float>(20, 0.40f));
  CHECK(at_040.level == Recommendation::Medium);
  CHECK(at_040.percent_above[1] == 0);
  CHECK(at_040.percent_above[2] == 100);
  CHECK(glareCriterion(std::vector<float>(20, 0.45f)).level == Recommendation::Minimum);
  const auto none = glareCriterion(std::vector<float>{});
  CHECK(none.level == Recommendation::NotMet);
  CHECK(none.hours == 0);
  CHECK_THROWS_AS(glareCriterion(std::vector<float>{0.2f, std::nanf("")}), dayflux::InternalError);
}
