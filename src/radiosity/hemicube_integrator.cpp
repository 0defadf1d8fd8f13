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

bool HemicubeIntegrator::notInFront(uint32_t seen, const glm::dvec3& eye, const glm::dvec3& dir,
                                    uint32_t j) const {
  const Element& e = mesh_.elements[j];
  const double to_element = glm::dot(e.normal, e.centroid - eye) / glm::dot(e.normal, dir);
  const ItemPlane& k = items_.plane(seen);
  const double denom = glm::dot(k.normal, dir);
  if (std::abs(denom) < 1e-12) return false;  // an occluder seen edge-on
  const double to_seen = glm::dot(k.normal, k.point - eye) / denom;
  return to_seen >= to_element * (1 - 1e-4) - 1e-7;
}

double HemicubeIntegrator::exactIfUnoccluded(const std::vector<uint32_t>& ids,
                                             const glm::dvec3& eye, const Frame& frame,
                                             uint32_t j) const {
  const Element& e = mesh_.elements[j];
  glm::dvec3 corner[4], local[4];
  for (int k = 0; k < e.corners; ++k) {
    corner[k] = mesh_.corner(e, k);
    local[k] = frame.toLocal(corner[k] - eye);
    if (local[k].z <= 0) return -1;  // crosses the horizon
  }
  // In full view only if every cell inside its outline shows it, or something at or beyond its
  // plane there (a coplanar neighbour where the outlines meet): an occluder anywhere in front
  // of it, however thin (a mullion, a glazing bar, a blind slat), covers one of those cells or
  // is too thin for the hemicube to see at all. A few probe rays missed such occluders and
  // credited the element in full. The cells a rasteriser could give either way at the outline
  // are left out (1/32 of a cell).
  footprint_.clear();
  layout_.cellsInside(local, e.corners, 1.0 / 32, footprint_);
  for (uint32_t c : footprint_) {
    if (fine_ && fine_->refined(c)) {
      // Drawn finer here: every fine cell must pass (the outline's own fine cells may show a
      // coplanar neighbour, which passes).
      const uint32_t f0 = fine_->first[c];
      for (uint32_t f = f0; f < f0 + fine_->perCoarse(); ++f) {
        const uint32_t seen = fine_->ids[f];
        if (seen == j + 1) continue;
        if (seen == 0 || !notInFront(seen, eye, frame.toWorld(fine_->dir[f]), j)) return -1;
      }
      continue;
    }
    const uint32_t seen = ids[c];
    if (seen == j + 1) continue;
    if (seen == 0) return -1;  // nothing drawn where the element should be: do not trust it
    if (!notInFront(seen, eye, frame.toWorld(layout_.localDirection(c)), j)) return -1;
  }
  // Lambert's contour integral over the element's edges.
  double sum = 0;
  for (int k = 0; k < e.corners; ++k) {
    const glm::dvec3 a = corner[k] - eye, b = corner[(k + 1) % e.corners] - eye;
    const glm::dvec3 c = glm::cross(a, b);
    const double len = glm::length(c);
    if (len <= 0) continue;
    sum += std::atan2(len, glm::dot(a, b)) * glm::dot(frame.n, c) / len;
  }
  return std::abs(sum) / (2 * kPiValue);
}

void HemicubeIntegrator::accumulateCells(const std::vector<uint32_t>& ids,
                                         const std::vector<glm::dvec3>* weights,
                                         glm::dvec3& empty_sum) {
  const auto& dff = layout_.deltaFormFactors();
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
    return;
  }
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

void HemicubeIntegrator::accumulateFineCells(const RefinedCells& fine,
                                             const std::vector<glm::dvec3>* weights,
                                             glm::dvec3& empty_sum) {
  for (size_t f = 0; f < fine.ids.size(); ++f) {
    const glm::dvec3 w = weights ? (*weights)[f] : glm::dvec3(1);
    const uint32_t id = fine.ids[f];
    if (id == 0) {
      empty_sum += w * fine.dff[f];
      continue;
    }
    if (!items_.isElement(id)) continue;
    const uint32_t j = id - 1;
    if (cells_[j] == 0) touched_.push_back(j);
    ++cells_[j];
    sum_[j] += w * fine.dff[f];
    sum_ff_[j] += fine.dff[f];
  }
}

bool HemicubeIntegrator::facing(uint32_t j, const glm::dvec3& eye) const {
  const Element& e = mesh_.elements[j];
  return glm::dot(e.normal, eye - e.centroid) > 0;
}

