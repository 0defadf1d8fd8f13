// EPW weather files (the EnergyPlus weather format): the synthetic sample in examples/weather,
// the field layout and missing-value codes, leap years, the sun-position time convention, and one
// InputError per kind of broken file, each naming the file and the line.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "annual/epw.h"
#include "core/error.h"

using namespace dayflux::annual;

namespace {

const std::string kData = DAYFLUX_TEST_DATA "/epw/";
const std::string kSample = DAYFLUX_EXAMPLES "/weather/dayflux-synthetic.epw";

const char* const kHeader =
    "LOCATION,Testville,TS,XYZ,inline test,123456,-33.87,151.21,10.0,39.0\n"
    "DESIGN CONDITIONS,0\n"
    "TYPICAL/EXTREME PERIODS,0\n"
    "GROUND TEMPERATURES,0\n"
    "HOLIDAYS/DAYLIGHT SAVINGS,No,0,0,0\n"
    "COMMENTS 1,made in test_epw.cpp\n"
    "COMMENTS 2,\n"
    "DATA PERIODS,1,1,Data,Sunday, 1/ 1,12/31\n";

// One record with the given stamp; fields 14..19 (radiation, illuminance) as given.
std::string record(int month, int day, int hour, const std::string& radiation = "0,0,0,0,0,0") {
  return "1999," + std::to_string(month) + "," + std::to_string(day) + "," + std::to_string(hour) +
         ",60,?9?9?9?9E0?9?9?9,12.5,4.0,60,101000,0,0,300," + radiation +
         ",9999,180,2.0,5,3,9999,99999,9,999999999,10,0.100,0,88,0.200,0,1";
}

// A whole year of records as lines (without the header), 8760 or 8784 of them.
std::vector<std::string> yearLines(bool leap) {
  static const int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  std::vector<std::string> lines;
  for (int m = 1; m <= 12; ++m) {
    const int days = kDays[m - 1] + (leap && m == 2 ? 1 : 0);
    for (int d = 1; d <= days; ++d) {
      for (int h = 1; h <= 24; ++h) {
        const bool day = h >= 8 && h <= 17;
        lines.push_back(record(m, d, h, day ? "400,500,150,45000,50000,18000" : "0,0,0,0,0,0"));
      }
    }
  }
  return lines;
}

std::string join(const std::vector<std::string>& lines, const std::string& eol = "\n") {
  std::string text = kHeader;
  for (const auto& l : lines) text += l + eol;
  return text;
}

// The message of the InputError that parsing `text` throws (empty if none).
std::string errorOf(const std::string& text, const std::string& name = "inline.epw") {
  try {
    parseEpw(text, name);
  } catch (const dayflux::InputError& e) {
    return e.what();
  }
  return "";
}

std::string errorReading(const std::string& path) {
  try {
    readEpw(path);
  } catch (const dayflux::InputError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("epw: the synthetic sample reads as a full year with its location") {
  const Epw epw = readEpw(kSample);
  CHECK(epw.name == kSample);
  REQUIRE(epw.records.size() == 8760);
  CHECK_FALSE(epw.leap_year);
  CHECK(epw.location.city == "Dayflux Synthetic Site");
  CHECK(epw.location.country == "ZZZ");
  CHECK(contains(epw.location.source, "SYNTHETIC"));
  CHECK(epw.location.latitude == 45.0);
  CHECK(epw.location.longitude == 7.5);
  CHECK(epw.location.time_zone == 1.0);
  CHECK(epw.location.elevation == 200.0);
  REQUIRE(epw.header.size() == 8);
  CHECK(contains(epw.header[5], "SYNTHETIC WEATHER FOR TESTING ONLY"));

  const EpwRecord& first = epw.records.front();
  CHECK(first.month == 1);
  CHECK(first.day == 1);
  CHECK(first.hour == 1);
  CHECK(first.line == 9);
  const EpwRecord& last = epw.records.back();
  CHECK(last.month == 12);
  CHECK(last.day == 31);
  CHECK(last.hour == 24);
  CHECK(last.line == 8768);

  // Every kept quantity is present and physically sensible; nights are dark; the components
  // roughly close (GHI = DHI + DNI sin(alt) holds per instant, here only hour-averaged).
  double annual_ghi = 0;
  int daylight_hours = 0;
  for (const EpwRecord& r : epw.records) {
    REQUIRE(r.global_horizontal.has_value());
    REQUIRE(r.direct_normal.has_value());
    REQUIRE(r.diffuse_horizontal.has_value());
    REQUIRE(r.global_horizontal_illuminance.has_value());
    REQUIRE(r.dry_bulb.has_value());
    REQUIRE(r.dew_point.has_value());
    CHECK(*r.dew_point <= *r.dry_bulb + 0.1);
    CHECK(*r.diffuse_horizontal <= *r.global_horizontal + 1);
    annual_ghi += *r.global_horizontal;
    if (*r.global_horizontal > 0) ++daylight_hours;
    if (r.hour <= 4 || r.hour >= 23) CHECK(*r.global_horizontal == 0);
  }
  // About 1.5 MWh/m2 a year at 45 N, with daylight in roughly half the hours.
  CHECK(annual_ghi > 1.0e6);
  CHECK(annual_ghi < 2.0e6);
  CHECK(daylight_hours > 4000);
  CHECK(daylight_hours < 4800);
}

TEST_CASE("epw: the sun is evaluated at the midpoint of the preceding hour") {
  EpwRecord r;
  r.year = 2021;
  r.month = 7;
  r.day = 10;
  r.hour = 13;
  SunTime t = sunPositionTime(r);
  CHECK(t.decimal_hour == 12.5);
  CHECK(t.hour == 12);
  CHECK(t.minute == 30);
  CHECK(t.year == 2021);
  CHECK(t.month == 7);
  CHECK(t.day == 10);

  r.hour = 1;
  t = sunPositionTime(r);
  CHECK(t.decimal_hour == 0.5);
  CHECK(t.hour == 0);
  r.hour = 24;  // 23:00-24:00 stays on its own date
  t = sunPositionTime(r);
  CHECK(t.decimal_hour == 23.5);
  CHECK(t.hour == 23);
  CHECK(t.day == 10);
}

TEST_CASE("epw: fields, missing-value codes, CRLF and a leap year") {
  auto lines = yearLines(false);
  // Line 9 + index: January 1, hour 12 is lines[11].
  lines[11] = record(1, 1, 12, "9999,9999.0,120,999999,999999,15000");
  std::string text = join(lines, "\r\n");  // Windows line endings
  text += "\n\n";                           // and trailing blank lines
  const Epw epw = parseEpw(text, "inline.epw");
  REQUIRE(epw.records.size() == 8760);
  CHECK(epw.location.city == "Testville");
  CHECK(epw.location.state == "TS");
  CHECK(epw.location.wmo == "123456");
  CHECK(epw.location.latitude == -33.87);
  CHECK(epw.location.longitude == 151.21);
  CHECK(epw.location.time_zone == 10.0);

  const EpwRecord& noon = epw.records[11];
  CHECK(noon.year == 1999);
  CHECK(noon.hour == 12);
  CHECK_FALSE(noon.global_horizontal.has_value());
  CHECK_FALSE(noon.direct_normal.has_value());  // "9999.0" is the same code
  REQUIRE(noon.diffuse_horizontal.has_value());
  CHECK(*noon.diffuse_horizontal == 120);
  CHECK_FALSE(noon.global_horizontal_illuminance.has_value());
  CHECK_FALSE(noon.direct_normal_illuminance.has_value());
  CHECK(*noon.diffuse_horizontal_illuminance == 15000);
  CHECK(*noon.dry_bulb == 12.5);
  CHECK(*noon.dew_point == 4.0);

  const EpwRecord& morning = epw.records[8];  // hour 9
  CHECK(*morning.global_horizontal == 400);
  CHECK(*morning.direct_normal == 500);
  CHECK(*morning.diffuse_horizontal == 150);
  CHECK(*morning.global_horizontal_illuminance == 45000);
  CHECK(*morning.direct_normal_illuminance == 50000);
  CHECK(*morning.diffuse_horizontal_illuminance == 18000);

  // Missing temperatures.
  lines = yearLines(false);
  std::string t = lines[0];
  t.replace(t.find("12.5,4.0"), 8, "99.9,99.9");
  lines[0] = t;
  const Epw cold = parseEpw(join(lines), "inline.epw");
  CHECK_FALSE(cold.records[0].dry_bulb.has_value());
  CHECK_FALSE(cold.records[0].dew_point.has_value());

  // 8784 records with 29 February.
  const Epw leap = parseEpw(join(yearLines(true)), "leap.epw");
  CHECK(leap.leap_year);
  REQUIRE(leap.records.size() == 8784);
  CHECK(leap.records[59 * 24].month == 2);
  CHECK(leap.records[59 * 24].day == 29);
  CHECK(leap.records.back().day == 31);
}

TEST_CASE("epw: broken files in tests/data/epw name the file and the line") {
  SUBCASE("truncated: 30 records, then the end of the file") {
    const std::string path = kData + "truncated.epw";
    const std::string e = errorReading(path);
    CHECK(contains(e, path + ": line 38: "));
    CHECK(contains(e, "after 30 hourly records"));
    CHECK(contains(e, "8760"));
  }
  SUBCASE("bad field count: a record of 34 fields") {
    const std::string path = kData + "bad-field-count.epw";
    const std::string e = errorReading(path);
    CHECK(contains(e, path + ": line 11: "));
    CHECK(contains(e, "35"));
    CHECK(contains(e, "found 34"));
  }
  SUBCASE("non-numeric: '12o' in the global horizontal radiation") {
    const std::string path = kData + "non-numeric.epw";
    const std::string e = errorReading(path);
    CHECK(contains(e, path + ": line 10: "));
    CHECK(contains(e, "field 14 (global horizontal radiation)"));
    CHECK(contains(e, "'12o', not a number"));
  }
  SUBCASE("bad hour: hour 25") {
    const std::string path = kData + "bad-hour.epw";
    const std::string e = errorReading(path);
    CHECK(contains(e, path + ": line 10: "));
    CHECK(contains(e, "hour 25 is outside 1..24"));
  }
  SUBCASE("short LOCATION line") {
    const std::string path = kData + "short-location.epw";
    const std::string e = errorReading(path);
    CHECK(contains(e, path + ": line 1: "));
    CHECK(contains(e, "LOCATION line has 6 values, expected 9"));
  }
  SUBCASE("a file that does not exist") {
    const std::string path = kData + "no-such-file.epw";
    CHECK(errorReading(path) == path + ": cannot open the weather file");
  }
}

TEST_CASE("epw: out-of-range values and broken structure, inline") {
  const auto good = yearLines(false);
  // A year with line `index` (0-based among the records; file line = index + 9) replaced.
  auto with = [&](std::size_t index, const std::string& line) {
    auto lines = good;
    lines[index] = line;
    return join(lines);
  };

  CHECK(errorOf(join(good)).empty());
  CHECK(contains(errorOf(with(11, record(1, 1, 12, "-1,0,0,0,0,0"))),
                 "inline.epw: line 20: field 14 (global horizontal radiation) = -1 Wh/m2 is "
                 "outside 0..1500"));
  CHECK(contains(errorOf(with(11, record(1, 1, 12, "100,1501,0,0,0,0"))),
                 "line 20: field 15 (direct normal radiation) = 1501"));
  CHECK(contains(errorOf(with(11, record(1, 1, 12, "100,100,-3,0,0,0"))),
                 "line 20: field 16 (diffuse horizontal radiation) = -3"));
  CHECK(contains(errorOf(with(11, record(1, 1, 12, "100,100,50,-5,0,0"))),
                 "line 20: field 17 (global horizontal illuminance) = -5"));
  CHECK(contains(errorOf(with(0, record(1, 1, 0))), "line 9: hour 0 is outside 1..24"));
  CHECK(contains(errorOf(with(0, record(13, 1, 1))), "line 9: month 13 is outside 1..12"));
  CHECK(contains(errorOf(with(0, record(4, 31, 1))), "line 9: day 31 does not exist in month 4"));
  CHECK(contains(errorOf(with(0, record(1, 1, 1) + ",")), "line 9: an hourly record has 35"));

  // Hours out of order: a gap and a repeat.
  CHECK(contains(errorOf(with(5, record(1, 1, 7))),
                 "line 14: expected the record for 1/1 hour 6, found 1/1 hour 7"));
  CHECK(contains(errorOf(with(24, record(1, 1, 24))),
                 "line 33: expected the record for 1/2 hour 1, found 1/1 hour 24"));
  // 29 February in a year that otherwise goes on to 1 March at the wrong place.
  {
    auto lines = yearLines(true);
    lines.erase(lines.begin() + 59 * 24 + 5);  // drop 2/29 hour 6
    CHECK(contains(errorOf(join(lines)), "expected the record for 2/29 hour 6, found 2/29 hour 7"));
  }

  // Too many records.
  {
    auto lines = good;
    lines.push_back(record(1, 1, 1));
    CHECK(contains(errorOf(join(lines)), "line 8769: a record after 12/31 hour 24"));
  }
  // Too few: one hour short of the year.
  {
    auto lines = good;
    lines.pop_back();
    const std::string e = errorOf(join(lines));
    CHECK(contains(e, "line 8767: the file ends after 8759 hourly records (the last is 12/31 hour 23)"));
  }

  // Header problems.
  std::string text = join(good);
  CHECK(contains(errorOf(""), "inline.epw: line 1: the file ends inside the header"));
  CHECK(contains(errorOf(std::string(kHeader)), "line 8: the file ends after 0 hourly records"));
  CHECK(contains(errorOf("LOCATION,a,b,c,d,e,91,0,0,0\n"), "line 1: LOCATION latitude 91 is outside -90..90"));
  CHECK(contains(errorOf("LOCATION,a,b,c,d,e,45,-181,0,0\n"), "longitude -181"));
  CHECK(contains(errorOf("LOCATION,a,b,c,d,e,45,10,15,0\n"), "time zone (hours) 15"));
  CHECK(contains(errorOf("LOCATION,a,b,c,d,e,north,10,1,0\n"), "LOCATION latitude is 'north', not a number"));
  CHECK(contains(errorOf("2021,1,1,1\n"), "line 1: expected the LOCATION header line"));
  {
    std::string t2 = text;
    t2.replace(t2.find("GROUND TEMPERATURES"), 6, "GRAUND");
    CHECK(contains(errorOf(t2), "line 4: expected one of the EPW header lines"));
  }
  {
    std::string t2 = text;
    t2.replace(t2.find("DATA PERIODS,1,1"), 16, "DATA PERIODS,1,4");
    CHECK(contains(errorOf(t2), "line 8: only hourly data are supported, the file has 4 records per hour"));
  }
  // Missing DATA PERIODS line: the first record lands on line 8.
  {
    std::string t2 = text;
    const auto start = t2.find("DATA PERIODS");
    t2.erase(start, t2.find('\n', start) + 1 - start);
    CHECK(contains(errorOf(t2), "line 8: expected the DATA PERIODS header line"));
  }
  // A byte order mark is not an error.
  CHECK(errorOf("\xEF\xBB\xBF" + text).empty());
}
