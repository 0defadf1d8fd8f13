#include "io/results.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "io/sensor_status.h"

namespace dayflux {

namespace {

std::string number(double v, const char* format) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// The daylight factor's reference illuminance, 0 where a daylight factor is not defined.
double daylightReference(const SolveResult& r) {
  return sky::daylightFactorUnavailable(r.daylight).empty() ? r.daylight.diffuse_horizontal : 0.0;
}

struct Stats {
  size_t count = 0;
  double min = 0, mean = 0, max = 0;
};

Stats statsOf(const std::vector<double>& v) {
  Stats s;
  s.count = v.size();
  if (v.empty()) return s;
  s.min = *std::min_element(v.begin(), v.end());
  s.max = *std::max_element(v.begin(), v.end());
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / double(v.size());
  return s;
}

nlohmann::ordered_json illuminanceStats(const std::vector<double>& lux, double reference) {
  nlohmann::ordered_json j;
  const Stats s = statsOf(lux);
  j["count"] = s.count;
  j["min_lux"] = s.min;
  j["mean_lux"] = s.mean;
  j["max_lux"] = s.max;
  // Uniformity as lighting standards use it: minimum over mean (and over maximum).
  j["uniformity_min_mean"] = s.mean > 0 ? s.min / s.mean : 0.0;
  j["uniformity_min_max"] = s.max > 0 ? s.min / s.max : 0.0;
  if (reference > 0) {
    std::vector<double> df;
    for (double e : lux) df.push_back(100 * e / reference);
    const Stats d = statsOf(df);
    nlohmann::ordered_json dj;
    dj["min_pct"] = d.min;
    dj["mean_pct"] = d.mean;
    dj["max_pct"] = d.max;
    size_t above2 = 0;
    for (double x : df) above2 += x >= 2.0;
    dj["fraction_at_least_2pct"] = df.empty() ? 0.0 : double(above2) / double(df.size());
    j["daylight_factor"] = dj;
  }
  return j;
}

nlohmann::ordered_json solverJson(const SolverStats& s) {
  nlohmann::ordered_json j;
  j["shots"] = s.shots;
  j["hemicubes"] = s.hemicubes;
  j["injected_lm"] = s.injected;
  j["absorbed_lm"] = s.absorbed;
  j["escaped_lm"] = s.escaped;
  j["unshot_lm"] = s.unshot;
  j["residual_pct"] = s.injected > 0 ? 100 * s.unshot / s.injected : 0.0;
  j["converged"] = s.converged;
  j["seconds"] = s.seconds;
  return j;
}

// The statistics of rows [first, first + count) of sensors.csv, leaving out the flagged ones
// (a grid point in a cabinet would only drag the minimum and the uniformity down to nothing;
// the pictures' legends leave out the same points, so their numbers are these), and how many
// were left out.
nlohmann::ordered_json rowStats(const SolveResult& r, const std::vector<SensorStatus>& status, size_t first,
                                size_t count, double reference) {
  std::vector<double> lux;
  size_t flagged = 0;
  for (size_t i = first; i < first + count; ++i) {
    if (status[i] != SensorStatus::Ok) {
      ++flagged;
    } else {
      lux.push_back(r.readings[i].illuminance);
    }
  }
  nlohmann::ordered_json j = illuminanceStats(lux, reference);
  j["flagged"] = flagged;
  return j;
}

}  // namespace

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c == '\n' || c == '\r' ? ' ' : c;
  }
  return q + "\"";
}

std::string sensorsCsv(const SolveResult& r) {
  // The grid column is there only where the model's own grids are the sensors, so a file read
  // by position keeps its columns.
  const bool grids = !r.model_grids.empty();
  std::string out = std::string("x,y,z,dx,dy,dz,illuminance_lux,daylight_factor_pct,status") +
                    (grids ? ",grid\n" : "\n");
  const double reference = daylightReference(r);
  for (size_t i = 0; i < r.sensors.size(); ++i) {
    const Sensor& s = r.sensors[i];
    const SensorReading& reading = r.readings[i];
    const double e = reading.illuminance;
    out += number(s.position.x, "%.6g") + "," + number(s.position.y, "%.6g") + "," +
           number(s.position.z, "%.6g") + "," + number(s.direction.x, "%.6g") + "," +
           number(s.direction.y, "%.6g") + "," + number(s.direction.z, "%.6g") + ",";
    // A flagged sensor's reading is no data (the pictures' grey, the EXR's NaN): its cells stay
    // empty, as the daylight factor's does where it is not defined, so no spreadsheet averages
    // a number that only looks like one; the status says why.
    const bool flagged = statusOf(reading) != SensorStatus::Ok;
    // Values are written as the float the EXR maps hold, to all its digits, so the pictures'
    // pixels equal the table exactly.
    if (!flagged) out += number(double(float(e)), "%.9g");
    out += ",";
    if (!flagged && reference > 0) out += number(double(float(100 * e / reference)), "%.9g");
    out += ",";
    out += statusText(reading);
    if (grids) out += "," + csvField(gridOfSensor(r.model_grids, i));
    out += "\n";
  }
  return out;
}