bool HemicubeIntegrator::patchFacing(const Patch& patch, const glm::dvec3& eye) const {
  // All elements of a patch share its plane: a patch turned away is passed over at once.
  const Element& first = mesh_.elements[patch.first_element];
  return glm::dot(first.normal, eye - patch.centroid) > 0 ||
         glm::dot(first.normal, eye - first.centroid) > 0;
}

HemicubeIntegrator::CentreRay HemicubeIntegrator::centreRay(uint32_t j, const glm::dvec3& eye,
                                                            const Frame& frame) const {
  const Element& e = mesh_.elements[j];
  CentreRay ray;
  const glm::dvec3 to = e.centroid - eye;
  const double r2 = glm::dot(to, to);
  if (r2 <= 0) return ray;
  ray.distance = std::sqrt(r2);
  ray.dir = to / ray.distance;
  const double cos_eye = glm::dot(ray.dir, frame.n);
  const double cos_element = -glm::dot(ray.dir, e.normal);
  if (cos_eye <= 0 || cos_element <= 0) return ray;
  ray.in_view = true;
  ray.cell = layout_.cellOf(frame.toLocal(ray.dir));
  // Point-to-disc form factor: the analytic value for a small element, finite as r -> 0.
  ray.ff = cos_eye * cos_element * e.area / (kPiValue * r2 + e.area);
  // Which elements are small is decided from their expected number of cells (the analytic
  // form factor over the delta form factor of the cell they lie in), not from the cells they
  // happened to get: choosing by the measured count would put the over-counted elements on one
  // side of the threshold and the under-counted on the other, and bias both.
  ray.small = ray.ff < hybrid_.threshold_cells * layout_.deltaFormFactor(size_t(ray.cell));
  return ray;
}

void HemicubeIntegrator::cellsOnly(uint32_t j) { shares_.push_back({j, sum_[j], -1, 1.0}); }

void HemicubeIntegrator::measure(const std::vector<uint32_t>& ids, const glm::dvec3& eye,
                                 const Frame& frame, RoleMask accept_roles,
                                 const std::vector<glm::dvec3>* weights) {
  // A measurement wants each element's own form factor, not the cells' outline quantisation:
  // an element with cells is credited with its exact form factor where it is in full view (and
  // the mean of what its cells show), with its cells where anything hides part of it (or where
  // the exact credit is off). An element too small to get a cell is settled by the ray through
  // its centre: the hybrid step.
  size_t rays = 0;
  for (uint32_t p = 0; p < mesh_.patches.size(); ++p) {
    const Patch& patch = mesh_.patches[p];
    if (!accepts(accept_roles, patch.first_element) || !patchFacing(patch, eye)) continue;
    for (uint32_t j = patch.first_element; j < patch.first_element + patch.element_count; ++j) {
      if (cells_[j] > 0) {
        if (!facing(j, eye)) continue;
        const double exact = hybrid_.exact_in_view ? exactIfUnoccluded(ids, eye, frame, j) : -1;
        if (exact >= 0) {
          shares_.push_back({j, sum_[j] * (exact / sum_ff_[j]), -1, exact / sum_ff_[j]});
        } else {
          cellsOnly(j);
        }
        continue;
      }
      const CentreRay ray = centreRay(j, eye, frame);
      if (!ray.in_view || !ray.small) continue;
      if (!rayReaches(ids, eye, ray.dir, ray.distance, j, ray.cell)) continue;
      const glm::dvec3 w = weights ? (*weights)[size_t(ray.cell)] : glm::dvec3(1);
      shares_.push_back({j, w * ray.ff, ray.cell, ray.ff});
      ++rays;
    }
  }
  last_ray_count_ = rays;
}

