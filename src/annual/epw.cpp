#include "annual/epw.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string_view>

#include "core/error.h"

namespace dayflux::annual {

namespace {

constexpr int kRecordFields = 35;
constexpr int kLocationFields = 10;  // "LOCATION" + nine values
constexpr int kHeaderLines = 8;

// Missing-value codes of the EPW data dictionary (EnergyPlus weather format). They are
// compared as numbers so that "9999.0" counts as well as "9999".
constexpr double kMissingTemperature = 99.9;
constexpr double kMissingRadiation = 9999;
constexpr double kMissingIlluminance = 999999;

// Plausibility limits: beyond them a value is a broken file, not weather. 1500 Wh/m2 in one
// hour is above the solar constant at normal incidence, so no surface record can reach it; the
// temperature limits are the data dictionary's; 250 klx is far above the extraterrestrial
// direct normal illuminance (about 133 klx).
constexpr double kMaxRadiation = 1500;
constexpr double kMaxIlluminance = 250000;
constexpr double kMinTemperature = -70, kMaxTemperature = 70;

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> splitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      fields.push_back(line.substr(start));
      return fields;
    }
    fields.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
}

bool startsWithNoCase(std::string_view s, std::string_view prefix) {
  if (s.size() < prefix.size()) return false;
  for (std::size_t i = 0; i < prefix.size(); ++i) {
    if (std::toupper(static_cast<unsigned char>(s[i])) !=
        std::toupper(static_cast<unsigned char>(prefix[i]))) {
      return false;
    }
  }
  return true;
}

// A short quotation of a bad line for messages: whole lines can be hundreds of characters.
std::string quote(std::string_view s) {
  constexpr std::size_t kMax = 40;
  std::string q(s.substr(0, kMax));
  if (s.size() > kMax) q += "...";
  return "'" + q + "'";
}

int daysInMonth(int month, bool allow_feb29) {
  static constexpr std::array<int, 12> kDays = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  if (month == 2 && allow_feb29) return 29;
  return kDays[month - 1];
}

// Everything that reports a problem on one line goes through here so messages stay uniform.
class LineContext {
 public:
  LineContext(const std::string& name, int line) : name_(name), where_("line " + std::to_string(line)) {}
  [[noreturn]] void fail(const std::string& what) const { throw InputError(name_, where_, what); }

  double number(std::string_view field, const std::string& label) const {
    const std::string text(trim(field));
    if (text.empty()) fail(label + " is empty, expected a number");
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0') fail(label + " is " + quote(text) + ", not a number");
    if (!std::isfinite(v) || errno == ERANGE) fail(label + " is " + quote(text) + ", not a finite number");
    return v;
  }

  int integer(std::string_view field, const std::string& label) const {
    const double v = number(field, label);
    // Integers are read through strtod so that "12.0" from some converters is accepted, but a
    // fractional month or hour is an error, not something to round.
    if (v != std::floor(v) || std::abs(v) > 1e9) {
      fail(label + " is " + quote(trim(field)) + ", not a whole number");
    }
    return static_cast<int>(v);
  }

 private:
  const std::string& name_;
  std::string where_;
};

std::string fieldLabel(int field, const char* what) {
  return "field " + std::to_string(field) + " (" + what + ")";
}

std::optional<double> measured(const LineContext& ctx, const std::vector<std::string_view>& f,
                               int field, const char* what, double missing, double lo, double hi,
                               const char* unit) {
  const std::string label = fieldLabel(field, what);
  const double v = ctx.number(f[field - 1], label);
  if (v == missing) return std::nullopt;
  if (v < lo || v > hi) {
    std::ostringstream s;
    s << label << " = " << v << " " << unit << " is outside " << lo << ".." << hi
      << " (the missing-value code is " << missing << ")";
    ctx.fail(s.str());
  }
  return v;
}

void parseLocation(std::string_view line, const std::string& name, EpwLocation& loc) {
  const LineContext ctx(name, 1);
  auto f = splitFields(line);
  if (!startsWithNoCase(trim(f[0]), "LOCATION") || trim(f[0]).size() != 8) {
    ctx.fail("expected the LOCATION header line, found " + quote(line));
  }
  // Some writers end header lines with a stray comma; empty trailing fields carry nothing.
  while (f.size() > static_cast<std::size_t>(kLocationFields) && trim(f.back()).empty()) f.pop_back();
  if (f.size() != static_cast<std::size_t>(kLocationFields)) {
    ctx.fail("the LOCATION line has " + std::to_string(f.size() - 1) +
             " values, expected 9 (city, state, country, source, WMO, latitude, longitude, "
             "time zone, elevation)");
  }
  loc.city = std::string(trim(f[1]));
  loc.state = std::string(trim(f[2]));
  loc.country = std::string(trim(f[3]));
  loc.source = std::string(trim(f[4]));
  loc.wmo = std::string(trim(f[5]));
  loc.latitude = ctx.number(f[6], "LOCATION latitude");
  loc.longitude = ctx.number(f[7], "LOCATION longitude");
  loc.time_zone = ctx.number(f[8], "LOCATION time zone");
  loc.elevation = ctx.number(f[9], "LOCATION elevation");
  auto range = [&](double v, double lo, double hi, const char* what) {
    if (v < lo || v > hi) {
      std::ostringstream s;
      s << "LOCATION " << what << " " << v << " is outside " << lo << ".." << hi;
      ctx.fail(s.str());
    }
  };
  range(loc.latitude, -90, 90, "latitude");
  range(loc.longitude, -180, 180, "longitude");
  range(loc.time_zone, -12, 14, "time zone (hours)");
  range(loc.elevation, -1000, 9999.9, "elevation (m)");  // the data dictionary's limits
}

