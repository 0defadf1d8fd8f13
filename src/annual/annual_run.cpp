#include "annual/annual_run.h"

#include <algorithm>
#include <cmath>
#include <deque>

#include "daylight/model_input.h"
#include "radiosity/item_workers.h"

#include "core/error.h"
#include "io/pts.h"
#include "io/view_outputs.h"
#include "io/sensor_status.h"
#include "scene/gltf_loader.h"
#include "sky/perez.h"
#include "sky/sky_model.h"
#include "sky/solar_position.h"

namespace dayflux::annual {

std::vector<double> patchLuminances(const sky::SkyModel& model, double integral,
                                    double diffuse_horizontal,
                                    const std::vector<sky::SkyPatch>& patches, int samples) {
  std::vector<double> out(patches.size(), 0.0);
  const double scale = integral > 0 ? diffuse_horizontal / integral : 0.0;
  for (size_t i = 0; i < patches.size(); ++i) {
    const sky::SkyPatch& p = patches[i];
    // Equal steps in sin(altitude) and azimuth: equal solid angles, so the mean is a plain
    // average of the samples.
    const double z_lo = std::sin(p.altitude_lo);
    const double z_hi = p.altitude_hi >= sky::kPi / 2 ? 1.0 : std::sin(p.altitude_hi);
    double sum = 0;
    for (int a = 0; a < samples; ++a) {
      const double z = z_lo + (a + 0.5) * (z_hi - z_lo) / samples;
      const double r = std::sqrt(std::max(0.0, 1 - z * z));
      for (int b = 0; b < samples; ++b) {
        const double az = p.azimuth_lo + (b + 0.5) * (p.azimuth_hi - p.azimuth_lo) / samples;
        sum += model.relativeLuminance({r * std::sin(az), r * std::cos(az), z});
      }
    }
    out[i] = scale * sum / (samples * samples);
  }
  return out;
}

void evaluateHour(const Coefficients& c, const std::vector<double>& patch_luminance,
                  double ground_luminance, double direct_normal, const sky::Enu& sun,
                  int sun_index, std::vector<float>& total, std::vector<float>& direct_only) {
  const size_t K = c.patches.size(), B = c.sun_bins.size(), H = sun_index >= 0 ? c.direct.size() / std::max<size_t>(1, c.sensors) : 0;
  total.assign(c.sensors, 0.0f);
  direct_only.assign(c.sensors, 0.0f);
  std::vector<std::pair<size_t, double>> bins;
  if (sun_index >= 0 && direct_normal > 0 && B > 0) bins = sunBinWeights(c.sun_bins, sun);
  for (size_t s = 0; s < c.sensors; ++s) {
    double e = ground_luminance * c.ground[s];
    const float* dc = &c.sky[s * K];
    for (size_t k = 0; k < K; ++k) e += dc[k] * patch_luminance[k];
    for (const auto& [b, w] : bins) e += direct_normal * w * c.sun[s * B + b];
    double d = 0;
    if (sun_index >= 0 && direct_normal > 0) d = direct_normal * c.direct[s * H + size_t(sun_index)];
    total[s] = float(e + d);
    direct_only[s] = float(d);
  }
}

namespace {

// EN 17037's reference planes: the model's own grids (each a room's), else all the sensors.
std::vector<ReferencePlane> referencePlanes(const AnnualResult& r) {
  std::vector<ReferencePlane> planes;
  for (const auto& g : r.model_grids) planes.push_back({g.identifier, g.first, g.count});
  if (planes.empty()) planes.push_back({r.grid && r.pts_count == 0 ? "grid" : "sensors", 0, r.sensors.size()});
  return planes;
}

// Daylight factors (%) under the CIE overcast sky, with the ground it lights (reflectance
// `ground_reflectance`), every operable shade open; 0 for sensors out of the statistics.
std::vector<double> overcastDaylightFactors(const AnnualResult& r, double ground_reflectance,
                                            const std::vector<bool>& counted) {
  const auto model = sky::makeSkyModel("cie-overcast", 0, 0);
  const double outside = 10000;  // lux on the unobstructed horizontal: any scale will do
  const auto patches = patchLuminances(*model, sky::horizontalIntegral(*model), outside, r.coefficients.patches);
  std::vector<std::vector<float>> totals(r.sets.size()), directs(r.sets.size());
  for (size_t i = 0; i < r.sets.size(); ++i) {
    evaluateHour(r.sets[i].coefficients, patches, ground_reflectance * outside / kPiValue, 0, {0, 0, 1}, -1,
                 totals[i], directs[i]);
  }
  const HourLight light = combineSets(r.scene, r.sets, totals, directs, counted, ShadingRule{});
  std::vector<double> df(r.sensors.size(), 0.0);
  for (size_t s = 0; s < df.size(); ++s) {
    if (counted[s]) df[s] = 100.0 * light.all_open[s] / outside;
  }
  return df;
}

}  // namespace

AnnualResult runAnnual(const AnnualRequest& request, Progress& progress) {
  Stopwatch total_clock;
  AnnualResult result;
  request.schedule.validate();
  request.daylight.validate();
  request.sun_exposure.validate();
  if (!(request.ground_reflectance >= 0 && request.ground_reflectance <= 1)) {
    throw InputError("option --ground-reflectance", "", "must be within 0..1");
  }
  if (request.sky_subdivision < 1 || request.sky_subdivision > 4) {
    throw InputError("option --sky-subdivision", "", "must be 1 (Tregenza) .. 4 (Reinhart MF:4)");
  }
  en17037::validateSunlightDate(2023, request.sunlight_month, request.sunlight_day);
  result.epw = readEpw(request.epw_path);
  const Epw& epw = result.epw;
  if (!request.solve.sensors_file.empty()) readPts(request.solve.sensors_file);

  progress.begin("loading " + request.solve.scene_path);
  result.scene = loadModelForRun(request.solve);
  progress.end();
  result.model = checkForRun(result.scene, request.solve, result.warnings);
  result.sensors = readSensorsFor(request.solve, result.scene, result.model);
  result.pts_count = result.sensors.size();
  result.model_grids = appendModelGrids(request.solve, result.scene, result.sensors);
  const bool transitions = result.scene.triangleCount(Role::Window) + result.scene.triangleCount(Role::Opening) > 0;
  if (!transitions || result.scene.triangleCount(Role::Interior) == 0) {
    throw InputError(request.solve.scene_path, "",
                     "an annual daylight run needs interior surfaces and a window or opening");
  }
  if (request.solve.grid) {
    result.grid = makeGrid(result.scene, *request.solve.grid);
    result.sensors.insert(result.sensors.end(), result.grid->sensors.begin(), result.grid->sensors.end());
  }
  if (result.sensors.empty()) {
    throw InputError("dayflux annual: no sensors: give --grid H:S or --sensors FILE.pts");
  }

  // ---- the hours: sun position, Perez parameters ----
  struct Hour {
    bool daylit = false;
    sky::Enu sun{0, 0, 1};
    int sun_index = -1;
    double dhi_lux = 0, dni_lux = 0, integral = 0;
    sky::PerezCoefficients k;
  };
  std::vector<Hour> hours(epw.records.size());
  std::vector<sky::Enu> sun_directions;
  progress.begin("sun and sky of every hour", double(hours.size()));
  for (size_t h = 0; h < hours.size(); ++h) {
    const EpwRecord& r = epw.records[h];
    const SunTime t = sunPositionTime(r);
    sky::SpaInput in;
    in.year = t.year;
    in.month = t.month;
    in.day = t.day;
    in.hour = t.hour;
    in.minute = t.minute;
    in.timezone = epw.location.time_zone;
    in.latitude = epw.location.latitude;
    in.longitude = epw.location.longitude;
    in.elevation = epw.location.elevation;
    in.delta_t = sky::estimateDeltaT(t.year, t.month);
    const sky::SpaResult spa = sky::computeSpa(in);
    const double altitude = spa.e * sky::kDeg;
    const double dhi = r.diffuse_horizontal.value_or(0), dni = r.direct_normal.value_or(0);
    if (altitude <= 0) continue;
    if (!(dhi > 0)) {
      if (dni > 0) ++result.skipped_hours;
      continue;
    }
    Hour& hour = hours[h];
    hour.daylit = true;
    hour.sun = sky::enuFromAltAz(altitude, spa.azimuth * sky::kDeg);
    const sky::PerezParameters p = sky::perezFromIrradiance(
        dni, dhi, std::max(0.0, sky::kPi / 2 - altitude),
        sky::dayOfYear(t.year, t.month, t.day), r.dew_point.value_or(11.0));
    hour.dhi_lux = p.diffuse_illuminance;
    hour.dni_lux = p.direct_illuminance;
    hour.integral = p.integral;
    hour.k = p.coefficients;
    if (hour.dni_lux > 0) {
      hour.sun_index = int(sun_directions.size());
      sun_directions.push_back(hour.sun);
    }
    ++result.daylit_hours;
    progress.update(double(h + 1));
  }
  progress.end(std::to_string(result.daylit_hours) + " daylit hours");
  if (result.skipped_hours > 0) {
    result.warnings.push_back(std::to_string(result.skipped_hours) +
                              " hour(s) with the sun up, direct but no diffuse irradiance: "
                              "treated as dark (the Perez sky needs diffuse light)");
  }

  // LM-83's combination search has a bit per operable group: refused before anything slow.
  const size_t operable = operableGroups(result.scene).size();
  if (operable > kMaxShadeGroups) {
    throw InputError(request.solve.scene_path, "",
                     std::to_string(operable) + " operable shade groups: LM-83's rule is evaluated for at most " +
                         std::to_string(kMaxShadeGroups));
  }

  // ---- coefficients: one set per shade state ----
  Stopwatch coefficient_clock;
  CoefficientRequest creq;
  creq.solve = request.solve;
  creq.sky_subdivision = request.sky_subdivision;
  creq.sun_directions = sun_directions;
  result.views = viewsOf(result.scene, request.extra_views, 960);
  creq.views = result.views;
  creq.view_size = request.glare.fisheye_size;
  result.sets = computeCoefficientSets(result.scene, result.sensors, creq, progress);
  for (const auto& set : result.sets) {
    result.set_labels.push_back(setLabel(result.scene, set));
    double seconds = 0;
    for (const auto& t : set.coefficients.timings) seconds += t.seconds;
    result.set_seconds.push_back(seconds);
    for (const auto& w : set.coefficients.warnings) {
      if (std::find(result.warnings.begin(), result.warnings.end(), w) == result.warnings.end()) result.warnings.push_back(w);
    }
  }
  result.coefficients = result.sets[0].coefficients;
  result.coefficient_seconds = coefficient_clock.seconds();
  auto& status = result.coefficients.status;
  for (size_t i = 0; i < result.sensors.size(); ++i) {
    status.push_back(classifySensor(result.sensors[i], result.coefficients.surroundings[i], result.model));
  }
  for (const auto& w : flaggedSensorWarnings(result.scene, result.sensors, result.coefficients.surroundings, status)) {
    if (request.solve.strict) throw InputError(request.solve.scene_path, "", w + " (an error with --strict)");
    result.warnings.push_back(w);
  }
  // Flagged sensors (in a cabinet, outside the rooms) are not part of the grid the spatial
  // metrics describe: left out of the denominators, as they are out of every other statistic.
  const std::vector<bool> counted =
      countedSensors(sensorStatus(result.coefficients, result.sensors.size()));

  // ---- the hours through the coefficients ----
  Stopwatch hourly_clock;
  const auto stamps = hourStamps(epw, request.schedule);
  result.dst_year = request.dst_year.value_or(epw.records.empty() ? 2023 : epw.records.front().year);
  const auto clock_stamps = clockTimeStamps(epw, OccupancySchedule{8, 18}, request.dst, result.dst_year);
  DaylightAccumulator daylight(result.sensors.size(), request.daylight);
  SunExposureAccumulator exposure(result.sensors.size(), request.sun_exposure);
  Lm83Accumulator lm83(result.sensors.size(), operable, request.lm83);
  std::vector<double> global_lux(hours.size(), 0.0), diffuse_lux(hours.size(), 0.0);
  for (size_t h = 0; h < hours.size(); ++h) {
    if (!hours[h].daylit) continue;
    diffuse_lux[h] = hours[h].dhi_lux;
    global_lux[h] = hours[h].dhi_lux + hours[h].dni_lux * std::sin(sky::altitudeOf(hours[h].sun));
  }
  En17037Year en17037(referencePlanes(result), counted, openingsOf(result.scene), global_lux, diffuse_lux);
  if (request.hourly) result.hourly.assign(result.sensors.size() * hours.size(), 0.0f);
  GlareYear glare(result.scene, result.sets, request.glare, hours.size());
  // Glare is the costly part of an hour and each hour's is independent: hours are gathered and
  // evaluated in batches on as many threads as the coefficients were drawn on.
  constexpr size_t kGlareBatch = 256;
  std::deque<sky::PerezSky> glare_skies;
  std::deque<std::vector<double>> glare_patches;
  std::vector<GlareYear::OccupiedHour> glare_batch;
  const int glare_threads = request.solve.threads > 0 ? request.solve.threads : defaultWorkerCount();
  auto evaluateGlareBatch = [&] {
    glare.addHours(glare_batch, glare_threads);
    glare_batch.clear();
    glare_skies.clear();
    glare_patches.clear();
  };
  std::vector<std::vector<float>> totals(result.sets.size()), directs(result.sets.size());
  progress.begin("hourly illuminance", double(hours.size()));
  for (size_t h = 0; h < hours.size(); ++h) {
    const Hour& hour = hours[h];
    if (!hour.daylit) {
      daylight.addDarkHour(stamps[h]);
      exposure.addDarkHour(stamps[h]);
      lm83.addDarkHour(clock_stamps[h]);
      glare.addDarkHour(h, stamps[h].occupied);
      // A year with fewer than 4380 daylit hours: its dark "daylight hours" reach no target.
      if (en17037.isDaylightHour(h)) en17037.addHour(h, std::vector<float>(result.sensors.size(), 0.0f));
      continue;
    }
    const double altitude = sky::altitudeOf(hour.sun);
    const sky::PerezSky model(hour.k, altitude, sky::azimuthOf(hour.sun));
    const auto patches = patchLuminances(model, hour.integral, hour.dhi_lux, result.coefficients.patches);
    for (size_t i = 0; i < result.sets.size(); ++i) {
      evaluateHour(result.sets[i].coefficients, patches, request.ground_reflectance * global_lux[h] / kPiValue,
                   hour.dni_lux, hour.sun, hour.sun_index, totals[i], directs[i]);
    }
    const HourLight light = combineSets(result.scene, result.sets, totals, directs, counted, request.lm83.shading);
    daylight.addHour(stamps[h], light.all_open);
    exposure.addHour(stamps[h], light.direct_all_open);
    lm83.addHour(clock_stamps[h], light.choice, light.chosen, light.direct_all_open);
    en17037.addHour(h, light.all_open);
    if (!glare.empty() && stamps[h].occupied) {
      Stopwatch glare_clock;
      // Kept until the batch is evaluated: the hour's outside points into them.
      glare_skies.emplace_back(hour.k, altitude, sky::azimuthOf(hour.sun));
      glare_patches.push_back(patches);
      HourOutside outside;
      outside.patch_luminance = &glare_patches.back();
      outside.ground_luminance = request.ground_reflectance * global_lux[h] / kPiValue;
      outside.direct_normal = hour.dni_lux;
      outside.sun_index = hour.sun_index;
      outside.sun = hour.sun;
      if (hour.sun_index >= 0 && hour.dni_lux > 0) {
        outside.sun_bins = sunBinWeights(result.coefficients.sun_bins, hour.sun);
      }
      outside.sky = &glare_skies.back();
      outside.sky_scale = hour.integral > 0 ? hour.dhi_lux / hour.integral : 0.0;
      glare_batch.push_back({h, light.choice.closed, std::move(outside)});
      if (glare_batch.size() == kGlareBatch) evaluateGlareBatch();
      result.glare_seconds += glare_clock.seconds();
    }
    if (request.hourly) {
      for (size_t s = 0; s < light.all_open.size(); ++s) result.hourly[s * hours.size() + h] = light.all_open[s];
    }
    if (h % 64 == 0) progress.update(double(h + 1));
  }
  {
    Stopwatch glare_clock;
    evaluateGlareBatch();
    result.glare_seconds += glare_clock.seconds();
  }
  progress.end();
  result.hourly_seconds = hourly_clock.seconds();
  result.glare = glare.result();
  result.daylight = daylight.points();
  for (size_t s = 0; s < result.sensors.size(); ++s) result.ase_hours.push_back(exposure.hoursAbove(s));
  result.ase_fails = exposure.failing();
  result.sda = spatialDaylightAutonomy(daylight, {}, counted);
  result.ase = annualSunlightExposure(exposure, {}, counted);
  result.occupied_hours = daylight.occupiedHours();
  result.occupied_dark_hours = daylight.darkOccupiedHours();
  result.lm83 = lm83.result({}, counted);
  if (request.dst == DstRule::None) {
    result.lm83.departures.push_back("local standard time all year (no --dst rule): where the site observes "
                                     "daylight saving, the analysis period's summer hours are an hour off");
  }
  result.daylight_factor = overcastDaylightFactors(result, request.ground_reflectance, counted);
  result.en17037 = en17037.result(result.daylight_factor);
  result.sunlight = sunlightExposure(
      result.scene, epw.location, request.solve.north, result.dst_year, request.sunlight_month, request.sunlight_day,
      request.sunlight_min_altitude.value_or(en17037::minimumSunAltitudeDeg(epw.location.latitude)));
  result.total_seconds = total_clock.seconds();
  return result;
}

}  // namespace dayflux::annual
