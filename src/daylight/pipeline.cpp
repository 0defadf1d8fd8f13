#include "daylight/pipeline.h"

#include <algorithm>
#include <memory>

#include "core/error.h"
#include "daylight/daylight_view.h"
#include "daylight/exterior_direct.h"
#include "daylight/model_input.h"
#include "daylight/outside_luminance.h"
#include "daylight/sun_beam.h"
#include "daylight/transition_optics.h"
#include "daylight/window_transfer.h"
#include "io/pts.h"
#include "radiosity/item_scene.h"
#include "radiosity/item_workers.h"
#include "scene/gltf_loader.h"
#include "scene/orientation.h"
#include "scene/transition_check.h"

namespace dayflux {

namespace {

bool hasRole(const Scene& scene, Role r) { return scene.triangleCount(r) > 0; }

bool hasEmission(const Scene& scene, Role r) {
  for (const auto& s : scene.surfaces) {
    if (s.role == r && !isTransition(r) && photopic(scene.materials[size_t(s.material)].luminance) > 0) {
      return true;
    }
  }
  return false;
}

// Each surface's state in this solve: closed shades Shaded, everything else Clear (empty when no
// shade is closed, the common case).
std::vector<TransitionState> solveStates(const Scene& scene, const std::vector<bool>& closed) {
  if (std::find(closed.begin(), closed.end(), true) == closed.end()) return {};
  return surfaceStates(scene, [&](int g) {
    return g >= 0 && closed[size_t(g)] ? closedState(scene.shade_groups[size_t(g)]) : TransitionState::Clear;
  });
}

// A closed shade is a room surface of the shade's reflectance; windows without one reflect
// nothing back (what reaches them leaves the room).
void giveShadesTheirReflectance(Mesh& mesh, const Scene& scene, const std::vector<TransitionState>& states) {
  for (Element& e : mesh.elements) {
    if (!isTransition(e.role)) continue;
    const bool shaded = states[e.surface] == TransitionState::Shaded;
    e.reflectance = glm::dvec3(shaded ? scene.shade_groups[size_t(scene.surfaces[e.surface].shade_group)].reflectance : 0.0);
    e.exitance_emitted = glm::dvec3(0);
  }
}

// Every sensor's reading, each worker with its own meter and its own copies of the optics'
// and the sky's caches.
void measureSensors(ItemWorkers& workers, const SolveRequest& request, const TransitionOptics& optics,
                    const OutsideLuminance& outside, bool light_outside, const SunBeam* sun, SolveResult& result,
                    Progress& progress) {
  struct Worker {
    TransitionOptics optics;
    OutsideLuminance outside;
    SensorMeter meter;
    DaylightView view;
    Worker(ItemScene& items, const TransitionOptics& o, const OutsideLuminance& l, const SolveRequest& request,
           const std::vector<glm::dvec3>& exitance, const SunBeam* sun)
        : optics(o),
          outside(l),
          meter(items, request.sensor_hemicube, request.solver.hybrid, request.sensor_exact),
          view(items, outside, optics, exitance, sun) {}
  };
  std::vector<std::unique_ptr<Worker>> per_worker;
  for (int k = 0; k < workers.size(); ++k) {
    per_worker.push_back(std::make_unique<Worker>(workers.items(k), optics, outside, request, result.exitance, sun));
  }
  progress.begin("sensors", double(result.sensors.size()));
  result.readings.assign(result.sensors.size(), SensorReading{});
  workers.forEach(
      result.sensors.size(),
      [&](int k, size_t i) {
        Worker& w = *per_worker[size_t(k)];
        SensorReading reading = w.meter.measure(result.sensors[i], result.exitance, light_outside ? &w.view : nullptr);
        reading.status = classifySensor(result.sensors[i], reading.where, result.model);
        result.readings[i] = reading;
      },
      [&](size_t done) { progress.update(double(done)); });
  progress.end(std::to_string(result.sensors.size()) + " points");
}

}  // namespace

std::vector<Viewpoint> viewpointsOf(const Scene& scene, const std::vector<Sensor>& sensors,
                                    const std::vector<Viewpoint>& extra) {
  std::vector<Viewpoint> v = extra;
  for (const Sensor& s : sensors) v.push_back({s.position, s.direction});
  for (const Camera& c : scene.cameras) v.push_back({c.position, c.direction});
  return v;
}

std::vector<bool> closedShadeGroups(const Scene& scene, const SolveRequest& request) {
  std::vector<bool> closed(scene.shade_groups.size(), false);
  for (size_t g = 0; g < closed.size(); ++g) closed[g] = !scene.shade_groups[g].operable;
  for (const auto& [name, state] : request.shade_states) {
    bool found = false;
    for (size_t g = 0; g < closed.size(); ++g) {
      const ShadeGroup& group = scene.shade_groups[g];
      if (name != "*" && name != group.identifier) continue;
      found = true;
      if (!group.operable && !state) {
        if (name == "*") continue;
        throw InputError("option --shade", "", "group '" + name + "' is a fixed shade: it cannot be opened");
      }
      closed[g] = state;
    }
    if (!found) {
      std::string known;
      for (const auto& g : scene.shade_groups) known += (known.empty() ? "" : ", ") + g.identifier;
      throw InputError("option --shade", "", "the model has no shade group '" + name + "'" +
                                                 (known.empty() ? " (it has none)" : " (it has: " + known + ")"));
    }
  }
  return closed;
}

SolveResult runSolve(const SolveRequest& request, Progress& progress) {
  // Everything the user typed is checked before anything slow happens.
  sky::makeDaylight(request.daylight);
  if (!request.sensors_file.empty()) readPts(request.sensors_file);
  progress.begin("loading " + request.scene_path);
  Stopwatch clock;
  Scene scene = loadModelForRun(request);
  progress.end(std::to_string(scene.triangleCount()) + " triangles");
  SolveResult result = solveScene(std::move(scene), request, progress);
  result.timings.insert(result.timings.begin(), {"load", clock.seconds() - result.total_seconds});
  result.total_seconds = clock.seconds();
  return result;
}

SolveResult solveScene(Scene scene_in, const SolveRequest& request, Progress& progress,
                       std::vector<Sensor> sensors) {
  Stopwatch total;
  SolveResult result;
  Stopwatch clock;
  auto record = [&](const std::string& name) {
    result.timings.push_back({name, clock.seconds()});
    clock.restart();
  };
  result.daylight = sky::makeDaylight(request.daylight);
  record("sky");
  result.scene = std::move(scene_in);
  result.model = checkForRun(result.scene, request, result.warnings);
  result.sensors = std::move(sensors);
  const auto pts = readSensorsFor(request, result.scene, result.model);
  result.sensors.insert(result.sensors.end(), pts.begin(), pts.end());
  result.pts_count = result.sensors.size();
  result.model_grids = appendModelGrids(request, result.scene, result.sensors);
  const Scene& scene = result.scene;
  const bool daylit = result.daylight.sky != nullptr;
  const bool transitions = hasRole(scene, Role::Window) || hasRole(scene, Role::Opening);
  if (daylit && !transitions) {
    throw InputError(scene.file, "",
                     "a daylight sky needs a window or opening (a transition surface) and the "
                     "scene has none; use --sky none for luminous surfaces only");
  }
  if (daylit && !hasRole(scene, Role::Interior)) {
    throw InputError(scene.file, "",
                     "a daylight sky needs interior surfaces and the scene has none");
  }
  if (!daylit && !hasEmission(scene, Role::Interior) && !hasEmission(scene, Role::Exterior)) {
    result.warnings.push_back("--sky none and no luminous surface: everything is dark");
  }
  if (request.grid) {
    result.grid = makeGrid(scene, *request.grid);
    result.sensors.insert(result.sensors.end(), result.grid->sensors.begin(),
                          result.grid->sensors.end());
  }
  record("checks");

  result.closed_shades = closedShadeGroups(scene, request);
  // Switched glazing closed: its windows are the closed glass for everything that follows.
  switchGlazing(result.scene, [&](int g) { return result.closed_shades[size_t(g)]; });
  const std::vector<TransitionState> states = solveStates(scene, result.closed_shades);
  progress.begin("meshing");
  result.mesh = buildMesh(scene, request.mesh, viewpointsOf(scene, result.sensors, request.viewpoints));
  if (!states.empty()) giveShadesTheirReflectance(result.mesh, scene, states);
  const Mesh& mesh = result.mesh;
  progress.end(std::to_string(mesh.elements.size()) + " elements, " +
               std::to_string(mesh.patches.size()) + " patches");
  record("mesh");

  std::shared_ptr<gl::Context> context = gl::createOffscreenContext(request.backend);
  result.gl = context->info();
  result.context = context;
  ItemScene items(*context, scene, mesh);
  ItemWorkers workers(items, *context, scene, request.threads > 0 ? request.threads : defaultWorkerCount());
  if (!workers.startWarning().empty()) result.warnings.push_back(workers.startWarning());
  record("gl");

  const Orientation orientation(request.north);
  const RoleMask transition_roles = roleBit(Role::Window) | roleBit(Role::Opening);

  // Exterior: direct sun, sky and ground, then interreflection among exterior elements.
  RadiositySolver exterior(items, roleBit(Role::Exterior),
                           DrawSet{roleBit(Role::Exterior), roleBit(Role::Interior) | transition_roles},
                           request.solver, &progress);
  exterior.addEmission();
  ProjectionOptions projection;
  projection.cells_per_element = request.projection_cells;
  result.projections += shineOnExterior(workers, result.daylight, orientation, exterior, projection,
                                        &progress);
  record("exterior direct");
  if (mesh.count(Role::Exterior) > 0) {
    exterior.prepareRows(workers);
    result.exterior = exterior.solve();
  }
  record("exterior interreflection");
  std::vector<glm::dvec3> exitance(mesh.elements.size(), glm::dvec3(0));
  std::vector<glm::dvec3> irradiance(mesh.elements.size(), glm::dvec3(0));
  for (uint32_t j = 0; j < mesh.elements.size(); ++j) {
    if (exterior.receives(j)) {
      exitance[j] = exterior.exitance(j);
      irradiance[j] = exterior.irradiance(j);
    }
  }

  // Interior: light from luminous surfaces, through the transition surfaces, interreflected.
  // Closed shades are receivers of the room's light too.
  RadiositySolver interior(items, states.empty() ? roleBit(Role::Interior) : roleBit(Role::Interior) | transition_roles,
                           DrawSet{roleBit(Role::Interior) | transition_roles, roleBit(Role::Exterior)},
                           request.solver, &progress);
  interior.addEmission();
  TransitionOptics optics(scene, request.fresnel, states);
  const SunOnShades sun_on_shades{glm::normalize(orientation.toScene(result.daylight.sun.direction())),
                                  result.daylight.sun.up ? result.daylight.sun.direct_normal : 0.0};
  OutsideLuminance outside(result.daylight, orientation);
  const bool light_outside = daylit || result.exterior.injected > 0;
  if (transitions && light_outside) {
    const auto stats = transferThroughWindows(
        workers, outside, optics, exitance, interior,
        request.window_hemicube > 0 ? request.window_hemicube : request.solver.hemicube, &progress,
        &sun_on_shades);
    result.window_elements = stats.elements;
    result.transmitted_flux = stats.transmitted;
  }
  record("window transfer");
  std::unique_ptr<SunBeam> sun;
  if (transitions && result.daylight.sun.up) {
    progress.begin("direct sun through the transition surfaces");
    std::vector<glm::dvec3> points;
    for (const auto& s : result.sensors) points.push_back(s.position);
    sun = std::make_unique<SunBeam>(items, optics,
                                    orientation.toScene(result.daylight.sun.direction()),
                                    result.daylight.sun.direct_normal, points, projection,
                                    roleBit(Role::Interior));
    result.sun_flux = sun->deliver(interior);
    result.transmitted_flux += result.sun_flux;
    result.projections += sun->projections();
    progress.end();
  }
  record("sun");
  interior.prepareRows(workers);
  result.interior = interior.solve();
  // What is left unshot is put back as an ambient term rather than lost (the solve stops with
  // up to --tolerance of the flux unshot, which would read about that much low).
  result.interior_ambient = interior.ambientIrradiance(transition_roles);
  record("interior interreflection");
  for (uint32_t j = 0; j < mesh.elements.size(); ++j) {
    if (interior.receives(j)) {
      exitance[j] = interior.exitance(j) + mesh.elements[j].reflectance * result.interior_ambient;
      irradiance[j] = interior.irradiance(j) + result.interior_ambient;
    }
  }
  result.exitance = exitance;
  result.irradiance = irradiance;

  if (!result.sensors.empty()) {
    measureSensors(workers, request, optics, outside, light_outside, sun.get(), result, progress);
    std::vector<SensorStatus> status;
    std::vector<SensorSurroundings> where;
    for (const SensorReading& r : result.readings) {
      status.push_back(r.status);
      where.push_back(r.where);
    }
    const auto flagged = flaggedSensorWarnings(result.scene, result.sensors, where, status);
    for (const auto& w : flagged) {
      if (request.strict) throw InputError(result.scene.file, "", w + " (an error with --strict)");
      result.warnings.push_back(w);
    }
  }
  record("sensors");
  result.total_seconds = total.seconds();
  return result;
}

int CheckResult::exitStatus(bool strict) const {
  if (!strict) return 0;
  const bool flagged = std::any_of(status.begin(), status.end(),
                                   [](SensorStatus s) { return s != SensorStatus::Ok; });
  return !model.problems.empty() || flagged ? 2 : 0;
}

CheckResult runCheck(const SolveRequest& request, Progress& progress) {
  // The sky is part of the run being checked: a sunny sky at night is refused here as by solve.
  sky::makeDaylight(request.daylight);
  CheckResult out;
  progress.begin("loading " + request.scene_path);
  Scene scene = loadModelForRun(request);
  progress.end(std::to_string(scene.triangleCount()) + " triangles");
  // Every problem is listed here rather than stopping at the first, as --strict would.
  out.model = checkModel(scene);
  out.lines = formatReport(out.model);
  out.sensors = readSensorsFor(request, scene, out.model);
  for (const SensorGridRange& g : appendModelGrids(request, scene, out.sensors)) {
    out.lines.push_back("sensor grid " + g.identifier + ": " + std::to_string(g.count) + " points");
  }
  if (request.grid && scene.triangleCount(Role::Interior) > 0) {
    const Grid grid = makeGrid(scene, *request.grid);
    out.sensors.insert(out.sensors.end(), grid.sensors.begin(), grid.sensors.end());
  }
  if (out.sensors.empty()) {
    out.lines.push_back("sensors: none given (--sensors FILE or --grid H:S)");
    return out;
  }
  progress.begin("sensors", double(out.sensors.size()));
  const Mesh mesh = buildMesh(scene, request.mesh, viewpointsOf(scene, out.sensors, request.viewpoints));
  std::shared_ptr<gl::Context> context = gl::createOffscreenContext(request.backend);
  ItemScene items(*context, scene, mesh);
  const HemicubeLayout layout(request.sensor_hemicube);
  std::vector<uint32_t> ids;
  std::vector<SensorSurroundings> where;
  for (size_t i = 0; i < out.sensors.size(); ++i) {
    const Sensor& s = out.sensors[i];
    items.renderHemicube(layout, s.position, Frame::fromNormal(s.direction), sensorDrawSet(), ids);
    where.push_back(surroundingsOf(items, layout, ids, s.position));
    out.status.push_back(classifySensor(s, where.back(), out.model));
    progress.update(double(i + 1));
  }
  progress.end();
  const size_t ok = size_t(std::count(out.status.begin(), out.status.end(), SensorStatus::Ok));
  out.lines.push_back("sensors: " + std::to_string(out.sensors.size()) + ", " + std::to_string(ok) +
                      " ok");
  for (const auto& w : flaggedSensorWarnings(scene, out.sensors, where, out.status)) out.lines.push_back("warning: " + w);
  return out;
}

}  // namespace dayflux