// The header lines between LOCATION and DATA PERIODS. Their content is not needed here, but a
// file that lacks one would otherwise have its first record taken for a header line (or the
// reverse), which gives confusing messages further on.
constexpr std::array<std::string_view, 6> kMiddleHeaders = {
    "DESIGN CONDITIONS", "TYPICAL/EXTREME PERIODS", "GROUND TEMPERATURES",
    "HOLIDAYS/DAYLIGHT SAVINGS", "COMMENTS 1", "COMMENTS 2"};

void checkDataPeriods(std::string_view line, const std::string& name, int number) {
  const LineContext ctx(name, number);
  if (!startsWithNoCase(trim(line), "DATA PERIODS")) {
    ctx.fail("expected the DATA PERIODS header line (the last of 8), found " + quote(line));
  }
  const auto f = splitFields(line);
  if (f.size() < 3) ctx.fail("the DATA PERIODS line is too short");
  const int periods = ctx.integer(f[1], "DATA PERIODS number of periods");
  const int per_hour = ctx.integer(f[2], "DATA PERIODS records per hour");
  // Sub-hourly files and split years would need another time convention; say so plainly
  // rather than misreading them.
  if (per_hour != 1) {
    ctx.fail("only hourly data are supported, the file has " + std::to_string(per_hour) +
             " records per hour");
  }
  if (periods != 1) {
    ctx.fail("only one data period (a whole year) is supported, the file has " +
             std::to_string(periods));
  }
}

struct Calendar {
  int month = 1, day = 1, hour = 0;  // the last record; hour 0: none yet
  bool feb29 = false;
  bool ended() const { return month == 12 && day == 31 && hour == 24; }
};

EpwRecord parseRecord(std::string_view line, const std::string& name, int number) {
  const LineContext ctx(name, number);
  const auto f = splitFields(line);
  if (f.size() != static_cast<std::size_t>(kRecordFields)) {
    ctx.fail("an hourly record has " + std::to_string(kRecordFields) + " comma-separated fields, "
             "found " + std::to_string(f.size()));
  }
  EpwRecord r;
  r.line = number;
  r.year = ctx.integer(f[0], fieldLabel(1, "year"));
  r.month = ctx.integer(f[1], fieldLabel(2, "month"));
  r.day = ctx.integer(f[2], fieldLabel(3, "day"));
  r.hour = ctx.integer(f[3], fieldLabel(4, "hour"));
  const int minute = ctx.integer(f[4], fieldLabel(5, "minute"));
  if (r.month < 1 || r.month > 12) ctx.fail("month " + std::to_string(r.month) + " is outside 1..12");
  const int dim = daysInMonth(r.month, true);
  if (r.day < 1 || r.day > dim) {
    ctx.fail("day " + std::to_string(r.day) + " does not exist in month " + std::to_string(r.month));
  }
  if (r.hour < 1 || r.hour > 24) {
    ctx.fail("hour " + std::to_string(r.hour) + " is outside 1..24 (EPW hours end the interval)");
  }
  // Hourly files write 0 or 60 here; anything in between would be a sub-hourly stamp.
  if (minute < 0 || minute > 60) ctx.fail("minute " + std::to_string(minute) + " is outside 0..60");

  r.dry_bulb = measured(ctx, f, 7, "dry bulb temperature", kMissingTemperature, kMinTemperature,
                        kMaxTemperature, "deg C");
  r.dew_point = measured(ctx, f, 8, "dew point temperature", kMissingTemperature, kMinTemperature,
                         kMaxTemperature, "deg C");
  r.global_horizontal = measured(ctx, f, 14, "global horizontal radiation", kMissingRadiation, 0,
                                 kMaxRadiation, "Wh/m2");
  r.direct_normal = measured(ctx, f, 15, "direct normal radiation", kMissingRadiation, 0,
                             kMaxRadiation, "Wh/m2");
  r.diffuse_horizontal = measured(ctx, f, 16, "diffuse horizontal radiation", kMissingRadiation,
                                  0, kMaxRadiation, "Wh/m2");
  r.global_horizontal_illuminance = measured(ctx, f, 17, "global horizontal illuminance",
                                             kMissingIlluminance, 0, kMaxIlluminance, "lx");
  r.direct_normal_illuminance = measured(ctx, f, 18, "direct normal illuminance",
                                         kMissingIlluminance, 0, kMaxIlluminance, "lx");
  r.diffuse_horizontal_illuminance = measured(ctx, f, 19, "diffuse horizontal illuminance",
                                              kMissingIlluminance, 0, kMaxIlluminance, "lx");
  return r;
}

