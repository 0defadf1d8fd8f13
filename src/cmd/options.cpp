#include "cmd/options.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>

#include <CLI/CLI.hpp>

#include "core/error.h"
#include "core/math.h"

namespace dayflux::cli {

namespace {

int parseInteger(const std::string& text, const std::string& option) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE || v < -1000000000 || v > 1000000000) {
    throw InputError(option, "", "'" + text + "' is not a whole number");
  }
  return int(v);
}

double inRange(double v, double lo, double hi, const std::string& option, const char* unit = "") {
  if (v < lo || v > hi) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%g%s is outside %g..%g", v, unit, lo, hi);
    throw InputError(option, "", buf);
  }
  return v;
}

glm::dvec3 parseTriple(const std::string& text, const std::string& option, const char* what) {
  glm::dvec3 v;
  size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const size_t comma = text.find(',', start);
    if ((i < 2) != (comma != std::string::npos)) {
      throw InputError(option, "", std::string("the ") + what + " '" + text +
                                       "' is not three comma-separated numbers");
    }
    v[i] = parseNumber(text.substr(start, comma == std::string::npos ? std::string::npos
                                                                     : comma - start),
                       option);
    start = comma + 1;
  }
  return v;
}

char parseAxis(const std::string& v, const std::string& option) {
  if (v == "y" || v == "Y") return 'y';
  if (v == "z" || v == "Z") return 'z';
  throw InputError(option, "", "unknown axis '" + v + "' (expected y or z)");
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// --- the options ------------------------------------------------------------------------------

// kAll: the commands that solve or check; convert only reads the model (kModel's options).
enum Command : unsigned { kSolve = 1, kAnnual = 2, kCheck = 4, kAll = 7, kConvert = 8, kModel = 15 };

const char* commandName(unsigned c) {
  return c == kSolve ? "solve" : c == kAnnual ? "annual" : c == kCheck ? "check" : "convert";
}

// `option` is "option --x", as every message about a value names it.
using Handler = std::function<void(Parsed&, const std::string& option, const std::string& value)>;

struct OptionSpec {
  std::string name;   // "--sky"
  std::string value;  // what the value is ("SPEC", "M"); empty for a flag
  std::string group;
  std::string help;   // with the unit and the default
  unsigned commands;
  Handler handler;    // for a flag, called with an empty value
  bool repeatable = false;
};

const char* const kGroupScene = "scene";
const char* const kGroupSky = "sky and sun";
const char* const kGroupSensors = "sensors";
const char* const kGroupAccuracy = "accuracy and speed";
const char* const kGroupAnnual = "annual (climate-based metrics from daylight coefficients)";
const char* const kGroupOutput = "output";

SolveRequest& req(Parsed& p) { return p.solve.request; }
sky::DaylightSpec& day(Parsed& p) { return p.solve.request.daylight; }
annual::AnnualRequest& ann(Parsed& p) { return p.annual.request; }

// Every option of every command, in the order --help lists them. The shared options write into
// Parsed::solve; parseArguments copies them to the command that was given.
const std::vector<OptionSpec>& optionTable() {
  static const std::vector<OptionSpec> table = [] {
    const SolveRequest d;
    const annual::AnnualRequest a;
    const ImageOptions img;
    const unsigned kSky = kSolve | kCheck;     // one sky; annual's skies come from --epw
    const unsigned kFiles = kSolve | kAnnual;  // commands that write --out
    std::vector<OptionSpec> t = {
        // scene
        {"--units", "mm|cm|m|in|ft", kGroupScene,
         "length unit of the model's coordinates (default: the model's own, else m)", kModel,
         [](Parsed& p, auto& o, auto& v) {
           static const std::map<std::string, double> units = {
               {"mm", 0.001}, {"cm", 0.01}, {"m", 1}, {"in", 0.0254}, {"ft", 0.3048}};
           const auto it = units.find(v);
           if (it == units.end()) throw InputError(o, "", "unknown unit '" + v + "' (expected mm, cm, m, in or ft)");
           req(p).units_to_metres = it->second;
         }},
        {"--up", "y|z", kGroupScene,
         "the model's up axis (default: y for glTF and OBJ, z for Honeybee and Radiance)", kModel,
         [](Parsed& p, auto& o, auto& v) { req(p).up_axis = parseAxis(v, o); }},
        {"--materials", "FILE.json", kGroupScene,
         "rules setting materials and roles by material or object name (docs/scene-conventions.md, section 17)", kModel,
         [](Parsed& p, auto&, auto& v) { req(p).materials_file = v; }},
        {"--strict", "", kGroupScene, "every warning of the model check is an error (exit status 2)", kModel,
         [](Parsed& p, auto&, auto&) { req(p).strict = true; }},

        // sky and sun
        {"--sky", "SPEC", kGroupSky,
         "uniform, cie-overcast, cie-clear, cie:N (1..15), iesna-clear,\n"
         "iesna-partly-cloudy, iesna-overcast, perez, none\n"
         "(default cie-overcast, 10 000 lux diffuse horizontal)", kSky,
         [](Parsed& p, auto&, auto& v) { day(p).sky = v; day(p).sky_given = true; }},
        {"--lat", "DEG", kGroupSky, "latitude, degrees north (with --lon --tz --date --time)", kSky,
         [](Parsed& p, auto& o, auto& v) { day(p).latitude = parseNumber(v, o); }},
        {"--lon", "DEG", kGroupSky, "longitude, degrees east (west negative)", kSky,
         [](Parsed& p, auto& o, auto& v) { day(p).longitude = parseNumber(v, o); }},
        {"--tz", "H", kGroupSky, "time zone, hours east of UTC (local standard time, no DST)", kSky,
         [](Parsed& p, auto& o, auto& v) { day(p).timezone = parseNumber(v, o); }},
        {"--date", "YYYY-MM-DD", kGroupSky, "the day", kSky,
         [](Parsed& p, auto& o, auto& v) {
           if (v.size() != 10 || v[4] != '-' || v[7] != '-') {
             throw InputError(o, "", "'" + v + "' is not a date YYYY-MM-DD");
           }
           day(p).year = parseInteger(v.substr(0, 4), o);
           day(p).month = parseInteger(v.substr(5, 2), o);
           day(p).day = parseInteger(v.substr(8, 2), o);
         }},
        {"--time", "HH:MM", kGroupSky, "local standard time of day", kSky,
         [](Parsed& p, auto& o, auto& v) {
           const auto colon = v.find(':');
           if (colon == std::string::npos || colon == 0 || v.size() - colon != 3) {
             throw InputError(o, "", "'" + v + "' is not a time HH:MM");
           }
           day(p).hour = parseInteger(v.substr(0, colon), o);
           day(p).minute = parseInteger(v.substr(colon + 1), o);
         }},
        {"--sun-altitude", "DEG", kGroupSky, "the sun directly: altitude above the horizon, degrees", kSky,
         [](Parsed& p, auto& o, auto& v) { day(p).sun_altitude = parseNumber(v, o); }},
        {"--sun-azimuth", "DEG", kGroupSky, "azimuth, compass bearing in degrees (0 north, 90 east)", kSky,
         [](Parsed& p, auto& o, auto& v) { day(p).sun_azimuth = parseNumber(v, o); }},
        {"--diffuse-horizontal-lux", "LUX", kGroupSky,
         "scale the sky to this unobstructed horizontal illuminance, lux (default: the sky model's own)", kSky,
         [](Parsed& p, auto& o, auto& v) { day(p).diffuse_horizontal_lux = parseNumber(v, o); }},
        {"--direct-normal-lux", "LUX", kGroupSky,
         "direct normal illuminance of the sun, lux (0 removes it; default: the sky model's)", kSky,
         [](Parsed& p, auto& o, auto& v) { day(p).direct_normal_lux = parseNumber(v, o); }},
        {"--dni", "W/M2", kGroupSky, "direct normal irradiance for perez, W/m2", kSky,
         [](Parsed& p, auto& o, auto& v) { day(p).dni = parseNumber(v, o); }},
        {"--dhi", "W/M2", kGroupSky, "diffuse horizontal irradiance for perez, W/m2", kSky,
         [](Parsed& p, auto& o, auto& v) { day(p).dhi = parseNumber(v, o); }},
        {"--dew-point", "C", kGroupSky,
         "surface dew point for the Perez efficacy, deg C (default " + fmt(d.daylight.dew_point) + ")", kSky,
         [](Parsed& p, auto& o, auto& v) { day(p).dew_point = parseNumber(v, o); }},
        {"--ground-reflectance", "R", kGroupSky,
         "virtual ground plane reflectance, 0..1 (default " + fmt(d.daylight.ground_reflectance) + ")", kAll,
         [](Parsed& p, auto& o, auto& v) { day(p).ground_reflectance = parseNumber(v, o); }},
        {"--north", "DEG", kGroupSky,
         "true north lies DEG clockwise (seen from above) from -Z, -360..360 (default 0)", kAll,
         [](Parsed& p, auto& o, auto& v) { req(p).north = inRange(parseNumber(v, o), -360, 360, o, " deg"); }},

        // sensors
        {"--sensors", "FILE.pts", kGroupSensors, "points \"x y z dx dy dz\" per line (Radiance form), model units", kAll,
         [](Parsed& p, auto&, auto& v) { req(p).sensors_file = v; }},
        {"--grid", "H:S[:B]", kGroupSensors,
         "work-plane grid S metres apart at height H metres above each floor; B: leave out a band B metres wide "
         "along the walls (EN 17037's reference plane: 0.85:S:0.5)", kAll,
         [](Parsed& p, auto& o, auto& v) { req(p).grid = parseGridSpec(v, o); }},
        {"--sensors-up", "y|z", kGroupSensors,
         "the sensor file's up axis (default: the model's, --up; Honeybee and Radiance write z)", kAll,
         [](Parsed& p, auto& o, auto& v) { req(p).sensors_up_axis = parseAxis(v, o); }},

        // accuracy and speed
        {"--element-size", "M", kGroupAccuracy,
         "target element edge length, metres, 0.001..100 (default: chosen from the scene, about 12 000 interior elements)", kAll,
         [](Parsed& p, auto& o, auto& v) { req(p).mesh.element_size = inRange(parseNumber(v, o), 0.001, 100, o, " m"); }},
        {"--exterior-element-size", "M", kGroupAccuracy,
         "the same for exterior surfaces, 0.001..1000 (default: chosen, about 3 000)", kAll,
         [](Parsed& p, auto& o, auto& v) { req(p).mesh.exterior_element_size = inRange(parseNumber(v, o), 0.001, 1000, o, " m"); }},
        {"--window-element-size", "M", kGroupAccuracy,
         "the same for windows and openings, 0.001..100 (default: about 600 in all)", kAll,
         [](Parsed& p, auto& o, auto& v) { req(p).mesh.transition_element_size = inRange(parseNumber(v, o), 0.001, 100, o, " m"); }},
        {"--patch-size", "M", kGroupAccuracy,
         "size of the shooting patches, metres, 0.001..1000 (default 1 m or 3 elements)", kAll,
         [](Parsed& p, auto& o, auto& v) { req(p).mesh.patch_size = inRange(parseNumber(v, o), 0.001, 1000, o, " m"); }},
        {"--hemicube", "N", kGroupAccuracy,
         "shooting hemicube resolution, pixels, 8..4096 (default " + std::to_string(d.solver.hemicube) + ")", kAll,
         [](Parsed& p, auto& o, auto& v) { req(p).solver.hemicube = int(inRange(parseInteger(v, o), 8, 4096, o)); }},
        {"--sensor-hemicube", "N", kGroupAccuracy,
         "sensor hemicube resolution, pixels, 8..4096 (default " + std::to_string(d.sensor_hemicube) + ")", kAll,
         [](Parsed& p, auto& o, auto& v) { req(p).sensor_hemicube = int(inRange(parseInteger(v, o), 8, 4096, o)); }},
        {"--window-hemicube", "N", kGroupAccuracy,
         "window transfer hemicube resolution, pixels, 8..4096 (default: --hemicube)", kAll,
         [](Parsed& p, auto& o, auto& v) { req(p).window_hemicube = int(inRange(parseInteger(v, o), 8, 4096, o)); }},
        {"--tolerance", "F", kGroupAccuracy,
         "stop when unshot flux < F of the flux put in, 1e-6..0.5 (default " + fmt(d.solver.tolerance) + ")", kAll,
         [](Parsed& p, auto& o, auto& v) { req(p).solver.tolerance = inRange(parseNumber(v, o), 1e-6, 0.5, o); }},
        {"--hybrid-cells", "N", kGroupAccuracy,
         "elements under N hemicube cells are settled by a ray, 1..1000000 (default " +
             std::to_string(d.solver.hybrid.threshold_cells) + ")", kAll,
         [](Parsed& p, auto& o, auto& v) { req(p).solver.hybrid.threshold_cells = int(inRange(parseInteger(v, o), 1, 1000000, o)); }},
        {"--no-hybrid", "", kGroupAccuracy, "count cells only (shows the aliasing the hybrid step removes)", kAll,
         [](Parsed& p, auto&, auto&) { req(p).solver.hybrid.enabled = false; }},
        {"--no-exact-view", "", kGroupAccuracy,
         "sensors read the hemicube's cells and rays only, not the exact form factors "
         "of elements in full view (for validating the hemicube)", kAll,
         [](Parsed& p, auto&, auto&) { req(p).sensor_exact = false; }},
        {"--fresnel", "exact|schlick", kGroupAccuracy, "glazing angular transmittance model (default exact)", kAll,
         [](Parsed& p, auto& o, auto& v) {
           if (v == "exact") {
             req(p).fresnel = FresnelModel::Exact;
           } else if (v == "schlick") {
             req(p).fresnel = FresnelModel::Schlick;
           } else {
             throw InputError(o, "", "unknown model '" + v + "' (expected exact or schlick)");
           }
         }},
        {"--gl", "auto|osmesa|egl", kGroupAccuracy, "OpenGL back-end (default auto: EGL, then OSMesa)", kAll,
         [](Parsed& p, auto& o, auto& v) { req(p).backend = gl::parseBackend(v, o); }},
        {"--threads", "N", kGroupAccuracy,
         "threads drawing item buffers, each with its own GL context, 0..64 (default 0: the machine's cores, at most 8); "
         "results do not depend on it",
         kSolve | kAnnual, [](Parsed& p, auto& o, auto& v) { req(p).threads = int(inRange(parseInteger(v, o), 0, 64, o)); }},

        // annual
        {"--epw", "FILE", kGroupAnnual, "EPW weather: location from its header, hourly DNI and DHI (required)", kAnnual,
         [](Parsed& p, auto&, auto& v) { ann(p).epw_path = v; }},
        {"--occupancy", "START-END", kGroupAnnual,
         "occupied hours, local standard time (default " + std::to_string(a.schedule.start_hour) + "-" +
             std::to_string(a.schedule.end_hour) + ")", kAnnual,
         [](Parsed& p, auto& o, auto& v) {
           const auto dash = v.find('-');
           if (dash == std::string::npos) throw InputError(o, "", "'" + v + "' is not START-END hours (e.g. 8-18)");
           auto& s = ann(p).schedule;
           s.start_hour = parseInteger(v.substr(0, dash), o);
           s.end_hour = parseInteger(v.substr(dash + 1), o);
           if (s.start_hour < 0 || s.end_hour > 24 || s.start_hour >= s.end_hour) {
             throw InputError(o, "", "'" + v + "': hours must satisfy 0 <= START < END <= 24");
           }
         }},
        {"--sky-subdivision", "N", kGroupAnnual,
         "1: Tregenza 145 patches (default), 2: Reinhart MF:2 (577), up to 4", kAnnual,
         [](Parsed& p, auto& o, auto& v) { ann(p).sky_subdivision = int(inRange(parseInteger(v, o), 1, 4, o)); }},
        {"--ase-rule", "at-least|more-than", kGroupAnnual,
         "ASE1000,250h: fail at >= 250 h (default, as honeybee) or > 250 h", kAnnual,
         [](Parsed& p, auto& o, auto& v) {
           if (v == "at-least") {
             ann(p).sun_exposure.comparison = annual::AseHours::AtLeast;
           } else if (v == "more-than") {
             ann(p).sun_exposure.comparison = annual::AseHours::MoreThan;
           } else {
             throw InputError(o, "", "unknown rule '" + v + "' (expected at-least or more-than)");
           }
         }},
        {"--dst", "none|us|eu", kGroupAnnual,
         "daylight saving for LM-83's 08:00-18:00 clock-time period (default none: standard time)", kAnnual,
         [](Parsed& p, auto&, auto& v) { ann(p).dst = annual::parseDstRule(v); }},
        {"--dst-year", "YEAR", kGroupAnnual,
         "the year whose weekdays place the daylight-saving changes (default: the weather file's first record's)",
         kAnnual, [](Parsed& p, auto& o, auto& v) { ann(p).dst_year = int(inRange(parseInteger(v, o), 1900, 2200, o)); }},
        {"--sunlight-date", "MM-DD", kGroupAnnual,
         "EN 17037's exposure to sunlight on this day, 1 February to 21 March (default 03-21)", kAnnual,
         [](Parsed& p, auto& o, auto& v) {
           const auto dash = v.find('-');
           if (dash == std::string::npos) throw InputError(o, "", "'" + v + "' is not MM-DD (e.g. 03-21)");
           ann(p).sunlight_month = parseInteger(v.substr(0, dash), o);
           ann(p).sunlight_day = parseInteger(v.substr(dash + 1), o);
         }},
        {"--sunlight-altitude", "DEG", kGroupAnnual,
         "the minimum sun altitude of EN 17037's sunlight exposure (default: a stand-in for the latitude, "
         "interpolated from the three values of the standard's table that were found)", kAnnual,
         [](Parsed& p, auto& o, auto& v) { ann(p).sunlight_min_altitude = inRange(parseNumber(v, o), 0, 60, o); }},
        {"--hourly", "", kGroupAnnual, "also write hourly.csv (illuminance at every sensor, every hour)", kAnnual,
         [](Parsed& p, auto&, auto&) { ann(p).hourly = true; }},

        // output
        {"--out", "DIR", kGroupOutput,
         "where results go (required). Created if missing, and removed again if the run "
         "fails. A folder holding an earlier dayflux result (its summary.json) has that "
         "result's files replaced once the new result is complete; any other non-empty "
         "folder is refused, so no unrelated file is ever deleted", kFiles,
         [](Parsed& p, auto&, auto& v) { p.solve.out_dir = v; }},
        {"--view", "x,y,z:dx,dy,dz:fov", kGroupOutput,
         "a camera, metres and degrees: rendered and judged for glare by solve, judged for glare every "
         "occupied hour by annual (repeatable; the model's cameras and views are too)", kFiles,
         [](Parsed& p, auto& o, auto& v) { p.solve.views.push_back(*parseView(v, o)); }, true},
        {"--shade", "GROUP=open|closed", kGroupSky,
         "the state of a shade group (--materials \"shade\", glTF extras) in this solve; GROUP * is every "
         "operable group (repeatable; default open, fixed shades closed)", kSolve,
         [](Parsed& p, auto& o, auto& v) {
           const auto eq = v.find('=');
           const std::string state = eq == std::string::npos ? "" : v.substr(eq + 1);
           if (eq == 0 || (state != "open" && state != "closed")) {
             throw InputError(o, "", "'" + v + "' is not GROUP=open or GROUP=closed");
           }
           req(p).shade_states.emplace_back(v.substr(0, eq), state == "closed");
         }, true},
        {"--glare-threshold", "L", kGroupOutput,
         "glare sources: pixels above L cd/m2 (default 2000, evalglare's), or L times the view's mean luminance "
         "when L <= 100", kFiles,
         [](Parsed& p, auto& o, auto& v) { p.solve.glare.options.threshold = inRange(parseNumber(v, o), 0.1, 1e9, o); }},
        {"--glare-low-light", "", kGroupOutput,
         "apply DGP's low-light correction below 1000 lx (default: off for solve, as in evalglare; on for "
         "annual, as in dcglare)", kFiles,
         [](Parsed& p, auto&, auto&) { p.glare_low_light = true; }},
        {"--no-glare-low-light", "", kGroupOutput, "leave DGP's low-light correction out (annual's default is on)",
         kFiles, [](Parsed& p, auto&, auto&) { p.glare_low_light = false; }},
        {"--glare-fisheye", "PIXELS", kGroupAnnual,
         "size of the hourly fisheyes glare is judged from (default " + std::to_string(a.glare.fisheye_size) +
             "; the sun's disc is a source of its true size at any size)", kAnnual,
         [](Parsed& p, auto& o, auto& v) { ann(p).glare.fisheye_size = int(inRange(parseInteger(v, o), 32, 1024, o)); }},
        {"--glare-simplified", "", kGroupAnnual,
         "also the simplified DGPs from the vertical illuminance alone (blind to the sun's disc; screening only)",
         kAnnual, [](Parsed& p, auto&, auto&) { ann(p).glare.simplified = true; }},
        {"--image-scale", "linear|log", kGroupOutput, "false-colour scale of the isolux pictures (default linear)", kFiles,
         [](Parsed& p, auto& o, auto& v) {
           if (v == "linear") {
             p.solve.images.scale = FalseColourOptions::Scale::Linear;
           } else if (v == "log") {
             p.solve.images.scale = FalseColourOptions::Scale::Log;
           } else {
             throw InputError(o, "", "unknown scale '" + v + "' (expected linear or log)");
           }
         }},
        {"--image-max-lux", "LUX", kGroupOutput, "top of the isolux scale, lux (default: from the data)", kFiles,
         [](Parsed& p, auto& o, auto& v) { p.solve.images.max_lux = inRange(parseNumber(v, o), 1e-3, 1e7, o, " lux"); }},
        {"--no-contours", "", kGroupOutput, "isolux pictures without contour lines", kFiles,
         [](Parsed& p, auto&, auto&) { p.solve.images.contours = false; }},
        {"--image-width", "N", kGroupOutput,
         "width of the view renderings, pixels, 16..8192 (default " + std::to_string(img.view_width) + ")", kSolve,
         [](Parsed& p, auto& o, auto& v) { p.solve.images.view_width = int(inRange(parseInteger(v, o), 16, 8192, o, " px")); }},
        {"--no-images", "", kGroupOutput, "no pictures (sensors.csv, summary.json and mesh.glb only)", kFiles,
         [](Parsed& p, auto&, auto&) { p.solve.images.enabled = false; }},
        {"--quiet", "", kGroupOutput, "no progress output (warnings and errors are still printed)", kModel,
         [](Parsed& p, auto&, auto&) { p.solve.quiet = true; }},
    };
    return t;
  }();
  return table;
}

const OptionSpec* findOption(const std::string& name) {
  for (const auto& o : optionTable()) {
    if (o.name == name) return &o;
  }
  return nullptr;
}

struct CommandInfo {
  unsigned bit;
  const char* name;
  const char* usage;
  const char* description;
};

const CommandInfo kCommands[] = {
    {kSolve, "solve", "dayflux solve SCENE.gltf|SCENE.glb [options] --out DIR",
     "one sky (and sun): illuminance at sensors, pictures, the solved mesh"},
    {kAnnual, "annual", "dayflux annual SCENE.gltf --epw WEATHER.epw --grid H:S|--sensors FILE [options] --out DIR",
     "a year of weather: daylight autonomy, sDA300/50%, ASE1000,250h"},
    {kCheck, "check", "dayflux check SCENE.gltf [--sensors FILE | --grid H:S] [options]",
     "the model check and the sensors' classification, without solving; writes no files"},
    {kConvert, "convert", "dayflux convert MODEL OUT.glb [--materials FILE] [--units U] [--up y|z]",
     "the model as dayflux understood it (roles, optics, sources, check report) as glTF"},
};

const CommandInfo* findCommand(const std::string& name) {
  for (const auto& c : kCommands) {
    if (name == c.name) return &c;
  }
  return nullptr;
}

// Why an option of another command is refused here, beyond naming the command it is for.
std::string notForThisCommand(const OptionSpec& spec, unsigned command) {
  std::vector<std::string> owners;
  for (const auto& c : kCommands) {
    if (spec.commands & c.bit) owners.push_back(c.name);
  }
  std::string s = "is for dayflux " + owners[0];
  for (size_t i = 1; i < owners.size(); ++i) s += (i + 1 == owners.size() ? " and " : ", ") + owners[i];
  if (command == kAnnual && spec.group == kGroupSky) s += ": an annual run takes its skies from --epw";
  if (command == kCheck && spec.group == kGroupOutput) s += ": dayflux check writes no files";
  return s;
}

// The known option nearest to `typed` among `command`'s, when it is near enough to be what was
// meant: a prefix of it (--element for --element-size), or a few edits away.
std::string nearestOption(const std::string& typed, unsigned command) {
  std::string best;
  size_t best_distance = std::string::npos;
  std::vector<std::string> names{"--help"};
  for (const auto& o : optionTable()) {
    if (o.commands & command) names.push_back(o.name);
  }
  for (const auto& n : names) {
    if (typed.size() > 3 && n.rfind(typed, 0) == 0) return n;
    const size_t dist = editDistance(typed, n);
    if (dist < best_distance) {
      best_distance = dist;
      best = n;
    }
  }
  const size_t body = typed.size() > 2 ? typed.size() - 2 : 0;
  return best_distance <= std::max<size_t>(2, body / 3) ? best : "";
}

// CLI11's own messages may quote several arguments; ours name one option and stay on one line.
std::string oneLine(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  std::replace(s.begin(), s.end(), '\r', ' ');
  return s;
}

std::string optionNameOf(const std::string& arg) {
  const auto eq = arg.find('=');
  return arg.substr(0, arg.rfind("--", 0) == 0 ? eq : std::string::npos);
}

std::string overview() {
  std::string s = "dayflux - daylight radiosity for interior spaces\n\nusage:\n";
  for (const auto& c : kCommands) s += std::string("  ") + c.usage + "\n";
  s += "  dayflux COMMAND --help      the options of COMMAND, with units and defaults\n"
       "  dayflux --help | --version\n\ncommands:\n";
  for (const auto& c : kCommands) {
    char line[200];
    std::snprintf(line, sizeof line, "  %-8s %s\n", c.name, c.description);
    s += line;
  }
  s += "\nexamples:\n"
       "  dayflux solve room.gltf --sky cie-overcast --grid 0.85:0.5 --out result\n"
       "  dayflux solve room.gltf --sky cie:12 --lat 51.5 --lon -0.12 --tz 0 --date 2026-12-21 \\\n"
       "      --time 12:00 --view 2,1.6,5:0,0,-1:60 --out winter\n"
       "  dayflux annual room.gltf --epw weather.epw --grid 0.76:0.6 --out year\n"
       "  dayflux check room.gltf --units mm --up z --grid 0.85:0.5\n"
       "\nOptions take their value as --option VALUE or --option=VALUE. Exit status: 0 done,\n"
       "2 bad input (one line on stderr naming the file or option), 1 internal failure.\n"
       "Warnings always go to stderr; --quiet silences the progress only.\n";
  return s;
}

// A command's --help: what it does, its usage line, then its option groups. The scene file is in
// the usage line rather than in a "Positionals" group of its own.
class CommandHelp : public CLI::Formatter {
 public:
  explicit CommandHelp(const CommandInfo& c) : command_(c) { column_width(33); }
  std::string make_description(const CLI::App*) const override {
    return std::string("dayflux ") + command_.name + ": " + command_.description + "\n\n";
  }
  std::string make_usage(const CLI::App*, std::string) const override {
    return std::string("usage: ") + command_.usage + "\n\n";
  }
  std::string make_positionals(const CLI::App*) const override { return ""; }
  // One blank line between groups (make_groups already puts one after each).
  std::string make_group(std::string group, bool positional, std::vector<const CLI::Option*> opts) const override {
    std::string s = group + ":\n";
    for (const CLI::Option* o : opts) s += make_option(o, positional);
    return s;
  }
  // Wrapped to fit 100 columns after the names; the table's line breaks are kept.
  std::string make_option_desc(const CLI::Option* o) const override {
    const size_t width = 100 - get_column_width();
    std::string out, line, word;
    auto flush_word = [&] {
      if (word.empty()) return;
      if (!line.empty() && line.size() + 1 + word.size() > width) {
        out += line + "\n";
        line.clear();
      }
      line += (line.empty() ? "" : " ") + word;
      word.clear();
    };
    for (const char c : o->get_description() + "\n") {
      if (c == ' ' || c == '\n') {
        flush_word();
        if (c == '\n') {
          out += line + "\n";
          line.clear();
        }
      } else {
        word += c;
      }
    }
    return out.substr(0, out.size() - 1);
  }

 private:
  const CommandInfo& command_;
};

// The whole command line as CLI11 sees it. Every value option's handler runs as soon as the
// option is read (trigger_on_parse), so errors come in the order of the command line and a
// repeated option is seen at its second use; `seen` counts them.
struct Cli {
  CLI::App app{"dayflux - daylight radiosity for interior spaces", "dayflux"};
  std::map<unsigned, CLI::App*> subs;
  std::map<unsigned, std::vector<std::string>> scenes;  // the positionals, per command
  bool version = false;

  // `only`: the command the line starts with, when it does; the others' options are then not
  // built (a third of the work, which the fuzzer repeats for every input).
  Cli(Parsed& parsed, std::map<std::string, int>& seen, unsigned only = kModel) {
    app.set_help_flag("-h,--help", "this overview");
    app.add_flag("--version", version, "the version");
    app.require_subcommand(0, 1);
    app.allow_extras();
    for (const auto& c : kCommands) {
      if (!(c.bit & only)) continue;
      CLI::App* sub = app.add_subcommand(c.name, c.description);
      sub->allow_extras();
      sub->set_help_flag();  // re-added last, so the groups keep the order of the table
      sub->formatter(std::make_shared<CommandHelp>(c));
      // Every positional lands here; more than one is refused by refuseExtras, in our words.
      sub->add_option("SCENE", scenes[c.bit], "the model: glTF (.gltf, .glb), Honeybee (.hbjson), OBJ or Radiance (.rad)");
      for (const OptionSpec& o : optionTable()) {
        if (!(o.commands & c.bit)) continue;
        const std::string option = "option " + o.name;
        if (o.value.empty()) {
          sub->add_flag_callback(o.name, [&parsed, &o, option] { o.handler(parsed, option, ""); }, o.help)
              ->group(o.group)
              ->disable_flag_override();
        } else {
          sub->add_option_function<std::string>(
                 o.name,
                 [&parsed, &seen, &o, option](const std::string& v) {
                   if (!o.repeatable && seen[o.name]++ > 0) throw InputError(option, "", "given twice");
                   o.handler(parsed, option, v);
                 },
                 o.help)
              ->option_text(o.value)
              ->group(o.group)
              ->trigger_on_parse();
        }
      }
      sub->set_help_flag("-h,--help", "these options")->group(kGroupOutput);
      subs[c.bit] = sub;
    }
  }
};

// Extras CLI11 set aside: the first unknown option, else the first unexpected word.
void refuseExtras(const std::vector<std::string>& extras, unsigned command) {
  const std::string cmd = command ? commandName(command) : "";
  for (const auto& e : extras) {
    if (e.size() < 2 || e[0] != '-') continue;
    const std::string name = optionNameOf(e);
    const std::string option = "option " + name;
    if (!command) {
      if (findOption(name)) {
        throw InputError(option, "", "options follow the command (dayflux solve SCENE ... " + name + " ...)");
      }
      throw InputError(option, "", "unknown option (see dayflux --help)");
    }
    if (const OptionSpec* spec = findOption(name)) throw InputError(option, "", notForThisCommand(*spec, command));
    const std::string near = nearestOption(name, command);
    throw InputError(option, "", "unknown option for dayflux " + cmd +
                                     (near.empty() ? "" : "; did you mean " + near + "?") +
                                     " (see dayflux " + cmd + " --help)");
  }
  for (const auto& e : extras) {
    if (!command) {
      std::string near;
      for (const auto& c : kCommands) {
        if (editDistance(e, c.name) <= 2) near = std::string(": did you mean ") + c.name + "?";
      }
      throw InputError("'" + e + "' is not a command" + near +
                       " (expected solve, annual or check; see dayflux --help)");
    }
    throw InputError("'" + e + "' is unexpected: only one scene file is " +
                     (command == kCheck ? "checked" : "solved") + " at a time");
  }
}

}  // namespace

