#include "cmd/options.h"

#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>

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

}  // namespace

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

std::string helpText() {
  return R"(dayflux - daylight radiosity for interior spaces

usage:
  dayflux solve SCENE.gltf|SCENE.glb [options] --out DIR
  dayflux annual SCENE.gltf --epw WEATHER.epw --grid H:S|--sensors FILE [options] --out DIR
  dayflux --help | --version

sky and sun:
  --sky SPEC                 uniform, cie-overcast, cie-clear, cie:N (1..15), iesna-clear,
                             iesna-partly-cloudy, iesna-overcast, perez, none
                             (default cie-overcast, 10 000 lux diffuse horizontal)
  --lat DEG --lon DEG --tz H --date YYYY-MM-DD --time HH:MM
                             place (east longitude positive) and local standard time
  --sun-altitude DEG --sun-azimuth DEG
                             the sun directly (azimuth: compass bearing, 0 north, 90 east)
  --diffuse-horizontal-lux E scale the sky to this unobstructed horizontal illuminance
  --direct-normal-lux E      direct normal illuminance of the sun (0 removes it)
  --dni W --dhi W            direct normal / diffuse horizontal irradiance (perez)
  --dew-point C              surface dew point for the Perez efficacy (default 11)
  --ground-reflectance R     virtual ground plane reflectance (default 0.2)
  --north DEG                true north lies DEG clockwise (from above) from -Z

sensors:
  --sensors FILE.pts         points "x y z dx dy dz" per line (Radiance form)
  --grid H:S                 work-plane grid S metres apart at height H above each floor

accuracy and speed:
  --element-size M           target element edge length (default: chosen from the scene)
  --exterior-element-size M  the same for exterior surfaces
  --window-element-size M    the same for windows and openings (default: about 600 in all)
  --patch-size M             size of the shooting patches (default 1 m or 3 elements)
  --hemicube N               shooting hemicube resolution (default 256)
  --sensor-hemicube N        sensor hemicube resolution (default 256)
  --window-hemicube N        window transfer hemicube resolution (default: --hemicube)
  --tolerance F              stop when unshot flux < F of the flux put in (default 0.01)
  --hybrid-cells N           elements under N hemicube cells are settled by a ray (default 128)
  --no-hybrid                count cells only (shows the aliasing the hybrid step removes)
  --no-exact-view            sensors read the hemicube's cells and rays only, not the exact
                             form factors of elements in full view (for validating the hemicube)
  --fresnel exact|schlick    glazing angular transmittance model (default exact)
  --gl auto|osmesa|egl       OpenGL back-end (default auto: EGL, then OSMesa)

annual (climate-based metrics from daylight coefficients):
  --epw FILE                 EPW weather: location from its header, hourly DNI and DHI
  --occupancy START-END      occupied hours, local standard time (default 8-18)
  --sky-subdivision N        1: Tregenza 145 patches (default), 2: Reinhart MF:2 (577)
  --ase-rule at-least|more-than
                             ASE1000,250h: fail at >= 250 h (default, as honeybee) or > 250 h
  --hourly                   also write hourly.csv (illuminance at every sensor, every hour)

output:
  --out DIR                  where results go (created if missing)
  --view x,y,z:dx,dy,dz:fov  a camera for renderings (repeatable; the glTF's cameras are used too)
  --image-scale linear|log   false-colour scale of the isolux pictures (default linear)
  --image-max-lux E          top of the isolux scale (default: from the data)
  --no-contours              isolux pictures without contour lines
  --image-width N            width of the view renderings in pixels (default 960)
  --no-images                no pictures (sensors.csv, summary.json and mesh.glb only)
  --quiet                    no progress output
)";
}