void HemicubeIntegrator::shoot(const std::vector<uint32_t>& ids, const glm::dvec3& eye,
                               const Frame& frame, RoleMask accept_roles,
                               const std::vector<glm::dvec3>* weights) {
  // A shooting hemicube must hand out what its cells cover, and hand it out where they cover:
  // the rays' values of a patch's small elements are scaled to those elements' cells' total
  // on that patch. A single scale over the whole hemicube kept the total but moved flux
  // between regions (towards or away from a window) wherever the cells' and the rays'
  // aliasing differed: several per cent of what escaped through a window. Patches whose small
  // elements got rays but no cells, or cells but no rays, share one scale among themselves,
  // and cells no ray can carry are handed out as cells.
  std::vector<HemicubeShare>& rays = ray_shares_;
  std::vector<HemicubeShare>& pooled = pooled_rays_;
  std::vector<uint32_t>& pooled_cells = pooled_cell_elements_;
  pooled.clear();
  pooled_cells.clear();
  double pooled_cells_total = 0, pooled_rays_total = 0;
  size_t ray_count = 0;
  auto scaled = [&](std::vector<HemicubeShare>& from, double scale) {
    for (auto& r : from) {
      r.value *= scale;
      r.scalar *= scale;
      shares_.push_back(r);
    }
  };
  for (uint32_t p = 0; p < mesh_.patches.size(); ++p) {
    const Patch& patch = mesh_.patches[p];
    if (!accepts(accept_roles, patch.first_element) || !patchFacing(patch, eye)) continue;
    rays.clear();
    small_.clear();
    double cells_total = 0, rays_total = 0;
    for (uint32_t j = patch.first_element; j < patch.first_element + patch.element_count; ++j) {
      const CentreRay ray = centreRay(j, eye, frame);
      if (!ray.in_view) {
        // Centre below the horizon or element turned away: only its cells (if any) count.
        if (cells_[j] > 0 && facing(j, eye)) fallback_.push_back({j, sum_[j], -1, 1.0});
        continue;
      }
      if (!ray.small) {
        if (cells_[j] > 0) cellsOnly(j);
        continue;
      }
      small_.push_back(j);
      cells_total += sum_ff_[j];
      if (!rayReaches(ids, eye, ray.dir, ray.distance, j, ray.cell)) continue;
      rays_total += ray.ff;
      if (sum_ff_[j] > 0) {
        // What it shows is the mean over its own cells (which may see both sky and ground);
        // only how much of the view it takes is the ray's.
        rays.push_back({j, sum_[j] * (ray.ff / sum_ff_[j]), -1, ray.ff / sum_ff_[j]});
      } else {
        const glm::dvec3 w = weights ? (*weights)[size_t(ray.cell)] : glm::dvec3(1);
        rays.push_back({j, w * ray.ff, ray.cell, ray.ff});
      }
    }
    ray_count += rays.size();
    if (cells_total > 0 && rays_total > 0) {
      scaled(rays, cells_total / rays_total);
    } else {
      pooled.insert(pooled.end(), rays.begin(), rays.end());
      pooled_rays_total += rays_total;
      pooled_cells_total += cells_total;
      for (uint32_t j : small_) {
        if (cells_[j] > 0 && facing(j, eye)) pooled_cells.push_back(j);
      }
    }
  }
  if (pooled_rays_total > 0 && pooled_cells_total > 0) {
    scaled(pooled, pooled_cells_total / pooled_rays_total);
  } else {
    // No cells to scale to (the rays are dropped: nothing was covered) or no ray to carry the
    // cells (they are handed out as they are).
    for (uint32_t j : pooled_cells) fallback_.push_back({j, sum_[j], -1, 1.0});
  }
  last_ray_count_ = ray_count;
  shares_.insert(shares_.end(), fallback_.begin(), fallback_.end());
}

const std::vector<HemicubeShare>& HemicubeIntegrator::integrate(
    const std::vector<uint32_t>& ids, const glm::dvec3& eye, const Frame& frame,
    RoleMask accept_roles, const std::vector<glm::dvec3>* weights, glm::dvec3* empty,
    const RefinedCells* fine, const std::vector<glm::dvec3>* fine_weights) {
  glm::dvec3 empty_sum(0);
  fine_ = fine && !fine->empty() ? fine : nullptr;
  if (fine_) {
    // The refined coarse cells are left out; their fine cells count instead.
    masked_ids_ = ids;
    for (uint32_t c = 0; c < masked_ids_.size(); ++c) {
      if (fine_->refined(c)) masked_ids_[c] = kMasked;
    }
  }
  accumulateCells(fine_ ? masked_ids_ : ids, weights, empty_sum);
  if (fine_) accumulateFineCells(*fine_, fine_weights, empty_sum);
  if (empty) *empty = empty_sum;
  shares_.clear();
  fallback_.clear();
  last_ray_count_ = 0;
  if (!hybrid_.enabled) {
    for (uint32_t j : touched_) {
      if (accepts(accept_roles, j) && facing(j, eye)) cellsOnly(j);
    }
  } else if (hybrid_.measurement) {
    measure(ids, eye, frame, accept_roles, weights);
  } else {
    shoot(ids, eye, frame, accept_roles, weights);
  }
  for (uint32_t j : touched_) {
    cells_[j] = 0;
    sum_[j] = glm::dvec3(0);
    sum_ff_[j] = 0;
  }
  return shares_;
}

}  // namespace dayflux
