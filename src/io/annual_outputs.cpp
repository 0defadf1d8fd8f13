#include "io/annual_outputs.h"

#include <cstdio>
#include <limits>

#include "core/error.h"
#include "io/annual_glare_outputs.h"
#include "io/results.h"
#include "io/sensor_status.h"

namespace dayflux {

namespace {
std::string num(double v, const char* f = "%.6g") {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}
}  // namespace

std::string annualCsv(const annual::AnnualResult& r) {
  std::string out =
      "x,y,z,dx,dy,dz,da_pct,cda_pct,udi_fell_short_pct,udi_useful_pct,udi_exceeded_pct,"
      "udi_original_useful_pct,udi_supplementary_pct,udi_autonomous_pct,passes_sda,"
      "ase_hours,fails_ase,status,lm83_da_pct,lm83_passes_sda,lm83_ase_hours,lm83_fails_ase,"
      "daylight_factor_pct" + std::string(r.model_grids.empty() ? "\n" : ",grid\n");
  auto grid = [&](size_t i) { return r.model_grids.empty() ? std::string() : "," + csvField(gridOfSensor(r.model_grids, i)); };
  DAYFLUX_CHECK_EQ(r.lm83.da.size(), r.sensors.size());
  DAYFLUX_CHECK_EQ(r.daylight_factor.size(), r.sensors.size());
  const std::vector<SensorStatus> status = sensorStatus(r.coefficients, r.sensors.size());
  for (size_t i = 0; i < r.sensors.size(); ++i) {
    const Sensor& s = r.sensors[i];
    const annual::PointDaylight& d = r.daylight[i];
    out += num(s.position.x) + "," + num(s.position.y) + "," + num(s.position.z) + "," +
           num(s.direction.x) + "," + num(s.direction.y) + "," + num(s.direction.z) + ",";
    if (status[i] != SensorStatus::Ok) {
      // No data, as in sensors.csv: eleven empty metrics (da_pct .. fails_ase), then the reason.
      out += std::string(11, ',') + sensorStatusText(status[i]) + std::string(5, ',') + grid(i) + "\n";
      continue;
    }
    const double lm83_da = r.lm83.da[i];
    const bool lm83_passes = r.lm83.passes_sda[i];
    const bool lm83_fails = r.lm83.fails_ase[i];
    out += num(d.da, "%.4f") + "," + num(d.cda, "%.4f") + "," + num(d.udi.fell_short, "%.4f") + "," +
           num(d.udi.useful, "%.4f") + "," + num(d.udi.exceeded, "%.4f") + "," +
           num(d.udi_original.useful, "%.4f") + "," + num(d.udi_supplementary, "%.4f") + "," +
           num(d.udi_autonomous, "%.4f") + "," + (d.passes_sda ? "1" : "0") + "," +
           std::to_string(r.ase_hours[i]) + "," + (r.ase_fails[i] ? "1" : "0") + ",ok," + num(lm83_da, "%.4f") +
           "," + (lm83_passes ? "1" : "0") + "," + std::to_string(r.lm83.ase_hours[i]) + "," + (lm83_fails ? "1" : "0") +
           "," + num(r.daylight_factor[i], "%.4f") + grid(i) + "\n";
  }
  return out;
}

std::string hourlyCsv(const annual::AnnualResult& r) {
  std::string out = "month,day,hour";
  for (size_t s = 0; s < r.sensors.size(); ++s) {
    out += ",s";
    out += std::to_string(s);
  }
  out += "\n";
  // A flagged sensor's column stays empty: no hour of it is data.
  const std::vector<bool> counted = countedSensors(sensorStatus(r.coefficients, r.sensors.size()));
  const size_t hours = r.epw.records.size();
  for (size_t h = 0; h < hours; ++h) {
    const auto& rec = r.epw.records[h];
    out += std::to_string(rec.month) + "," + std::to_string(rec.day) + "," + std::to_string(rec.hour);
    for (size_t s = 0; s < r.sensors.size(); ++s) {
      out += ',';
      if (counted[s]) out += num(r.hourly[s * hours + h], "%.6g");
    }
    out += "\n";
  }
  return out;
}

namespace {

nlohmann::ordered_json lm83Json(const annual::AnnualRequest& q, const annual::AnnualResult& r) {
  const annual::Lm83Result& m = r.lm83;
  nlohmann::ordered_json j;
  j["edition"] = m.edition;
  j["label"] = annual::sdaLabel(m);
  j["operable_shading"] = m.operable_shading;
  j["sda_300_50_pct"] = m.sda;
  j["ase_1000_250h_pct"] = m.ase;
  j["ase_rule"] = q.lm83.sun_exposure.comparison == annual::AseHours::MoreThan ? "> 250 h" : ">= 250 h";
  j["analysis_period"] = "08:00-18:00 local clock time";
  j["daylight_saving"] = annual::describeDaylightSaving(q.dst, r.dst_year);
  j["occupied_hours"] = m.occupied_hours;
  j["shading_rule"] = "shades close in an hour when more than 2 % of the counted points get >= 1000 lx of beam "
                      "sunlight (all groups together); the fewest groups close that bring it to 2 % or less, "
                      "least sun left among those, then the lowest group order";
  nlohmann::ordered_json groups = nlohmann::ordered_json::array();
  const std::vector<int> operable = annual::operableGroups(r.scene);
  for (size_t k = 0; k < operable.size(); ++k) {
    const ShadeGroup& g = r.scene.shade_groups[size_t(operable[k])];
    groups.push_back({{"group", g.identifier}, {"hours_closed", m.group_closed_hours[k]}});
  }
  j["groups"] = groups;
  nlohmann::ordered_json fixed = nlohmann::ordered_json::array();
  for (const ShadeGroup& g : r.scene.shade_groups) {
    if (!g.operable) fixed.push_back(g.identifier);
  }
  j["fixed_shades"] = fixed;
  j["hours_any_closed"] = m.hours_any_closed;
  j["hours_over_limit"] = m.hours_over_limit;
  j["departures"] = m.departures;
  return j;
}

nlohmann::ordered_json levelsJson(const annual::en17037::IlluminanceResult& ill) {
  nlohmann::ordered_json levels = nlohmann::ordered_json::array();
  for (const auto& l : ill.levels) {
    levels.push_back({{"level", l.level.name}, {"target_lux", l.level.target}, {"minimum_lux", l.level.minimum},
                      {"hours_target_reached", l.target_hours}, {"hours_minimum_reached", l.minimum_hours},
                      {"met", l.met}});
  }
  return levels;
}

nlohmann::ordered_json en17037Json(const annual::AnnualResult& r) {
  namespace en = annual::en17037;
  const annual::En17037Result& e = r.en17037;
  nlohmann::ordered_json j;
  j["edition"] = "EN 17037:2018+A1:2021";
  j["openings"] = e.openings == en::Openings::RoofOpenings ? "roof" : "vertical or inclined";
  j["daylight_hours"] = e.daylight_hours;
  j["daylight_hours_ranked_by"] = "exterior global horizontal illuminance (the Perez model's, from the EPW's irradiance)";
  j["median_diffuse_horizontal_lux"] = e.median_diffuse_lux;
  nlohmann::ordered_json targets = nlohmann::ordered_json::array();
  for (const auto& t : e.df_targets) {
    if (t.level.name) targets.push_back({{"level", t.level.name}, {"target_df_pct", t.target_df}, {"minimum_df_pct", t.minimum_df}});
  }
  j["daylight_factor_targets"] = targets;
  nlohmann::ordered_json planes = nlohmann::ordered_json::array();
  for (const auto& p : e.planes) {
    nlohmann::ordered_json df = nlohmann::ordered_json::array();
    for (const auto& l : p.daylight_factor.levels) {
      if (!l.level.name) continue;  // no median: no daylit hour
      df.push_back({{"level", l.level.name}, {"share_at_target_pct", l.target_share},
                    {"share_at_minimum_pct", l.minimum_share}, {"met", l.met}});
    }
    planes.push_back({{"plane", p.name},
                      {"points_counted", p.points_counted},
                      {"illuminance_method", {{"levels", levelsJson(p.illuminance)}, {"met", en::levelName(p.illuminance.highest)}}},
                      {"daylight_factor_method", {{"levels", df}, {"met", en::levelName(p.daylight_factor.highest)}}}});
  }
  j["planes"] = planes;
  const annual::SunlightExposure& sun = r.sunlight;
  nlohmann::ordered_json windows = nlohmann::ordered_json::array();
  for (const auto& w : sun.windows) {
    windows.push_back({{"window", w.window},
                       {"reference_point", {w.reference_point.x, w.reference_point.y, w.reference_point.z}},
                       {"hours", w.hours},
                       {"met", en::levelName(w.level)}});
  }
  char date[16];
  std::snprintf(date, sizeof date, "%04d-%02d-%02d", sun.year, sun.month, sun.day);
  nlohmann::ordered_json rooms = nlohmann::ordered_json::array();
  bool named_rooms = false;
  for (const auto& room : sun.rooms) {
    named_rooms = named_rooms || !room.room.empty();
    nlohmann::ordered_json names = nlohmann::ordered_json::array();
    for (size_t w : room.windows) names.push_back(sun.windows[w].window);
    rooms.push_back({{"room", room.room}, {"windows", names}, {"hours", room.hours}, {"met", en::levelName(room.level)}});
  }
  j["sunlight_exposure"] = {{"date", date},
                            {"minimum_altitude_deg", sun.minimum_altitude_deg},
                            {"windows", windows},
                            {"rooms", rooms},
                            {"hours", sun.hours},
                            {"met", en::levelName(sun.level)},
                            {"scope", named_rooms ? "rooms: each room's windows together (the model's rooms); hours and "
                                                    "met: every window of the model together"
                                                  : "every window of the model together (the model names no rooms)"}};
  j["shades"] = "every operable shade open, fixed ones drawn";
  j["not_confirmed"] = e.not_confirmed;
  return j;
}

}  // namespace

std::vector<std::string> complianceTable(const annual::AnnualRequest& q, const annual::AnnualResult& r) {
  std::vector<std::string> lines;
  char buf[512];
  const annual::Lm83Result& m = r.lm83;
  std::snprintf(buf, sizeof buf, "%-44s %6.1f %%", annual::sdaLabel(m).c_str(), m.sda);
  lines.push_back(buf);
  std::snprintf(buf, sizeof buf, "%-44s %6.1f %%  (%s, shades open)", "ASE1000,250h (IES LM-83-12)", m.ase,
                q.lm83.sun_exposure.comparison == annual::AseHours::MoreThan ? "> 250 h" : ">= 250 h");
  lines.push_back(buf);
  const std::vector<int> operable = annual::operableGroups(r.scene);
  for (size_t k = 0; k < operable.size(); ++k) {
    std::snprintf(buf, sizeof buf, "  shade group '%s' closed %lld of %lld occupied hours",
                  r.scene.shade_groups[size_t(operable[k])].identifier.c_str(), (long long)m.group_closed_hours[k],
                  (long long)m.occupied_hours);
    lines.push_back(buf);
  }
  std::snprintf(buf, sizeof buf, "EN 17037 exposure to sunlight, %02d-%02d: %.1f h (%s)", r.sunlight.month,
                r.sunlight.day, r.sunlight.hours, annual::en17037::levelName(r.sunlight.level));
  lines.push_back(buf);
  for (const auto& room : r.sunlight.rooms) {
    if (room.room.empty()) continue;
    std::snprintf(buf, sizeof buf, "  room %-20s %.1f h (%s)", ("'" + room.room + "':").c_str(), room.hours,
                  annual::en17037::levelName(room.level));
    lines.push_back(buf);
  }
  for (const auto& p : r.en17037.planes) {
    std::snprintf(buf, sizeof buf, "EN 17037 daylight provision, %-15s illuminance method: %s; daylight factor method: %s",
                  p.name.c_str(), annual::en17037::levelName(p.illuminance.highest),
                  annual::en17037::levelName(p.daylight_factor.highest));
    lines.push_back(buf);
  }
  for (const std::string& line : glareComplianceLines(r)) lines.push_back(line);
  return lines;
}

nlohmann::ordered_json annualSummary(const annual::AnnualRequest& q, const annual::AnnualResult& r) {
  nlohmann::ordered_json j;
  j["dayflux_version"] = DAYFLUX_VERSION;
  j["scene"] = q.solve.scene_path;
  j["weather"] = {{"file", q.epw_path},
                  {"city", r.epw.location.city},
                  {"country", r.epw.location.country},
                  {"latitude_deg", r.epw.location.latitude},
                  {"longitude_deg", r.epw.location.longitude},
                  {"time_zone_h", r.epw.location.time_zone},
                  {"records", r.epw.records.size()}};
  j["hours"] = {{"daylit", r.daylit_hours},
                {"occupied", r.occupied_hours},
                {"occupied_dark", r.occupied_dark_hours},
                {"skipped_no_diffuse", r.skipped_hours},
                {"occupancy", std::to_string(q.schedule.start_hour) + ":00-" +
                                  std::to_string(q.schedule.end_hour) + ":00 local standard time"}};
  // The same sensors as sDA and ASE count (annual_run.cpp): flagged ones are no data.
  const std::vector<SensorStatus> status = sensorStatus(r.coefficients, r.sensors.size());
  double da = 0, udi = 0;
  size_t counted = 0;
  for (size_t i = 0; i < r.daylight.size() && i < status.size(); ++i) {
    if (status[i] != SensorStatus::Ok) continue;
    da += r.daylight[i].da;
    udi += r.daylight[i].udi.useful;
    ++counted;
  }
  const double n = double(std::max<size_t>(1, counted));
  j["metrics"] = {{"sda_300_50_pct", r.sda},
                  {"ase_1000_250h_pct", r.ase},
                  {"mean_da_300_pct", da / n},
                  {"mean_udi_100_3000_pct", udi / n},
                  {"ase_rule", q.sun_exposure.comparison == annual::AseHours::AtLeast ? ">= 250 h" : "> 250 h"},
                  {"sensors", r.sensors.size()},
                  {"sensors_counted", counted}};
  j["lm83"] = lm83Json(q, r);
  j["en17037"] = en17037Json(r);
  if (!r.glare.empty()) j["glare"] = annualGlareJson(q, r);
  nlohmann::ordered_json sensors;
  sensors["flagged"] = flaggedJson(status);
  sensors["inside_geometry"] = insideGeometryIndices(status);
  j["sensors"] = sensors;
  const auto& c = r.coefficients;
  j["coefficients"] = {{"sky_patches", c.patches.size()},
                       {"sun_bins", c.sun_bins.size()},
                       {"sun_directions", r.daylit_hours},
                       {"elements", c.elements},
                       {"window_elements", c.window_elements},
                       {"hemicubes", c.hemicubes},
                       {"projections", c.projections}};
  nlohmann::ordered_json t;
  for (const auto& s : c.timings) t["coefficients: " + s.name] = s.seconds;
  t["coefficients"] = r.coefficient_seconds;
  t["hourly evaluation"] = r.hourly_seconds;
  if (!r.glare.empty()) t["hourly evaluation: glare"] = r.glare_seconds;
  t["total"] = r.total_seconds;
  j["timings_s"] = t;
  j["gl"] = {{"backend", c.gl.backend}, {"renderer", c.gl.renderer}, {"version", c.gl.version}};
  j["warnings"] = r.warnings;
  return j;
}

namespace {

// A DA map (0..100 %, the 50 % contour) as OpenEXR and false colour: `base`.exr and `base`.png.
void writeDaMap(OutputFiles& out, const std::string& base, const FloatImage& map, const std::string& title,
                const ImageOptions& options, ImageMetadata attributes) {
  FalseColourOptions f;
  f.contours = options.contours;
  f.title = title;
  f.unit = "%";
  f.min = 0;
  f.max = 100;
  f.contour_levels = {50};
  attributes.push_back({"dayflux:no_data", kGridNoData});
  writeExr(out.stage(base + ".exr"), map, "da_pct", attributes);
  writePng(out.stage(base + ".png"), falseColour(map, f));
}

}  // namespace

std::vector<std::string> writeAnnualImages(const annual::AnnualResult& r, const ImageOptions& options,
                                           OutputFiles& out) {
  std::vector<std::string> written;
  if (!options.enabled || !r.grid) return written;
  SolveResult shape;  // gridImage needs only the grid and the point offset
  shape.grid = r.grid;
  shape.pts_count = r.pts_count;
  // Flagged sensors are NaN: no data in the maps and out of their legends.
  const std::vector<bool> counted = countedSensors(sensorStatus(r.coefficients, r.sensors.size()));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> da, ase;
  for (size_t i = 0; i < r.sensors.size(); ++i) {
    da.push_back(counted[i] ? r.daylight[i].da : nan);
    ase.push_back(counted[i] ? double(r.ase_hours[i]) : nan);
  }
  writeDaMap(out, "grid-da", gridImage(shape, da), "Daylight autonomy DA300", options,
             {{"units", "% of occupied hours"}});
  FalseColourOptions f;
  f.contours = options.contours;
  f.title = "Direct sun: hours above 1000 lux (ASE)";
  f.unit = "h";
  f.min = 0;
  f.max = std::numeric_limits<double>::quiet_NaN();
  f.contour_levels = {250};
  writePng(out.stage("grid-ase.png"), falseColour(gridImage(shape, ase), f));
  written = {"grid-da.exr", "grid-da.png", "grid-ase.png"};
  if (!r.lm83.operable_shading) return written;
  // LM-83's DA, the shades operated: its title says how long each group was closed.
  std::vector<double> lm83_da;
  for (size_t i = 0; i < r.sensors.size(); ++i) lm83_da.push_back(counted[i] ? r.lm83.da[i] : nan);
  const std::vector<int> operable = annual::operableGroups(r.scene);
  std::string closed;
  for (size_t k = 0; k < operable.size(); ++k) {
    closed += (k ? ", " : "") + r.scene.shade_groups[size_t(operable[k])].identifier + " closed " +
              std::to_string(r.lm83.group_closed_hours[k]) + " h";
  }
  writeDaMap(out, "grid-lm83-da", gridImage(shape, lm83_da), "LM-83 DA300, shades operated (" + closed + ")",
             options, {{"units", "% of occupied hours, LM-83 shading"}, {"dayflux:shades", closed}});
  written.insert(written.end(), {"grid-lm83-da.exr", "grid-lm83-da.png"});
  return written;
}

}  // namespace dayflux
