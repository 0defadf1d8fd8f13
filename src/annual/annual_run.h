#pragma once
// `dayflux annual`: a year of weather (EPW) through the daylight coefficients. For each daylit
// hour the Perez all-weather sky is built from the record's direct normal and diffuse
// horizontal irradiance (the sun at the middle of the hour, local standard time), its patches'
// mean luminance, the virtual ground's and the sun's direct normal illuminance weight the
// coefficients, and the hour's illuminance feeds the LM-83 metrics.
#include <optional>
#include <string>
#include <vector>

#include "annual/annual_glare.h"
#include "annual/clock_time.h"
#include "annual/coefficients.h"
#include "annual/epw.h"
#include "annual/metrics.h"
#include "annual/shade_sets.h"
#include "annual/standards_year.h"
#include "annual/sunlight_exposure.h"

namespace dayflux::annual {

struct AnnualRequest {
  SolveRequest solve;        // scene, sensors (--sensors / --grid), mesh and solver settings
  std::string epw_path;
  OccupancySchedule schedule;
  DaylightOptions daylight;
  SunExposureOptions sun_exposure;
  int sky_subdivision = 1;   // 1: Tregenza 145 patches; 2: Reinhart MF:2 (577)
  double ground_reflectance = 0.2;
  bool hourly = false;       // also return the hourly table
  // LM-83's analysis period is read off the clock: the daylight-saving rule (--dst) and the year
  // whose weekdays place its changes (--dst-year; unset: the first record's).
  DstRule dst = DstRule::None;
  std::optional<int> dst_year;
  Lm83Options lm83;
  // EN 17037's exposure to sunlight: the day (1 February .. 21 March; --sunlight-date) and the
  // minimum sun altitude (--sunlight-altitude; unset: the stand-in for the site's latitude).
  int sunlight_month = 3, sunlight_day = 21;
  std::optional<double> sunlight_min_altitude;
  // Glare: the model's cameras (glTF, Honeybee views) and these (--view), each occupied hour.
  std::vector<ViewCamera> extra_views;
  AnnualGlareOptions glare;
};

struct AnnualResult {
  Scene scene;
  ModelReport model;  // the model check
  Epw epw;
  std::vector<Sensor> sensors;
  size_t pts_count = 0;
  std::vector<SensorGridRange> model_grids;  // as SolveResult::model_grids
  std::optional<Grid> grid;
  Coefficients coefficients;             // the first set's: sensors' status and counts
  // One set per shade state (shade_sets.h); the whole room in one set without shades.
  std::vector<CoefficientSet> sets;
  std::vector<std::string> set_labels;
  std::vector<double> set_seconds;
  // The metrics below (DA, UDI, sDA, ASE, --occupancy, --ase-rule) are taken with every
  // operable shade open; LM-83's with its rule.
  std::vector<PointDaylight> daylight;   // per sensor
  std::vector<uint32_t> ase_hours;       // per sensor, direct-sun hours above the threshold
  std::vector<bool> ase_fails;
  double sda = 0, ase = 0;               // %
  int64_t occupied_hours = 0, daylit_hours = 0, occupied_dark_hours = 0;
  size_t skipped_hours = 0;              // daylit by the sun but without usable irradiance
  double coefficient_seconds = 0, hourly_seconds = 0, total_seconds = 0;
  double glare_seconds = 0;              // of hourly_seconds: the views' fisheyes and DGP
  Lm83Result lm83;
  int dst_year = 0;                      // the reference year used
  En17037Result en17037;
  SunlightExposure sunlight;
  std::vector<double> daylight_factor;   // per sensor, %, CIE overcast sky, shades open
  std::vector<float> hourly;             // sensors x records when requested (shades open)
  std::vector<ViewCamera> views;         // the views glare was judged for
  std::vector<ViewGlareYear> glare;      // per view
  std::vector<std::string> warnings;
};

AnnualResult runAnnual(const AnnualRequest& request, Progress& progress);

// The hourly illuminance at every sensor from the coefficients, for one hour's sky: the patch
// mean luminances (cd/m2), the ground's luminance, the sun's direct normal illuminance and its
// direction index into the coefficients' sun directions (-1: no sun). Writes total and
// direct-only lux per sensor.
void evaluateHour(const Coefficients& c, const std::vector<double>& patch_luminance,
                  double ground_luminance, double direct_normal, const sky::Enu& sun,
                  int sun_index, std::vector<float>& total, std::vector<float>& direct_only);

// Mean luminance of each patch (cd/m2) of a sky scaled so that its horizontal illuminance is
// diffuse_horizontal, given the model's exact hemispherical integral.
std::vector<double> patchLuminances(const sky::SkyModel& model, double integral,
                                    double diffuse_horizontal,
                                    const std::vector<sky::SkyPatch>& patches, int samples = 4);

}  // namespace dayflux::annual
