#pragma once
// The solve, stage by stage (docs/method.md): scene, sky, exterior direct, exterior
// interreflection, window transfer, interior interreflection, sensors. The command line and the
// viewer both run it; what it returns is everything the result files are written from.
#include <optional>
#include <string>
#include <vector>

#include "core/progress.h"
#include "daylight/glazing.h"
#include "gl/context.h"
#include "radiosity/sensors.h"
#include "radiosity/solver.h"
#include "scene/grid.h"
#include "scene/mesh.h"
#include "scene/model_check.h"
#include "scene/scene.h"
#include "sky/daylight_conditions.h"

namespace dayflux {

// Which of a run's sensors are one of the model's own sensor grids.
struct SensorGridRange {
  std::string identifier;
  size_t first = 0, count = 0;
};
// The identifier of the grid that sensor `i` belongs to ("" for none).
std::string gridOfSensor(const std::vector<SensorGridRange>& grids, size_t i);

struct SolveRequest {
  std::string scene_path;
  sky::DaylightSpec daylight;
  double north = 0;  // --north, degrees
  MeshOptions mesh;
  SolverOptions solver;             // hemicube, tolerance, hybrid
  int sensor_hemicube = 256;        // the virtual photometers' resolution
  // Sensors credit elements in full view with their exact form factors; off, they read the
  // hemicube's cells and the hybrid step's rays alone (--no-exact-view, for validation).
  bool sensor_exact = true;
  int window_hemicube = 0;          // 0: the solver's
  double projection_cells = 10;     // projection cells per element edge
  FresnelModel fresnel = FresnelModel::Exact;
  gl::Backend backend = gl::Backend::Auto;
  // Where the pictures drawn after the solve look from (--view; the model's own cameras are
  // known to it): the exterior they see is meshed at the exterior size (buildMesh).
  std::vector<Viewpoint> viewpoints;
  // Item buffers drawn on this many threads, each with its own context (--threads; 0: the
  // machine's cores, at most 8). Results do not depend on it.
  int threads = 0;
  std::string sensors_file;         // --sensors
  std::optional<GridSpec> grid;     // --grid
  // The model as given: its length unit (metres per unit, --units) and which axis is up
  // (--up; glTF's own is +Y); the sensor file's up axis (--sensors-up; Honeybee and Radiance
  // write +Z up). Applied on loading, before anything else.
  // Unset: what the model's format says (glTF, OBJ: metres, +Y up; Honeybee: its `units`, +Z
  // up; Radiance: metres, +Z up).
  std::optional<double> units_to_metres;
  std::optional<char> up_axis;
  char sensors_up_axis = 0;  // 0: as the model's (--up)
  // --materials: rules that set materials and roles by name (scene/material_rules.h).
  std::string materials_file;
  // Every warning of the model check is an error (--strict).
  bool strict = false;
  // --shade GROUP=open|closed (GROUP "*": every operable group): the state of the model's shade
  // groups in this solve. Operable groups not named are open; fixed ones are always closed.
  std::vector<std::pair<std::string, bool>> shade_states;
};

// Per shade group of `scene`: whether its shade is closed in this solve. Throws InputError
// ("option --shade") for a group the model does not have, or a fixed one asked open.
std::vector<bool> closedShadeGroups(const Scene& scene, const SolveRequest& request);

// The viewpoints a run's mesh is made for: its sensors, the model's cameras and `extra`.
std::vector<Viewpoint> viewpointsOf(const Scene& scene, const std::vector<Sensor>& sensors,
                                    const std::vector<Viewpoint>& extra);

struct StageTime {
  std::string name;
  double seconds = 0;
};

struct SolveResult {
  Scene scene;
  Mesh mesh;
  sky::DaylightConditions daylight;
  gl::ContextInfo gl;
  std::shared_ptr<gl::Context> context;  // kept for the pictures drawn after the solve
  std::vector<glm::dvec3> exitance;    // per element, lm/m2 leaving the front
  std::vector<glm::dvec3> irradiance;  // per element, lm/m2 arriving
  std::vector<Sensor> sensors;         // --sensors points first, then the grid
  std::vector<SensorReading> readings;
  size_t pts_count = 0;                // how many of `sensors` came from --sensors
  // Where neither --sensors nor --grid is given, the model's own sensor grids are `sensors`, grid
  // after grid in the model's order: which rows belong to which grid.
  std::vector<SensorGridRange> model_grids;
  std::optional<Grid> grid;
  std::vector<bool> closed_shades;     // per Scene::shade_groups
  ModelReport model;                   // the model check: what the model is, what was fixed
  SolverStats exterior, interior;
  // The interior's ambient term (lm/m2 added to every interior element's irradiance), which puts
  // back the flux left unshot. The exterior's residual, mostly bound for the sky, is reported
  // and not put back.
  glm::dvec3 interior_ambient{0};
  size_t projections = 0;              // parallel projections drawn
  size_t window_elements = 0;          // transition elements that transferred flux
  double transmitted_flux = 0;         // photopic lm through the transition surfaces
  double sun_flux = 0;                 // of it, direct sun
  std::vector<StageTime> timings;
  double total_seconds = 0;
  std::vector<std::string> warnings;
};

// `dayflux check`: the model check and the sensors' classification, without solving.
struct CheckResult {
  ModelReport model;
  std::vector<Sensor> sensors;
  std::vector<SensorStatus> status;  // per sensor
  // The report for a terminal: what the model is, every problem, the sensors' counts.
  std::vector<std::string> lines;
  // Exit status for the command: 2 with --strict where anything was found, else 0 (what cannot
  // be right was refused, exit 2, before there was a report).
  int exitStatus(bool strict) const;
};
CheckResult runCheck(const SolveRequest& request, Progress& progress);

// Throws InputError for bad input (before any heavy work where it can be known early) and
// InternalError when the work cannot be done.
SolveResult runSolve(const SolveRequest& request, Progress& progress);

// The same for a scene already in memory (request.scene_path is then only a name for messages);
// `sensors` are solved in addition to request.sensors_file and the grid, before them.
SolveResult solveScene(Scene scene, const SolveRequest& request, Progress& progress,
                       std::vector<Sensor> sensors = {});

}  // namespace dayflux
