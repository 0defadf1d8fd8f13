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

double HemicubeIntegrator::exactIfUnoccluded(const std::vector<uint32_t>& ids,
                                             const glm::dvec3& eye, const Frame& frame,
                                             uint32_t j) const {
  const Element& e = mesh_.elements[j];
  glm::dvec3 corner[4];
  for (int k = 0; k < e.corners; ++k) {
    corner[k] = mesh_.corner(e, k);
    if (glm::dot(corner[k] - eye, frame.n) <= 0) return -1;  // crosses the horizon
  }
  // Probe rays to the centre and to points 95 % of the way to each corner.
  for (int k = -1; k < e.corners; ++k) {
    const glm::dvec3 target = k < 0 ? e.centroid : e.centroid + 0.95 * (corner[k] - e.centroid);
    const glm::dvec3 to = target - eye;
    const double r = glm::length(to);
    const glm::dvec3 dir = to / r;
    const int cell = layout_.cellOf(frame.toLocal(dir));
    if (cell < 0 || !rayReaches(ids, eye, dir, r, j, cell)) return -1;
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
  fallback_.clear();
  last_ray_count_ = 0;
  auto facing = [&](uint32_t j) {
    const Element& e = mesh_.elements[j];
    return glm::dot(e.normal, eye - e.centroid) > 0;
  };
  auto cellShare = [&](uint32_t j) {
    if (hybrid_.exact_unoccluded && sum_ff_[j] > 0) {
      const double exact = exactIfUnoccluded(ids, eye, frame, j);
      if (exact >= 0) {
        shares_.push_back({j, sum_[j] * (exact / sum_ff_[j]), -1, exact / sum_ff_[j]});
        return;
      }
    }
    shares_.push_back({j, sum_[j], -1, 1.0});
  };
  if (!hybrid_.enabled) {
    for (uint32_t j : touched_) {
      if (accepts(j) && facing(j)) cellShare(j);
    }
  } else {
    // Which elements are small is decided from their expected number of cells (the analytic
    // form factor over the delta form factor of the cell they lie in), not from the cells they
    // happened to get: choosing by the measured count would put the over-counted elements on one
    // side of the threshold and the under-counted on the other, and bias both.
    std::vector<HemicubeShare>& rays = ray_shares_;
    rays.clear();
    double cells_total = 0, rays_total = 0;
    for (uint32_t p = 0; p < mesh_.patches.size(); ++p) {
      const Patch& patch = mesh_.patches[p];
      const Element& first = mesh_.elements[patch.first_element];
      if (!accepts(patch.first_element)) continue;
      // All elements of a patch share its plane: a patch turned away is passed over at once.
      if (glm::dot(first.normal, eye - patch.centroid) <= 0 &&
          glm::dot(first.normal, eye - first.centroid) <= 0) {
        continue;
      }
      for (uint32_t j = patch.first_element; j < patch.first_element + patch.element_count; ++j) {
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
          if (cells_[j] > 0 && facing(j)) fallback_.push_back({j, sum_[j], -1, 1.0});
          continue;
        }
        const int cell = layout_.cellOf(frame.toLocal(dir));
        // Point-to-disc form factor: the analytic value for a small element, finite as r -> 0.
        const double ff = cos_eye * cos_element * e.area / (kPiValue * r2 + e.area);
        if (ff >= hybrid_.threshold_cells * dff[size_t(cell)]) {
          if (cells_[j] > 0) cellShare(j);
          continue;
        }
        cells_total += sum_ff_[j];
        if (!rayReaches(ids, eye, dir, r, j, cell)) continue;
        rays_total += ff;
        const glm::dvec3 w = weights ? (*weights)[size_t(cell)] : glm::dvec3(1);
        rays.push_back({j, w * ff, cell, ff});
      }
    }
    // The rays' total over the small elements is scaled to their cells' total, so a shooting
    // hemicube still hands out exactly what it covers. A measurement keeps the analytic values:
    // there the cells' total only adds the outline's quantisation back.
    const double scale = !hybrid_.exact_unoccluded && rays_total > 0 && cells_total > 0
                             ? cells_total / rays_total
                             : 1.0;
    for (auto& r : rays) {
      r.value *= scale;
      r.scalar *= scale;
      shares_.push_back(r);
    }
    last_ray_count_ = rays.size();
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
