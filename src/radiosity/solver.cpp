#include "radiosity/solver.h"

#include <cmath>

#include "core/error.h"

namespace dayflux {

RadiositySolver::RadiositySolver(ItemScene& scene, RoleMask receivers,
                                 const SolverOptions& options, Progress* progress)
    : scene_(scene),
      elements_(scene.mesh().elements),
      patches_(scene.mesh().patches),
      receivers_(receivers),
      options_(options),
      progress_(progress),
      layout_(options.hemicube),
      integrator_(layout_, scene.mesh(), options.hybrid),
      incident_(elements_.size(), glm::dvec3(0)),
      unshot_(elements_.size(), glm::dvec3(0)),
      emitted_(elements_.size(), glm::dvec3(0)),
      emitter_patch_(patches_.size(), 0) {}

void RadiositySolver::addEmission() {
  for (uint32_t j = 0; j < elements_.size(); ++j) {
    const Element& e = elements_[j];
    if (!receives(j) || photopic(e.exitance_emitted) <= 0) continue;
    const glm::dvec3 flux = e.exitance_emitted * e.area;
    emitted_[j] += flux;
    unshot_[j] += flux;
    injected_ += flux;
    emitter_patch_[e.patch] = 1;
  }
}

void RadiositySolver::addIncident(uint32_t j, const glm::dvec3& flux) {
  incident_[j] += flux;
  unshot_[j] += elements_[j].reflectance * flux;
  injected_ += flux;
}

glm::dvec3 RadiositySolver::exitance(uint32_t j) const {
  const Element& e = elements_[j];
  return (emitted_[j] + e.reflectance * incident_[j]) / e.area;
}

void RadiositySolver::deliver(const std::vector<HemicubeShare>& shares,
                              const glm::dvec3& flux_per_unit, bool directional,
                              const glm::dvec3& total) {
  glm::dvec3 delivered(0);
  for (const HemicubeShare& s : shares) {
    const glm::dvec3 flux = directional ? s.value : s.value * flux_per_unit;
    incident_[s.element] += flux;
    unshot_[s.element] += elements_[s.element].reflectance * flux;
    delivered += flux;
  }
  escaped_ += total - delivered;
}

void RadiositySolver::shoot(const glm::dvec3& eye_on_surface, const glm::dvec3& normal,
                            const glm::dvec3& flux) {
  const Frame frame = Frame::fromNormal(normal);
  const glm::dvec3 eye = eye_on_surface + scene_.eyeOffset() * frame.n;
  scene_.renderHemicube(layout_, eye, frame, kAllRoles, ids_);
  const auto& shares = integrator_.integrate(
      ids_, eye, frame, [this](uint32_t j) { return receives(j); }, nullptr);
  deliver(shares, flux, false, flux);
  ++stats_.shots;
}

void RadiositySolver::shootDirectional(const glm::dvec3& eye_on_surface, const Frame& frame,
                                       const std::vector<glm::dvec3>& weights) {
  DAYFLUX_CHECK_EQ(weights.size(), layout_.cellCount());
  const glm::dvec3 eye = eye_on_surface + scene_.eyeOffset() * frame.n;
  scene_.renderHemicube(layout_, eye, frame, kAllRoles, ids_);
  glm::dvec3 total(0);
  for (size_t c = 0; c < weights.size(); ++c) total += weights[c] * layout_.deltaFormFactor(c);
  injected_ += total;
  const auto& shares = integrator_.integrate(
      ids_, eye, frame, [this](uint32_t j) { return receives(j); }, &weights);
  deliver(shares, glm::dvec3(1), true, total);
  ++stats_.shots;
}

std::vector<HemicubeShare> RadiositySolver::formFactorsFrom(const glm::dvec3& eye_on_surface,
                                                            const Frame& frame) {
  const glm::dvec3 eye = eye_on_surface + scene_.eyeOffset() * frame.n;
  scene_.renderHemicube(layout_, eye, frame, kAllRoles, ids_);
  return integrator_.integrate(ids_, eye, frame, [this](uint32_t j) { return receives(j); },
                               nullptr);
}

SolverStats RadiositySolver::solve() {
  Stopwatch clock;
  const double injected = photopic(injected_);
  // The shooters are patches: their unshot flux is the sum of their elements'.
  std::vector<double> patch_unshot(patches_.size(), 0.0);
  double unshot_total = 0;
  for (uint32_t p = 0; p < patches_.size(); ++p) {
    const Patch& patch = patches_[p];
    for (uint32_t j = patch.first_element; j < patch.first_element + patch.element_count; ++j) {
      patch_unshot[p] += photopic(unshot_[j]);
    }
    unshot_total += patch_unshot[p];
  }
  const double target = options_.tolerance * injected;
  const double start = std::max(unshot_total, 1e-300);
  if (progress_) progress_->begin("interreflection", 1.0);
  size_t shots = 0;
  while (unshot_total > target && shots < options_.max_shots) {
    uint32_t best = 0;
    double best_flux = -1;
    for (uint32_t p = 0; p < patches_.size(); ++p) {
      if (patch_unshot[p] > best_flux) {
        best_flux = patch_unshot[p];
        best = p;
      }
    }
    if (best_flux <= 0) break;
    const Patch& patch = patches_[best];
    const uint32_t first = patch.first_element, last = first + patch.element_count;
    if (emitter_patch_[best]) {
      // First shot of a light source: element by element.
      emitter_patch_[best] = 0;
      for (uint32_t j = first; j < last; ++j) {
        const glm::dvec3 flux = unshot_[j];
        if (photopic(flux) <= 0) continue;
        unshot_[j] = glm::dvec3(0);
        shoot(elements_[j].centroid, elements_[j].normal, flux);
        ++shots;
      }
    } else {
      glm::dvec3 flux(0);
      for (uint32_t j = first; j < last; ++j) {
        flux += unshot_[j];
        unshot_[j] = glm::dvec3(0);
      }
      shoot(patch.centroid, patch.normal, flux);
      ++shots;
    }
    // Shooting changes the unshot flux of whatever received: recount the totals. A full pass
    // is cheap next to a hemicube and keeps the bookkeeping exact.
    unshot_total = 0;
    for (uint32_t p = 0; p < patches_.size(); ++p) {
      const Patch& q = patches_[p];
      double u = 0;
      for (uint32_t j = q.first_element; j < q.first_element + q.element_count; ++j) {
        u += photopic(unshot_[j]);
      }
      patch_unshot[p] = u;
      unshot_total += u;
    }
    if (progress_ && target > 0) {
      // Unshot flux falls roughly geometrically: progress on a log scale.
      progress_->update(std::log(start / std::max(unshot_total, 1e-300)) /
                        std::log(start / target));
    }
  }
  stats_.converged = unshot_total <= target;
  stats_.injected = photopic(injected_);
  stats_.unshot = unshot_total;
  stats_.escaped = photopic(escaped_);
  double absorbed = 0;
  for (uint32_t j = 0; j < elements_.size(); ++j) {
    absorbed += photopic((glm::dvec3(1) - elements_[j].reflectance) * incident_[j]);
  }
  stats_.absorbed = absorbed;
  stats_.seconds = clock.seconds();
  if (progress_) {
    char note[128];
    std::snprintf(note, sizeof note, "%zu shots, %.2f %% unshot", stats_.shots,
                  injected > 0 ? 100 * unshot_total / injected : 0.0);
    progress_->end(note);
  }
  return stats_;
}

}  // namespace dayflux