Parsed parseArguments(const std::vector<std::string>& args) {
  Parsed parsed;
  if (args.empty()) return parsed;
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") return parsed;
  if (args[0] == "--version") {
    parsed.action = Action::Version;
    return parsed;
  }
  if (args[0] != "solve" && args[0] != "annual") {
    throw InputError("'" + args[0] + "' is not a command (expected solve or annual; see dayflux --help)");
  }
  const bool annual = args[0] == "annual";
  parsed.action = annual ? Action::Annual : Action::Solve;
  SolveCommand& cmd = parsed.solve;
  SolveRequest& r = cmd.request;
  annual::AnnualRequest& ar = parsed.annual.request;
  sky::DaylightSpec& d = r.daylight;
  bool have_scene = false;
  std::map<std::string, int> seen;

  using Handler = std::function<void(const std::string& option, const std::string& value)>;
  const std::map<std::string, Handler> with_value = {
      {"--sky", [&](auto&, auto& v) { d.sky = v; d.sky_given = true; }},
      {"--lat", [&](auto& o, auto& v) { d.latitude = parseNumber(v, o); }},
      {"--lon", [&](auto& o, auto& v) { d.longitude = parseNumber(v, o); }},
      {"--tz", [&](auto& o, auto& v) { d.timezone = parseNumber(v, o); }},
      {"--date",
       [&](auto& o, auto& v) {
         if (v.size() != 10 || v[4] != '-' || v[7] != '-') {
           throw InputError(o, "", "'" + v + "' is not a date YYYY-MM-DD");
         }
         d.year = parseInteger(v.substr(0, 4), o);
         d.month = parseInteger(v.substr(5, 2), o);
         d.day = parseInteger(v.substr(8, 2), o);
       }},
      {"--time",
       [&](auto& o, auto& v) {
         const auto colon = v.find(':');
         if (colon == std::string::npos || colon == 0 || v.size() - colon != 3) {
           throw InputError(o, "", "'" + v + "' is not a time HH:MM");
         }
         d.hour = parseInteger(v.substr(0, colon), o);
         d.minute = parseInteger(v.substr(colon + 1), o);
       }},
      {"--sun-altitude", [&](auto& o, auto& v) { d.sun_altitude = parseNumber(v, o); }},
      {"--sun-azimuth", [&](auto& o, auto& v) { d.sun_azimuth = parseNumber(v, o); }},
      {"--diffuse-horizontal-lux", [&](auto& o, auto& v) { d.diffuse_horizontal_lux = parseNumber(v, o); }},
      {"--direct-normal-lux", [&](auto& o, auto& v) { d.direct_normal_lux = parseNumber(v, o); }},
      {"--dni", [&](auto& o, auto& v) { d.dni = parseNumber(v, o); }},
      {"--dhi", [&](auto& o, auto& v) { d.dhi = parseNumber(v, o); }},
      {"--dew-point", [&](auto& o, auto& v) { d.dew_point = parseNumber(v, o); }},
      {"--ground-reflectance", [&](auto& o, auto& v) { d.ground_reflectance = parseNumber(v, o); }},
      {"--north", [&](auto& o, auto& v) { r.north = inRange(parseNumber(v, o), -360, 360, o, " deg"); }},
      {"--sensors", [&](auto&, auto& v) { r.sensors_file = v; }},
      {"--grid", [&](auto& o, auto& v) { r.grid = parseGridSpec(v, o); }},
      {"--element-size", [&](auto& o, auto& v) { r.mesh.element_size = inRange(parseNumber(v, o), 0.001, 100, o, " m"); }},
      {"--exterior-element-size", [&](auto& o, auto& v) { r.mesh.exterior_element_size = inRange(parseNumber(v, o), 0.001, 1000, o, " m"); }},
      {"--window-element-size", [&](auto& o, auto& v) { r.mesh.transition_element_size = inRange(parseNumber(v, o), 0.001, 100, o, " m"); }},
      {"--patch-size", [&](auto& o, auto& v) { r.mesh.patch_size = inRange(parseNumber(v, o), 0.001, 1000, o, " m"); }},
      {"--hemicube", [&](auto& o, auto& v) { r.solver.hemicube = int(inRange(parseInteger(v, o), 8, 4096, o)); }},
      {"--sensor-hemicube", [&](auto& o, auto& v) { r.sensor_hemicube = int(inRange(parseInteger(v, o), 8, 4096, o)); }},
      {"--window-hemicube", [&](auto& o, auto& v) { r.window_hemicube = int(inRange(parseInteger(v, o), 8, 4096, o)); }},
      {"--tolerance", [&](auto& o, auto& v) { r.solver.tolerance = inRange(parseNumber(v, o), 1e-6, 0.5, o); }},
      {"--hybrid-cells", [&](auto& o, auto& v) { r.solver.hybrid.threshold_cells = int(inRange(parseInteger(v, o), 1, 1000000, o)); }},
      {"--fresnel",
       [&](auto& o, auto& v) {
         if (v == "exact") {
           r.fresnel = FresnelModel::Exact;
         } else if (v == "schlick") {
           r.fresnel = FresnelModel::Schlick;
         } else {
           throw InputError(o, "", "unknown model '" + v + "' (expected exact or schlick)");
         }
       }},
      {"--gl", [&](auto& o, auto& v) { r.backend = gl::parseBackend(v, o); }},
      {"--out", [&](auto&, auto& v) { cmd.out_dir = v; }},
      {"--epw", [&](auto&, auto& v) { ar.epw_path = v; }},
      {"--occupancy",
       [&](auto& o, auto& v) {
         const auto dash = v.find('-');
         if (dash == std::string::npos) throw InputError(o, "", "'" + v + "' is not START-END hours (e.g. 8-18)");
         ar.schedule.start_hour = parseInteger(v.substr(0, dash), o);
         ar.schedule.end_hour = parseInteger(v.substr(dash + 1), o);
         if (ar.schedule.start_hour < 0 || ar.schedule.end_hour > 24 ||
             ar.schedule.start_hour >= ar.schedule.end_hour) {
           throw InputError(o, "", "'" + v + "': hours must satisfy 0 <= START < END <= 24");
         }
       }},
      {"--sky-subdivision", [&](auto& o, auto& v) { ar.sky_subdivision = int(inRange(parseInteger(v, o), 1, 4, o)); }},
      {"--ase-rule",
       [&](auto& o, auto& v) {
         if (v == "at-least") {
           ar.sun_exposure.comparison = annual::AseHours::AtLeast;
         } else if (v == "more-than") {
           ar.sun_exposure.comparison = annual::AseHours::MoreThan;
         } else {
           throw InputError(o, "", "unknown rule '" + v + "' (expected at-least or more-than)");
         }
       }},
      {"--view", [&](auto& o, auto& v) { cmd.views.push_back(*parseView(v, o)); }},
      {"--image-scale",
       [&](auto& o, auto& v) {
         if (v == "linear") {
           cmd.images.scale = FalseColourOptions::Scale::Linear;
         } else if (v == "log") {
           cmd.images.scale = FalseColourOptions::Scale::Log;
         } else {
           throw InputError(o, "", "unknown scale '" + v + "' (expected linear or log)");
         }
       }},
      {"--image-max-lux", [&](auto& o, auto& v) { cmd.images.max_lux = inRange(parseNumber(v, o), 1e-3, 1e7, o, " lux"); }},
      {"--image-width", [&](auto& o, auto& v) { cmd.images.view_width = int(inRange(parseInteger(v, o), 16, 8192, o, " px")); }},
  };
  for (size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--quiet") {
      cmd.quiet = true;
    } else if (a == "--no-hybrid") {
      r.solver.hybrid.enabled = false;
    } else if (a == "--no-exact-view") {
      r.sensor_exact = false;
    } else if (a == "--hourly") {
      if (!annual) throw InputError("option --hourly", "", "is for dayflux annual");
      ar.hourly = true;
    } else if (a == "--no-images") {
      cmd.images.enabled = false;
    } else if (a == "--no-contours") {
      cmd.images.contours = false;
    } else if (a == "--help" || a == "-h") {
      parsed.action = Action::Help;
      return parsed;
    } else if (a.rfind("--", 0) == 0) {
      const auto it = with_value.find(a);
      if (it == with_value.end()) throw InputError("option " + a, "", "unknown option (see dayflux --help)");
      if (i + 1 >= args.size()) throw InputError("option " + a, "", "needs a value");
      if (a != "--view" && seen[a]++ > 0) throw InputError("option " + a, "", "given twice");
      it->second("option " + a, args[++i]);
    } else if (!have_scene) {
      r.scene_path = a;
      have_scene = true;
    } else {
      throw InputError("'" + a + "' is unexpected: only one scene file is solved at a time");
    }
  }
  if (!have_scene) {
    throw InputError(std::string("dayflux ") + args[0] + ": no scene file given (dayflux " + args[0] +
                     " SCENE.gltf ... --out DIR)");
  }
  if (cmd.out_dir.empty()) throw InputError("option --out", "", "is required: where should the results go?");
  const char* sky_options[] = {"--sky", "--lat", "--lon", "--tz", "--date", "--time", "--sun-altitude",
                               "--sun-azimuth", "--diffuse-horizontal-lux", "--direct-normal-lux",
                               "--dni", "--dhi", "--dew-point"};
  const char* annual_options[] = {"--epw", "--occupancy", "--sky-subdivision", "--ase-rule"};
  if (annual) {
    for (const char* o : sky_options) {
      if (seen.count(o)) {
        throw InputError(std::string("option ") + o, "", "is for dayflux solve: an annual run takes its skies from --epw");
      }
    }
    if (ar.epw_path.empty()) throw InputError("option --epw", "", "is required: dayflux annual needs a weather file");
    ar.solve = r;
    ar.ground_reflectance = r.daylight.ground_reflectance;
    parsed.annual.out_dir = cmd.out_dir;
    parsed.annual.quiet = cmd.quiet;
    parsed.annual.images = cmd.images;
  } else {
    for (const char* o : annual_options) {
      if (seen.count(o)) throw InputError(std::string("option ") + o, "", "is for dayflux annual");
    }
  }
  return parsed;
}

}  // namespace dayflux::cli
