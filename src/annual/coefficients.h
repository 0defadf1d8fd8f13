#pragma once
// Daylight coefficients: every stage of the solve (exterior direct, exterior interreflection,
// window transfer, interior interreflection, sensors) is linear in the luminance of the sky's
// patches, of the virtual ground and in the sun's direct normal illuminance, so each sensor's
// response to each of them can be computed once and any hour's illuminance is a weighted sum.
//
// How: the outside is carried as columns (sky patches, the ground, the sun at a set of bin
// directions); the exterior's patches become further sources once solved. The transfer through
// each window element is done once for all sources at the same time (each outward cell sees one
// source), and the interreflections are solved patch by patch for all columns together. The
// direct beam of the sun on a sensor is not binned: it is looked up for every hour's exact sun
// direction in the sensor's own hemicube.
#include <memory>
#include <string>
#include <vector>

#include "annual/view_coefficients.h"
#include "core/progress.h"
#include "daylight/pipeline.h"
#include "daylight/transition_optics.h"
#include "sky/tregenza.h"

namespace dayflux::annual {

// The solved exterior of a scene (its patches' exitance per outside column), which does not
// depend on what the windows let in: computed by the first set of coefficients and reused by
// the others of the same scene and request (shade_sets.h).
struct ExteriorSolution {
  std::vector<int> local;       // per mesh patch: its index among the exterior's patches, or -1
  size_t patches = 0;
  std::vector<float> exitance;  // exterior patches x outside columns, lm/m2
  size_t hemicubes = 0, projections = 0;
  bool solved = false;
};

struct CoefficientRequest {
  SolveRequest solve;                   // mesh, hemicubes, GL back-end, glazing model, --north
  int sky_subdivision = 1;              // Reinhart MF (1: Tregenza's 145 patches)
  int sun_subdivision = 3;              // the sun's bins: centres of Reinhart MF:n patches
  std::vector<sky::Enu> sun_directions;  // the sun of every daylit hour (east-north-up)
  // Which transitions let light in for this set of coefficients, per scene surface (empty: all
  // Clear): the light of a room whose windows are split into shade groups is the sum of one set
  // per group state (annual/shading.h). Blocked windows still take the room's light away.
  std::vector<TransitionState> surface_states;
  // Whether outdoor sensors' own view of the sky, the ground and the sun is in this set: in
  // exactly one of the sets that are summed.
  bool outdoor_view = true;
  // Where given, the exterior is taken from here once solved, and solved into it otherwise.
  std::shared_ptr<ExteriorSolution> exterior;
  // Views whose fisheye is wanted hour by hour (glare), and its size in pixels.
  std::vector<ViewCamera> views;
  int view_size = 128;
};

struct Coefficients {
  std::vector<sky::SkyPatch> patches;  // the sky's discretisation
  size_t sensors = 0;
  // Lux at each sensor per cd/m2 of each patch's luminance: sensors x patches, row-major.
  std::vector<float> sky;
  // Lux per cd/m2 of the virtual ground (the lower hemisphere, uniform).
  std::vector<float> ground;
  // The sun at bin directions (east-north-up): lux per lux of direct normal illuminance, from
  // everything but the beam falling on the sensor itself (reflections, the beam through the
  // windows onto the room's surfaces): sensors x bins.
  std::vector<sky::Enu> sun_bins;
  std::vector<float> sun;
  // The beam on the sensor, per lux of direct normal illuminance, for each of
  // CoefficientRequest::sun_directions (cos x glazing transmittance x visibility): sensors x
  // directions.
  std::vector<float> direct;
  // Per sensor: what its reading is worth (radiosity/sensors.h). A flagged sensor is left out of
  // every annual metric and shown as no data.
  std::vector<SensorStatus> status;
  std::vector<SensorSurroundings> surroundings;  // per sensor, what its hemicube showed
  std::vector<ViewCoefficients> views;           // per CoefficientRequest::views
  std::vector<StageTime> timings;
  size_t elements = 0, window_elements = 0, hemicubes = 0, projections = 0;
  gl::ContextInfo gl;
  std::vector<std::string> warnings;  // for stderr and summary.json (fewer GL workers than asked)
};

Coefficients computeCoefficients(const Scene& scene, const std::vector<Sensor>& sensors,
                                 const CoefficientRequest& request, Progress& progress);

// Weights of the sun bins for a sun direction: over the six nearest bins, the weights that
// reproduce linear variation across the sky exactly (falling back to inverse-angle weights of
// the three nearest where the bins are too few or in a line); they sum to 1.
std::vector<std::pair<size_t, double>> sunBinWeights(const std::vector<sky::Enu>& bins,
                                                     const sky::Enu& sun);

}  // namespace dayflux::annual