nlohmann::ordered_json summaryJson(const SolveRequest& request, const SolveResult& r) {
  nlohmann::ordered_json j;
  j["dayflux_version"] = DAYFLUX_VERSION;
  j["scene"] = request.scene_path;

  nlohmann::ordered_json sky;
  sky["model"] = r.daylight.sky ? r.daylight.sky->model().name() : "none";
  sky["description"] = r.daylight.description;
  sky["diffuse_horizontal_lux"] = r.daylight.diffuse_horizontal;
  sky["global_horizontal_lux"] = r.daylight.global_horizontal;
  sky["unobstructed_horizontal_lux"] = r.daylight.diffuse_horizontal;
  const std::string no_df = sky::daylightFactorUnavailable(r.daylight);
  sky["daylight_factor_defined"] = no_df.empty();
  if (!no_df.empty()) sky["daylight_factor_note"] = "no daylight factors: " + no_df;
  sky["ground_reflectance"] = r.daylight.ground_reflectance;
  sky["ground_luminance_cd_m2"] = r.daylight.ground_luminance;
  if (r.daylight.sky) sky["zenith_luminance_cd_m2"] = r.daylight.sky->zenithLuminance();
  nlohmann::ordered_json details = nlohmann::ordered_json::object();
  for (const auto& [k, v] : r.daylight.details) details[k] = v;
  sky["details"] = details;
  j["sky"] = sky;

  nlohmann::ordered_json sun;
  sun["present"] = r.daylight.sun.up;
  sun["altitude_deg"] = r.daylight.sun.altitude / sky::kDeg;
  sun["azimuth_deg"] = r.daylight.sun.azimuth / sky::kDeg;
  sun["direct_normal_lux"] = r.daylight.sun.up ? r.daylight.sun.direct_normal : 0.0;
  j["sun"] = sun;

  nlohmann::ordered_json elements;
  elements["total"] = r.mesh.elements.size();
  elements["interior"] = r.mesh.count(Role::Interior);
  elements["exterior"] = r.mesh.count(Role::Exterior);
  elements["window"] = r.mesh.count(Role::Window);
  elements["opening"] = r.mesh.count(Role::Opening);
  elements["patches"] = r.mesh.patches.size();
  elements["element_size_m"] = r.mesh.element_size;
  elements["exterior_element_size_m"] = r.mesh.exterior_element_size;
  elements["exterior_surfaces_unseen"] = r.mesh.exterior_surfaces_unseen;
  elements["window_element_size_m"] = r.mesh.transition_element_size;
  elements["patch_size_m"] = r.mesh.patch_size;
  elements["scene_triangles"] = r.scene.triangleCount();
  elements["degenerate_triangles_skipped"] = r.scene.degenerate_triangles;
  j["elements"] = elements;

  nlohmann::ordered_json settings;
  settings["hemicube"] = request.solver.hemicube;
  settings["sensor_hemicube"] = request.sensor_hemicube;
  settings["window_hemicube"] =
      request.window_hemicube > 0 ? request.window_hemicube : request.solver.hemicube;
  settings["tolerance"] = request.solver.tolerance;
  settings["hybrid"] = request.solver.hybrid.enabled;
  settings["hybrid_threshold_cells"] = request.solver.hybrid.threshold_cells;
  settings["fresnel"] = request.fresnel == FresnelModel::Exact ? "exact" : "schlick";
  settings["north_deg"] = request.north;
  j["settings"] = settings;

  nlohmann::ordered_json gl;
  gl["backend"] = r.gl.backend;
  gl["vendor"] = r.gl.vendor;
  gl["renderer"] = r.gl.renderer;
  gl["version"] = r.gl.version;
  j["gl"] = gl;

  nlohmann::ordered_json solve;
  solve["exterior"] = solverJson(r.exterior);
  solve["interior"] = solverJson(r.interior);
  // The unshot flux put back as an ambient irradiance on every interior element.
  solve["interior"]["ambient_lux"] = photopic(r.interior_ambient);
  solve["projections"] = r.projections;
  solve["window_elements"] = r.window_elements;
  solve["transmitted_lm"] = r.transmitted_flux;
  solve["direct_sun_lm"] = r.sun_flux;
  j["solve"] = solve;

  const double reference = daylightReference(r);
  nlohmann::ordered_json sensors;
  const std::vector<SensorStatus> status = sensorStatus(r);
  const size_t rows = r.readings.size();
  sensors["all"] = rowStats(r, status, 0, rows, reference);
  if (r.pts_count > 0) sensors["points"] = rowStats(r, status, 0, r.pts_count, reference);
  if (r.grid) {
    nlohmann::ordered_json g = rowStats(r, status, r.pts_count, rows - r.pts_count, reference);
    g["height_m"] = request.grid->height;
    g["spacing_m"] = request.grid->spacing;
    g["columns"] = r.grid->columns;
    g["rows"] = r.grid->rows;
    sensors["grid"] = g;
  }
  if (!r.model_grids.empty()) {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const SensorGridRange& g : r.model_grids) {
      nlohmann::ordered_json gj;
      gj["identifier"] = g.identifier;
      gj["first_row"] = g.first;
      gj["sensors"] = g.count;
      gj["illuminance"] = rowStats(r, status, g.first, g.count, reference);
      list.push_back(gj);
    }
    sensors["model_grids"] = list;
  }
  sensors["flagged"] = flaggedJson(status);
  sensors["inside_geometry"] = insideGeometryIndices(status);
  j["sensors"] = sensors;

  nlohmann::ordered_json timings;
  for (const auto& t : r.timings) timings[t.name] = t.seconds;
  timings["total"] = r.total_seconds;
  j["timings_s"] = timings;
  j["warnings"] = r.warnings;
  return j;
}

}  // namespace dayflux