size_t editDistance(const std::string& a, const std::string& b) {
  // Three rows suffice for the transposition term.
  std::vector<size_t> before(b.size() + 1), prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        cur[j] = std::min(cur[j], before[j - 2] + 1);
      }
    }
    std::swap(before, prev);
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

double parseNumber(const std::string& text, const std::string& option) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') throw InputError(option, "", "'" + text + "' is not a number");
  if (!std::isfinite(v)) throw InputError(option, "", "'" + text + "' is not a finite number");
  return v;
}

std::optional<ViewSpec> parseView(const std::string& text, const std::string& option) {
  const size_t a = text.find(':');
  const size_t b = a == std::string::npos ? a : text.find(':', a + 1);
  if (a == std::string::npos || b == std::string::npos || text.find(':', b + 1) != std::string::npos) {
    throw InputError(option, "", "'" + text + "' is not x,y,z:dx,dy,dz:fov");
  }
  ViewSpec v;
  v.position = parseTriple(text.substr(0, a), option, "position");
  v.direction = parseTriple(text.substr(a + 1, b - a - 1), option, "direction");
  v.fov_degrees = inRange(parseNumber(text.substr(b + 1), option), 1, 170, option, " deg");
  const auto unit = unitDirection(v.direction);
  if (!unit) throw InputError(option, "", "the view direction is zero");
  v.direction = *unit;
  return v;
}

