#include "radiosity/solver.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/error.h"

namespace dayflux {

RadiositySolver::RadiositySolver(ItemScene& scene, RoleMask receivers, DrawSet draw,
                                 const SolverOptions& options, Progress* progress)
    : scene_(scene),
      elements_(scene.mesh().elements),
      patches_(scene.mesh().patches),
      receivers_(receivers),
      draw_(draw),
      options_(options),
      progress_(progress),
      layout_(options.hemicube),
      integrator_(layout_, scene, options.hybrid),
      incident_(elements_.size(), glm::dvec3(0)),
      unshot_(elements_.size(), glm::dvec3(0)),
      emitted_(elements_.size(), glm::dvec3(0)),
      patch_unshot_(patches_.size(), 0.0),
      rows_(patches_.size()),
      row_kept_(patches_.size(), 0) {}

void RadiositySolver::addEmission() {
  for (uint32_t j = 0; j < elements_.size(); ++j) {
    const Element& e = elements_[j];
    if (!receives(j) || photopic(e.exitance_emitted) <= 0) continue;
    const glm::dvec3 flux = e.exitance_emitted * e.area;
    emitted_[j] += flux;
    unshot_[j] += flux;
    patch_unshot_[e.patch] += photopic(flux);
    injected_ += flux;
  }
}

void RadiositySolver::addEmitted(uint32_t j, const glm::dvec3& flux) {
  emitted_[j] += flux;
  unshot_[j] += flux;
  patch_unshot_[elements_[j].patch] += photopic(flux);
  injected_ += flux;
}

void RadiositySolver::receive(uint32_t j, const glm::dvec3& flux) {
  incident_[j] += flux;
  const glm::dvec3 reflected = elements_[j].reflectance * flux;
  unshot_[j] += reflected;
  patch_unshot_[elements_[j].patch] += photopic(reflected);
}

void RadiositySolver::addIncident(uint32_t j, const glm::dvec3& flux) {
  receive(j, flux);
  injected_ += flux;
}

glm::dvec3 RadiositySolver::exitance(uint32_t j) const {
  const Element& e = elements_[j];
  return (emitted_[j] + e.reflectance * incident_[j]) / e.area;
}

glm::dvec3 RadiositySolver::ambientIrradiance(RoleMask sinks) const {
  glm::dvec3 unshot(0), reflecting_area(0);
  double area = 0;
  for (uint32_t j = 0; j < elements_.size(); ++j) {
    const Element& e = elements_[j];
    if (receives(j)) {
      unshot += unshot_[j];
      area += e.area;
      reflecting_area += e.reflectance * e.area;
    } else if ((sinks >> uint32_t(e.role)) & 1u) {
      area += e.area;
    }
  }
  glm::dvec3 ambient(0);
  for (int c = 0; c < 3; ++c) {
    const double absorbing = area - reflecting_area[c];  // area (1 - mean reflectance)
    if (absorbing > 0) ambient[c] = unshot[c] / absorbing;
  }
  return ambient;
}

void RadiositySolver::shootPatch(uint32_t p) {
  const Patch& patch = patches_[p];
  glm::dvec3 flux(0);
  for (uint32_t j = patch.first_element; j < patch.first_element + patch.element_count; ++j) {
    flux += unshot_[j];
    unshot_[j] = glm::dvec3(0);
  }
  patch_unshot_[p] = 0;
  if (photopic(flux) <= 0) return;
  if (!row_kept_[p]) {
    std::vector<RowEntry> row = rowOf(p, scene_, integrator_, ids_);
    ++stats_.hemicubes;
    if (!keepRow(p, row)) {
      deliverRow(row, flux);
      return;
    }
  }
  deliverRow(rows_[p], flux);
}

bool RadiositySolver::keepRow(uint32_t p, std::vector<RowEntry>& row) {
  const size_t bytes = row.size() * sizeof(RowEntry);
  if (row_bytes_ + bytes > options_.row_cache_bytes) return false;
  rows_[p] = std::move(row);
  row_kept_[p] = 1;
  row_bytes_ += bytes;
  return true;
}

void RadiositySolver::deliverRow(const std::vector<RowEntry>& row, const glm::dvec3& flux) {
  glm::dvec3 delivered(0);
  for (const RowEntry& r : row) {
    const glm::dvec3 f = double(r.factor) * flux;
    receive(r.element, f);
    delivered += f;
  }
  escaped_ += flux - delivered;
  ++stats_.shots;
}

void RadiositySolver::shootDirectional(const glm::dvec3& eye_on_surface, const Frame& frame,
                                       const std::vector<glm::dvec3>& weights) {
  takeDirectional(measureDirectional(scene_, integrator_, ids_, eye_on_surface, frame, weights));
}

RadiositySolver::DirectionalShot RadiositySolver::measureDirectional(ItemScene& scene, HemicubeIntegrator& integrator,
                                                                     std::vector<uint32_t>& ids,
                                                                     const glm::dvec3& eye_on_surface,
                                                                     const Frame& frame,
                                                                     const std::vector<glm::dvec3>& weights) const {
  DAYFLUX_CHECK_EQ(weights.size(), layout_.cellCount());
  const glm::dvec3 eye = eye_on_surface + scene.eyeOffset() * frame.n;
  scene.renderHemicube(layout_, eye, frame, draw_, ids);
  DirectionalShot shot;
  for (size_t c = 0; c < weights.size(); ++c) shot.total += weights[c] * layout_.deltaFormFactor(c);
  for (const HemicubeShare& s : integrator.integrate(ids, eye, frame, receivers_, &weights)) {
    shot.received.emplace_back(s.element, s.value);
  }
  return shot;
}

void RadiositySolver::takeDirectional(const DirectionalShot& shot) {
  ++stats_.hemicubes;
  injected_ += shot.total;
  glm::dvec3 delivered(0);
  for (const auto& [element, flux] : shot.received) {
    receive(element, flux);
    delivered += flux;
  }
  escaped_ += shot.total - delivered;
  ++stats_.shots;
}

std::vector<RadiositySolver::RowEntry> RadiositySolver::rowOf(uint32_t p, ItemScene& scene,
                                                              HemicubeIntegrator& integrator,
                                                              std::vector<uint32_t>& ids) const {
  const Patch& patch = patches_[p];
  const Frame frame = Frame::fromNormal(patch.normal);
  const glm::dvec3 eye = patch.centroid + scene.eyeOffset() * frame.n;
  scene.renderHemicube(layout_, eye, frame, draw_, ids);
  const auto& shares = integrator.integrate(ids, eye, frame, receivers_, nullptr);
  std::vector<RowEntry> row;
  row.reserve(shares.size());
  for (const HemicubeShare& s : shares) row.push_back({s.element, float(s.value.x)});
  return row;
}

void RadiositySolver::prepareRows(ItemWorkers& workers) {
  std::vector<uint32_t> wanted;
  for (uint32_t p = 0; p < patches_.size(); ++p) {
    if (row_kept_[p]) continue;
    bool shoots = false;
    for (uint32_t j = patches_[p].first_element; j < patches_[p].first_element + patches_[p].element_count; ++j) {
      const Element& e = elements_[j];
      shoots = shoots || (receives(j) && (photopic(e.reflectance) > 0 || photopic(e.exitance_emitted) > 0 ||
                                          photopic(unshot_[j]) > 0));
    }
    if (shoots) wanted.push_back(p);
  }
  struct Worker {
    HemicubeIntegrator integrator;
    std::vector<uint32_t> ids;
  };
  std::vector<std::unique_ptr<Worker>> per_worker;
  for (int k = 0; k < workers.size(); ++k) {
    per_worker.push_back(std::make_unique<Worker>(Worker{HemicubeIntegrator(layout_, workers.items(k), options_.hybrid), {}}));
  }
  // In patch order, so that the budget is checked as shootPatch would.
  workers.forEachInOrder(
      wanted.size(), 16,
      [&](int k, size_t i) {
        Worker& w = *per_worker[size_t(k)];
        return rowOf(wanted[i], workers.items(k), w.integrator, w.ids);
      },
      [&](size_t i, std::vector<RowEntry>& row) {
        if (!keepRow(wanted[i], row)) return false;
        ++stats_.hemicubes;
        return true;
      });
}

std::vector<HemicubeShare> RadiositySolver::formFactorsFrom(const glm::dvec3& eye_on_surface,
                                                            const Frame& frame) {
  const glm::dvec3 eye = eye_on_surface + scene_.eyeOffset() * frame.n;
  scene_.renderHemicube(layout_, eye, frame, draw_, ids_);
  return integrator_.integrate(ids_, eye, frame, receivers_, nullptr);
}

bool RadiositySolver::step() {
  uint32_t best = 0;
  double best_flux = 0;
  for (uint32_t p = 0; p < patches_.size(); ++p) {
    if (patch_unshot_[p] > best_flux) {
      best_flux = patch_unshot_[p];
      best = p;
    }
  }
  if (best_flux <= 0) return false;
  shootPatch(best);
  return true;
}

SolverStats RadiositySolver::solve() {
  Stopwatch clock;
  const double injected = photopic(injected_);
  auto unshotTotal = [&] {
    // Summed afresh, not kept as a running total, so rounding never accumulates into the
    // stopping test.
    double u = 0;
    for (double p : patch_unshot_) u += p;
    return u;
  };
  double unshot = unshotTotal();
  const double target = options_.tolerance * injected;
  const double start = std::max(unshot, 1e-300);
  if (progress_) progress_->begin("interreflection", 1.0);
  const size_t first_shot = stats_.shots;
  while (unshot > target && stats_.shots - first_shot < options_.max_shots) {
    if (!step()) break;
    unshot = unshotTotal();
    if (progress_ && target > 0) {
      // Unshot flux falls roughly geometrically: progress on a log scale.
      progress_->update(std::log(start / std::max(unshot, 1e-300)) / std::log(start / target));
    }
  }
  double exact_unshot = 0;
  for (const auto& u : unshot_) exact_unshot += photopic(u);
  stats_.converged = exact_unshot <= target * (1 + 1e-9);
  stats_.injected = injected;
  stats_.unshot = exact_unshot;
  stats_.escaped = photopic(escaped_);
  double absorbed = 0;
  for (uint32_t j = 0; j < elements_.size(); ++j) {
    absorbed += photopic((glm::dvec3(1) - elements_[j].reflectance) * incident_[j]);
  }
  stats_.absorbed = absorbed;
  stats_.seconds = clock.seconds();
  if (progress_) {
    char note[160];
    std::snprintf(note, sizeof note, "%zu shots, %zu hemicubes, %.2f %% unshot", stats_.shots,
                  stats_.hemicubes, injected > 0 ? 100 * exact_unshot / injected : 0.0);
    progress_->end(note);
  }
  return stats_;
}

}  // namespace dayflux
