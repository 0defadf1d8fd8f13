#include "radiosity/hemicube_integrator.h"

#include <cmath>

namespace dayflux {

HemicubeIntegrator::HemicubeIntegrator(const HemicubeLayout& layout, const ItemScene& items,
                                       HybridOptions hybrid)
    : layout_(layout),
      items_(items),
      mesh_(items.mesh()),
      hybrid_(hybrid),
      cells_(mesh_.elements.size(), 0),
      sum_(mesh_.elements.size(), glm::dvec3(0)),
      sum_ff_(mesh_.elements.size(), 0.0) {}

bool HemicubeIntegrator::rayReaches(const std::vector<uint32_t>& ids, const glm::dvec3& eye,
                                    const glm::dvec3& dir, double distance, uint32_t element,
                                    int cell) const {
  const uint32_t seen = ids[size_t(cell)];
  if (seen == 0 || seen == element + 1) return true;
  // The cell holds another element k: the element is visible if k lies at or beyond it along
  // the ray. Elements are planar, so the distance to k's plane along the ray is exact and no
  // depth buffer needs to be read back.
  const ItemPlane& k = items_.plane(seen);
  const double denom = glm::dot(k.normal, dir);
  if (std::abs(denom) < 1e-12) return true;
  const double t = glm::dot(k.normal, k.point - eye) / denom;
  return t < 0 || t >= distance * (1 - 1e-4) - 1e-7;
}

const std::vector<HemicubeShare>& HemicubeIntegrator::integrate(
    const std::vector<uint32_t>& ids, const glm::dvec3& eye, const Frame& frame,
    RoleMask accept_roles, const std::vector<glm::dvec3>* weights, glm::dvec3* empty) {
  auto accepts = [&](uint32_t j) { return (accept_roles >> uint32_t(mesh_.elements[j].role)) & 1u; };
  const auto& dff = layout_.deltaFormFactors();
  glm::dvec3 empty_sum(0);
  touched_.clear();
  if (weights) {
    for (size_t c = 0; c < ids.size(); ++c) {
      const uint32_t id = ids[c];
      if (id == 0) {
        empty_sum += (*weights)[c] * dff[c];
        continue;
      }
      if (!items_.isElement(id)) continue;
      const uint32_t j = id - 1;
      if (cells_[j] == 0) touched_.push_back(j);
      ++cells_[j];
      sum_[j] += (*weights)[c] * dff[c];
      sum_ff_[j] += dff[c];
    }
  } else {
    // Unweighted (a Lambertian shot): only the plain form factor is summed.
    double empty_ff = 0;
    for (size_t c = 0; c < ids.size(); ++c) {
      const uint32_t id = ids[c];
      if (id == 0) {
        empty_ff += dff[c];
        continue;
      }
      if (!items_.isElement(id)) continue;
      const uint32_t j = id - 1;
      if (cells_[j] == 0) touched_.push_back(j);
      ++cells_[j];
      sum_ff_[j] += dff[c];
    }
    empty_sum = glm::dvec3(empty_ff);
    for (uint32_t j : touched_) sum_[j] = glm::dvec3(sum_ff_[j]);
  }
  if (empty) *empty = empty_sum;

  shares_.clear();
  auto facing = [&](uint32_t j) {
    const Element& e = mesh_.elements[j];
    return glm::dot(e.normal, eye - e.centroid) > 0;
  };
  for (uint32_t j : touched_) {
    if (accepts(j) && facing(j) &&
        (!hybrid_.enabled || cells_[j] >= uint32_t(hybrid_.threshold_cells))) {
      shares_.push_back({j, sum_[j]});
    }
  }

  last_ray_count_ = 0;
  if (hybrid_.enabled) {
    // Small elements: every accepted element facing the eye with fewer cells than the
    // threshold, including those that no cell centre happened to fall on.
    const size_t first_ray = shares_.size();
    double cells_total = 0, rays_total = 0;
    fallback_.clear();
    // Patch by patch, so a patch turned away from the eye (all its elements are coplanar) or
    // of a role that does not receive is passed over at once.
    for (uint32_t p = 0; p < mesh_.patches.size(); ++p) {
      const Patch& patch = mesh_.patches[p];
      const Element& first = mesh_.elements[patch.first_element];
      if (!accepts(patch.first_element)) continue;
      if (glm::dot(first.normal, eye - patch.centroid) <= 0 &&
          glm::dot(first.normal, eye - first.centroid) <= 0) {
        continue;
      }
      for (uint32_t j = patch.first_element; j < patch.first_element + patch.element_count; ++j) {
        if (cells_[j] >= uint32_t(hybrid_.threshold_cells)) continue;
        const Element& e = mesh_.elements[j];
        const glm::dvec3 to = e.centroid - eye;
        const double r2 = glm::dot(to, to);
        if (r2 <= 0) continue;
        const double r = std::sqrt(r2);
        const glm::dvec3 dir = to / r;
        const double cos_eye = glm::dot(dir, frame.n);
        const double cos_element = -glm::dot(dir, e.normal);
        if (cos_eye <= 0 || cos_element <= 0) {
          // Centre below the horizon or element turned away: only its cells (if any) count.
          if (cells_[j] > 0 && facing(j)) fallback_.push_back({j, sum_[j]});
          continue;
        }
        const int cell = layout_.cellOf(frame.toLocal(dir));
        cells_total += sum_ff_[j];
        if (!rayReaches(ids, eye, dir, r, j, cell)) continue;
        // Point-to-disc form factor: the analytic value for a small element, finite as r -> 0.
        const double ff = cos_eye * cos_element * e.area / (kPiValue * r2 + e.area);
        rays_total += ff;
        const glm::dvec3 w = weights ? (*weights)[size_t(cell)] : glm::dvec3(1);
        shares_.push_back({j, w * ff});
      }
    }
    last_ray_count_ = shares_.size() - first_ray;
    if (rays_total > 0 && cells_total > 0) {
      const double scale = cells_total / rays_total;
      for (size_t s = first_ray; s < shares_.size(); ++s) shares_[s].value *= scale;
    }
    shares_.insert(shares_.end(), fallback_.begin(), fallback_.end());
  }

  for (uint32_t j : touched_) {
    cells_[j] = 0;
    sum_[j] = glm::dvec3(0);
    sum_ff_[j] = 0;
  }
  return shares_;
}

}  // namespace dayflux