// Records must run hour by hour from 1 January 01:00 to 31 December 24:00: the metrics count
// hours, so a gap or a repeated hour would silently change every result.
void checkSequence(const EpwRecord& r, Calendar& cal, const std::string& name) {
  const LineContext ctx(name, r.line);
  auto stamp = [](int m, int d, int h) {
    return std::to_string(m) + "/" + std::to_string(d) + " hour " + std::to_string(h);
  };
  if (cal.ended()) {
    ctx.fail("a record after 12/31 hour 24: more than one year of hourly records (" +
             std::string(cal.feb29 ? "8784" : "8760") + " expected)");
  }
  int m = cal.month, d = cal.day, h = cal.hour + 1;
  bool alternative_ok = false;  // Feb 29 may follow Feb 28 hour 24
  if (cal.hour == 0) {
    m = 1, d = 1, h = 1;
  } else if (h > 24) {
    h = 1;
    if (m == 2 && d == 28 && r.month == 2 && r.day == 29 && r.hour == 1) {
      alternative_ok = true;
    } else if (++d > daysInMonth(m, cal.feb29)) {
      d = 1;
      ++m;
    }
  }
  if (!alternative_ok && (r.month != m || r.day != d || r.hour != h)) {
    ctx.fail("expected the record for " + stamp(m, d, h) + ", found " +
             stamp(r.month, r.day, r.hour) + " (records must be consecutive hours of one year " +
             "from 1/1 hour 1)");
  }
  if (alternative_ok) cal.feb29 = true;
  cal.month = r.month;
  cal.day = r.day;
  cal.hour = r.hour;
}

}  // namespace

Epw parseEpw(const std::string& text, const std::string& name) {
  Epw epw;
  epw.name = name;
  std::string_view rest(text);
  // A UTF-8 byte order mark from some editors would otherwise hide the LOCATION keyword.
  if (rest.substr(0, 3) == "\xEF\xBB\xBF") rest.remove_prefix(3);

  int number = 0;
  Calendar cal;
  int last_nonblank = 0;
  while (!rest.empty()) {
    const std::size_t nl = rest.find('\n');
    std::string_view line = rest.substr(0, nl);
    rest = nl == std::string_view::npos ? std::string_view() : rest.substr(nl + 1);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);  // CRLF files
    ++number;
    if (number <= kHeaderLines) {
      epw.header.emplace_back(line);
      if (number == 1) {
        if (trim(line).empty()) {
          throw InputError(name, "line 1", "expected the LOCATION header line, found an empty line");
        }
        parseLocation(line, name, epw.location);
      } else if (number < kHeaderLines) {
        const bool known = std::any_of(kMiddleHeaders.begin(), kMiddleHeaders.end(),
                                       [&](std::string_view k) { return startsWithNoCase(trim(line), k); });
        if (!known) {
          throw InputError(name, "line " + std::to_string(number),
                           "expected one of the EPW header lines (DESIGN CONDITIONS ... COMMENTS 2) "
                           "before DATA PERIODS, found " + quote(line));
        }
      } else {
        checkDataPeriods(line, name, number);
      }
      last_nonblank = number;
      continue;
    }
    // Blank lines carry nothing (an editor's final newline, say); they are skipped but still
    // counted so that messages name the right line.
    if (trim(line).empty()) continue;
    last_nonblank = number;
    EpwRecord r = parseRecord(line, name, number);
    checkSequence(r, cal, name);
    epw.records.push_back(r);
  }

  if (number < kHeaderLines) {
    throw InputError(name, "line " + std::to_string(std::max(number, 1)),
                     "the file ends inside the header (" + std::to_string(kHeaderLines) +
                         " header lines, LOCATION to DATA PERIODS, come before the records)");
  }
  if (!cal.ended()) {
    const std::size_t n = epw.records.size();
    std::string last = n == 0 ? "no records"
                              : "the last is " + std::to_string(cal.month) + "/" +
                                    std::to_string(cal.day) + " hour " + std::to_string(cal.hour);
    throw InputError(name, "line " + std::to_string(last_nonblank),
                     "the file ends after " + std::to_string(n) + " hourly records (" + last +
                         "); a year has 8760, or 8784 with 29 February");
  }
  epw.leap_year = cal.feb29;
  DAYFLUX_CHECK_EQ(epw.records.size(), std::size_t(epw.leap_year ? 8784 : 8760));
  return epw;
}

Epw readEpw(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the weather file");
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw InputError(path, "", "cannot read the weather file");
  return parseEpw(s.str(), path);
}

SunTime sunPositionTime(const EpwRecord& record) {
  SunTime t;
  t.year = record.year;
  t.month = record.month;
  t.day = record.day;
  // The midpoint of h-1 .. h; it never crosses midnight, so the date stays the record's.
  t.decimal_hour = record.hour - 0.5;
  t.hour = record.hour - 1;
  t.minute = 30;
  return t;
}

}  // namespace dayflux::annual