std::vector<ViewCamera> extraViews(const std::vector<ViewSpec>& specs) {
  std::vector<ViewCamera> views;
  for (size_t i = 0; i < specs.size(); ++i) {
    ViewCamera v;
    v.name = "view " + std::to_string(i + 1);
    v.position = specs[i].position;
    v.direction = specs[i].direction;
    v.yfov_degrees = specs[i].fov_degrees;
    views.push_back(v);
  }
  return views;
}

std::string helpText(const std::string& command) {
  const CommandInfo* c = findCommand(command);
  if (!c) return overview();
  Parsed scratch;
  std::map<std::string, int> seen;
  Cli cli(scratch, seen, c->bit);
  return cli.subs.at(c->bit)->help("dayflux");
}

Parsed parseArguments(const std::vector<std::string>& args) {
  Parsed parsed;
  if (args.empty()) {
    parsed.action = Action::Usage;
    parsed.text = overview();
    return parsed;
  }
  if (args[0] == "help") {
    parsed.action = Action::Help;
    parsed.text = helpText(args.size() > 1 ? args[1] : "");
    return parsed;
  }
  std::map<std::string, int> seen;
  const CommandInfo* first = findCommand(args[0]);
  Cli cli(parsed, seen, first ? first->bit : unsigned(kModel));
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them backwards
  try {
    cli.app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    parsed.action = Action::Help;
    const auto chosen = cli.app.get_subcommands();
    parsed.text = chosen.empty() ? overview() : chosen[0]->help("dayflux");
    return parsed;
  } catch (const CLI::ArgumentMismatch& e) {
    // Only an option at the very end can lack its value: CLI11 takes whatever follows as one.
    const std::string msg = e.what();
    const bool flag = msg.find("flag override") != std::string::npos;
    std::string name = msg.substr(0, msg.find_first_of(": "));
    if (name.rfind("-", 0) != 0) name = (name.size() == 1 ? "-" : "--") + name;  // flags lose theirs
    throw InputError("option " + name, "", flag ? "takes no value" : "needs a value");
  } catch (const CLI::ParseError& e) {
    throw InputError(oneLine(e.what()));
  }

  unsigned command = 0;
  for (const auto& [bit, sub] : cli.subs) {
    if (cli.app.got_subcommand(sub)) command = bit;
  }
  // Words before the command first: an option there is in the wrong place, not unknown.
  if (command) refuseExtras(cli.app.remaining(), 0);
  std::vector<std::string> extras = command ? cli.subs.at(command)->remaining() : cli.app.remaining();
  const size_t positionals = command == kConvert ? 2 : 1;
  if (command && cli.scenes.at(command).size() > positionals) {
    const auto& more = cli.scenes.at(command);
    extras.insert(extras.end(), more.begin() + long(positionals), more.end());
  }
  refuseExtras(extras, command);
  if (!command) {
    if (cli.version) {
      parsed.action = Action::Version;
      parsed.text = std::string("dayflux ") + DAYFLUX_VERSION + "\n";
      return parsed;
    }
    parsed.action = Action::Usage;
    parsed.text = overview();
    return parsed;
  }
  const std::string cmd = commandName(command);
  const auto& scenes = cli.scenes.at(command);
  if (scenes.empty()) {
    throw InputError("dayflux " + cmd + ": no scene file given (dayflux " + cmd + " SCENE.gltf ..." +
                     (command == kCheck ? ")" : " --out DIR)"));
  }
  SolveCommand& s = parsed.solve;
  s.request.scene_path = scenes[0];
  if (command == kConvert) {
    if (scenes.size() < 2) throw InputError("dayflux convert: no output file given (dayflux convert MODEL OUT.glb)");
    parsed.action = Action::Convert;
    parsed.convert.request = s.request;
    parsed.convert.out_file = scenes[1];
    parsed.convert.quiet = s.quiet;
    return parsed;
  }
  if (command != kCheck && s.out_dir.empty()) {
    throw InputError("option --out", "", "is required: where should the results go?");
  }
  s.glare.options.low_light = parsed.glare_low_light.value_or(false);
  if (command == kSolve) {
    parsed.action = Action::Solve;
  } else if (command == kAnnual) {
    parsed.action = Action::Annual;
    annual::AnnualRequest& ar = parsed.annual.request;
    if (ar.epw_path.empty()) throw InputError("option --epw", "", "is required: dayflux annual needs a weather file");
    ar.solve = s.request;
    ar.ground_reflectance = s.request.daylight.ground_reflectance;
    parsed.annual.out_dir = s.out_dir;
    parsed.annual.quiet = s.quiet;
    parsed.annual.images = s.images;
    ar.extra_views = extraViews(s.views);
    ar.glare.glare.threshold = s.glare.options.threshold;
    ar.glare.glare.low_light = parsed.glare_low_light.value_or(true);
  } else {
    parsed.action = Action::Check;
    parsed.check.request = s.request;
    parsed.check.quiet = s.quiet;
  }
  return parsed;
}

}  // namespace dayflux::cli
