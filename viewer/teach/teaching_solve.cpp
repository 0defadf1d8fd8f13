#include "viewer/teach/teaching_solve.h"

#include "core/error.h"
#include "daylight/sun_beam.h"
#include "daylight/window_transfer.h"
#include "render/scene_renderer.h"
#include "daylight/model_input.h"
#include "scene/transition_check.h"

namespace dayflux::viewer {

namespace {
constexpr RoleMask kTransitionRoles = roleBit(Role::Window) | roleBit(Role::Opening);
}  // namespace

DrawSet TeachingSolve::interiorDraw() {
  return DrawSet{roleBit(Role::Interior) | kTransitionRoles, roleBit(Role::Exterior)};
}

DrawSet TeachingSolve::exteriorDraw() {
  return DrawSet{roleBit(Role::Exterior), roleBit(Role::Interior) | kTransitionRoles};
}

TeachingSolve::TeachingSolve(const SolveRequest& request, Progress& progress)
    : request_(request),
      daylight_(sky::makeDaylight(request.daylight)),
      orientation_(request.north) {
  scene_ = loadModelForRun(request);
  orientTransitions(scene_);
  const bool daylit = daylight_.sky != nullptr;
  const bool transitions = scene_.triangleCount(Role::Window) + scene_.triangleCount(Role::Opening) > 0;
  if (daylit && !transitions) {
    throw InputError(scene_.file, "",
                     "a daylight sky needs a window or opening (a transition surface) and the "
                     "scene has none; use --sky none for luminous surfaces only");
  }
  if (daylit && scene_.triangleCount(Role::Interior) == 0) {
    throw InputError(scene_.file, "", "a daylight sky needs interior surfaces and the scene has none");
  }
  progress.begin("meshing");
  mesh_ = buildMesh(scene_, request.mesh);
  progress.end(std::to_string(mesh_.elements.size()) + " elements, " +
               std::to_string(mesh_.patches.size()) + " patches");
}

void TeachingSolve::start(gl::Context& context, Progress& progress) {
  const SolveRequest& request = request_;
  const bool daylit = daylight_.sky != nullptr;
  const bool transitions = scene_.triangleCount(Role::Window) + scene_.triangleCount(Role::Opening) > 0;
  context.makeCurrent();
  items_ = std::make_unique<ItemScene>(context, scene_, mesh_);
  projection_.cells_per_element = request.projection_cells;

  exterior_ = std::make_unique<RadiositySolver>(*items_, roleBit(Role::Exterior), exteriorDraw(),
                                                request.solver, &progress);
  exterior_->addEmission();
  // On the viewer's own context only: the teaching solve is stepped in the window's thread.
  ItemWorkers one(*items_, context, scene_, 1);
  shineOnExterior(one, daylight_, orientation_, *exterior_, projection_, &progress);
  SolverStats exterior_stats;
  if (mesh_.count(Role::Exterior) > 0) exterior_stats = exterior_->solve();
  exterior_exitance_.assign(mesh_.elements.size(), glm::dvec3(0));
  exterior_irradiance_.assign(mesh_.elements.size(), glm::dvec3(0));
  for (uint32_t j = 0; j < mesh_.elements.size(); ++j) {
    if (exterior_->receives(j)) {
      exterior_exitance_[j] = exterior_->exitance(j);
      exterior_irradiance_[j] = exterior_->irradiance(j);
    }
  }

  interior_ = std::make_unique<RadiositySolver>(*items_, interiorReceivers(), interiorDraw(),
                                                request.solver, &progress);
  interior_->addEmission();
  optics_ = std::make_unique<TransitionOptics>(scene_, request.fresnel);
  outside_ = std::make_unique<OutsideLuminance>(daylight_, orientation_);
  const bool light_outside = daylit || exterior_stats.injected > 0;
  if (transitions && light_outside) {
    transferThroughWindows(one, *outside_, *optics_, exterior_exitance_, *interior_,
                           request.window_hemicube > 0 ? request.window_hemicube : request.solver.hemicube,
                           &progress);
  }
  if (transitions && daylight_.sun.up) {
    progress.begin("direct sun through the transition surfaces");
    const SunBeam sun(*items_, *optics_, orientation_.toScene(daylight_.sun.direction()),
                      daylight_.sun.direct_normal, {}, projection_, interiorReceivers());
    sun.deliver(*interior_);
    progress.end();
  }

  if (daylight_.sky) sky_beams_ = sky::integratePatches(*daylight_.sky, sky::tregenzaPatches());
  const sky::Sky unit(std::shared_ptr<const sky::SkyModel>(sky::makeSkyModel("uniform", 0, 0)), kPiValue);
  ground_beams_ = sky::integratePatches(unit, sky::tregenzaPatches());
  for (auto& g : ground_beams_) g.vector.z = -g.vector.z;
}

std::optional<ShotRecord> TeachingSolve::step() {
  const auto& unshot = interior_->patchUnshot();
  uint32_t best = 0;
  double best_flux = 0;
  for (uint32_t p = 0; p < unshot.size(); ++p) {
    if (unshot[p] > best_flux) {
      best_flux = unshot[p];
      best = p;
    }
  }
  if (!interior_->step()) return std::nullopt;
  last_ = ShotRecord{++shots_, best, best_flux};
  return last_;
}

double TeachingSolve::ambientLuminance() const {
  double area = 0, reflected = 0;
  for (uint32_t j = 0; j < mesh_.elements.size(); ++j) {
    if (!interior_->receives(j)) continue;
    const Element& e = mesh_.elements[j];
    area += e.area;
    reflected += e.area * photopic(e.reflectance);
  }
  if (!(area > 0)) return 0;
  const double rho = std::min(0.95, reflected / area);
  // Light sources' own luminance is not the room's: only the flux they give off counts.
  return injected() / area * (1 + rho / (1 - rho)) / kPiValue;
}

double TeachingSolve::unshot() const {
  double u = 0;
  for (double p : interior_->patchUnshot()) u += p;
  return u;
}

std::vector<glm::dvec3> TeachingSolve::exitance() const {
  std::vector<glm::dvec3> m = exterior_exitance_;
  for (uint32_t j = 0; j < mesh_.elements.size(); ++j) {
    if (interior_->receives(j)) m[j] = interior_->exitance(j);
  }
  return m;
}

std::vector<glm::dvec3> TeachingSolve::irradiance() const {
  std::vector<glm::dvec3> e = exterior_irradiance_;
  for (uint32_t j = 0; j < mesh_.elements.size(); ++j) {
    if (interior_->receives(j)) e[j] = interior_->irradiance(j);
  }
  return e;
}

Background TeachingSolve::background() const {
  Background b;
  b.width = 256;
  b.height = 128;
  b.rgb = outsideTable(*outside_, b.width, b.height);
  return b;
}

}  // namespace dayflux::viewer
