#pragma once
// EnergyPlus weather (EPW) files: the LOCATION header and the hourly records a climate-based
// daylight run needs (the EnergyPlus weather format). Only complete, hourly, single-period years
// are read: 8760 records, or 8784 when the data contain 29 February.
//
// Timing: the record labelled hour h (1..24) holds what accumulated over the *preceding* hour,
// h-1 .. h local standard time (no daylight saving time), so the sun belongs at h - 0.5
// (sunPositionTime below), as Radiance's epw2wea and ladybug's to_wea do.
#include <optional>
#include <string>
#include <vector>

namespace dayflux::annual {

struct EpwLocation {
  std::string city, state, country, source, wmo;  // free text as written (WMO may be non-numeric)
  double latitude = 0;   // degrees, north positive
  double longitude = 0;  // degrees, east positive (west negative)
  double time_zone = 0;  // hours east of UTC of the local standard time (-7 = MST)
  double elevation = 0;  // metres above sea level
};

// One hourly record. A quantity is std::nullopt where the file holds its missing-value code
// (99.9 for the temperatures, 9999 for radiation, 999999 for illuminance).
struct EpwRecord {
  int year = 0;            // as written; typical years mix source years month by month
  int month = 1, day = 1;  // local standard time calendar date of the interval
  int hour = 1;            // 1..24, the interval's *end* (h-1 .. h)
  std::optional<double> dry_bulb;    // deg C, field 7
  std::optional<double> dew_point;   // deg C, field 8
  std::optional<double> global_horizontal;   // Wh/m2 over the hour, field 14
  std::optional<double> direct_normal;       // Wh/m2, field 15
  std::optional<double> diffuse_horizontal;  // Wh/m2, field 16
  std::optional<double> global_horizontal_illuminance;  // lx (hourly mean), field 17
  std::optional<double> direct_normal_illuminance;      // lx, field 18
  std::optional<double> diffuse_horizontal_illuminance; // lx, field 19
  int line = 0;  // line in the file (1-based), for messages of later stages
};

struct Epw {
  std::string name;  // the path (or name) the file was read under, for messages
  EpwLocation location;
  std::vector<std::string> header;  // the 8 header lines as read (line endings removed)
  std::vector<EpwRecord> records;   // 8760 or 8784, 1 January hour 1 first, consecutive
  bool leap_year = false;           // the records contain 29 February
};

// Reads and checks a whole file. Throws dayflux::InputError(path, "line N", what) for: a missing,
// short or out-of-range LOCATION line (latitude outside +-90, longitude outside +-180, time zone
// outside -12..+14); a missing header line or a DATA PERIODS line that is not one hourly period;
// a record without exactly 35 fields; a non-numeric value in a field that is kept (or in
// year/minute); a value out of range (radiation < 0 or > 1500 Wh/m2, illuminance < 0 or
// > 250 000 lx, temperature outside -70..70 deg C; month, day or hour not a valid date); records
// out of order; fewer or more records than one year. InputError(path, "", ...) when the file
// cannot be opened. Fields not kept (wind, pressure, sky cover...) are only counted.
Epw readEpw(const std::string& path);
// The same from text already in memory; `name` stands for the file in messages.
Epw parseEpw(const std::string& text, const std::string& name);

// When to evaluate the sun for a record: the midpoint of the hour the record covers, in local
// standard time on the record's date: hour h -> h - 0.5 (13 -> 12:30, 1 -> 00:30, 24 -> 23:30 of
// the same day). `hour` and `minute` split the same instant for APIs that take whole numbers
// (sky::SpaInput); the time zone to go with it is EpwLocation::time_zone.
struct SunTime {
  int year = 0, month = 1, day = 1;
  double decimal_hour = 0.5;  // 0.5 .. 23.5
  int hour = 0, minute = 30;  // decimal_hour = hour + minute / 60
};
SunTime sunPositionTime(const EpwRecord& record);

}  // namespace dayflux::annual
