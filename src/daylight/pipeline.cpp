#include "daylight/pipeline.h"

#include <memory>

#include "core/error.h"
#include "daylight/daylight_view.h"
#include "daylight/exterior_direct.h"
#include "daylight/outside_luminance.h"
#include "daylight/sun_beam.h"
#include "daylight/transition_optics.h"
#include "daylight/window_transfer.h"
#include "io/pts.h"
#include "radiosity/item_scene.h"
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

}  // namespace

SolveResult runSolve(const SolveRequest& request, Progress& progress) {
  // Everything the user typed is checked before anything slow happens.
  sky::makeDaylight(request.daylight);
  if (!request.sensors_file.empty()) readPts(request.sensors_file);
  progress.begin("loading " + request.scene_path);
  Stopwatch clock;
  Scene scene = loadGltf(request.scene_path);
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
  result.sensors = std::move(sensors);
  if (!request.sensors_file.empty()) {
    const auto pts = readPts(request.sensors_file);
    result.sensors.insert(result.sensors.end(), pts.begin(), pts.end());
  }
  result.pts_count = result.sensors.size();
  record("sky");
  result.scene = std::move(scene_in);
  const std::vector<std::string> turned = orientTransitions(result.scene);
  result.warnings.insert(result.warnings.end(), turned.begin(), turned.end());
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
  result.warnings.insert(result.warnings.end(), scene.warnings.begin(), scene.warnings.end());
  record("checks");

  progress.begin("meshing");
  result.mesh = buildMesh(scene, request.mesh);
  const Mesh& mesh = result.mesh;
  progress.end(std::to_string(mesh.elements.size()) + " elements, " +
               std::to_string(mesh.patches.size()) + " patches");
  record("mesh");

  std::shared_ptr<gl::Context> context = gl::createOffscreenContext(request.backend);
  result.gl = context->info();
  result.context = context;
  ItemScene items(*context, scene, mesh);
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
  result.projections += shineOnExterior(items, result.daylight, orientation, exterior, projection,
                                        &progress);
  record("exterior direct");
  if (mesh.count(Role::Exterior) > 0) result.exterior = exterior.solve();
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
  RadiositySolver interior(items, roleBit(Role::Interior),
                           DrawSet{roleBit(Role::Interior) | transition_roles, roleBit(Role::Exterior)},
                           request.solver, &progress);
  interior.addEmission();
  TransitionOptics optics(scene, request.fresnel);
  OutsideLuminance outside(result.daylight, orientation);
  const bool light_outside = daylit || result.exterior.injected > 0;
  if (transitions && light_outside) {
    const auto stats = transferThroughWindows(
        items, outside, optics, exitance, interior,
        request.window_hemicube > 0 ? request.window_hemicube : request.solver.hemicube, &progress);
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
    progress.begin("sensors", double(result.sensors.size()));
    SensorMeter meter(items, request.sensor_hemicube, request.solver.hybrid, request.sensor_exact);
    DaylightView view(items, outside, optics, result.exitance, sun.get());
    size_t inside = 0;
    for (size_t i = 0; i < result.sensors.size(); ++i) {
      result.readings.push_back(meter.measure(result.sensors[i], result.exitance,
                                              light_outside ? &view : nullptr));
      inside += result.readings.back().inside_geometry;
      progress.update(double(i + 1));
    }
    progress.end(std::to_string(result.sensors.size()) + " points");
    if (inside > 0) {
      result.warnings.push_back(std::to_string(inside) +
                                " sensor(s) lie inside geometry (they see mostly the back of "
                                "surfaces); flagged in summary.json");
    }
  }
  record("sensors");
  result.total_seconds = total.seconds();
  return result;
}

}  // namespace dayflux
