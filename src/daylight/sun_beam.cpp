#include "daylight/sun_beam.h"

#include <cmath>

namespace dayflux {

namespace {
std::vector<glm::dvec3> beamPoints(const Mesh& mesh, const std::vector<glm::dvec3>& extra) {
  glm::dvec3 lo(1e300), hi(-1e300);
  bool any = false;
  for (const Element& e : mesh.elements) {
    if (e.role != Role::Interior && !isTransition(e.role)) continue;
    for (int k = 0; k < e.corners; ++k) {
      lo = glm::min(lo, mesh.corner(e, k));
      hi = glm::max(hi, mesh.corner(e, k));
    }
    any = true;
  }
  std::vector<glm::dvec3> points = extra;
  if (any) {
    for (int c = 0; c < 8; ++c) {
      points.push_back({c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z});
    }
  }
  return points;
}
}  // namespace

SunBeam::SunBeam(ItemScene& items, TransitionOptics& optics, const glm::dvec3& to_sun,
                 double normal_illuminance, const std::vector<glm::dvec3>& extra_points,
                 const ProjectionOptions& options)
    : items_(items),
      optics_(optics),
      to_sun_(glm::normalize(to_sun)),
      normal_illuminance_(normal_illuminance),
      options_(options),
      plane_(-to_sun_, items.boundsLow(), items.boundsHigh(), beamPoints(items.mesh(), extra_points),
             items.mesh().element_size / options.cells_per_element, options.max_tile) {
  const DrawSet outside{roleBit(Role::Window) | roleBit(Role::Opening),
                        roleBit(Role::Interior) | roleBit(Role::Exterior)};
  const DrawSet inside{roleBit(Role::Interior), 0};
  outside_.resize(plane_.tiles().size());
  inside_.resize(plane_.tiles().size());
  const double cell = plane_.cellSize();
  for (size_t t = 0; t < plane_.tiles().size(); ++t) {
    const ProjectionTile& tile = plane_.tiles()[t];
    const double u1 = tile.u0 + tile.width * cell, v1 = tile.v0 + tile.height * cell;
    items.renderParallel(plane_.origin(), plane_.right(), plane_.up(), plane_.forward(), tile.u0,
                         u1, tile.v0, v1, plane_.depth(), tile.width, tile.height, outside,
                         outside_[t]);
    items.renderParallel(plane_.origin(), plane_.right(), plane_.up(), plane_.forward(), tile.u0,
                         u1, tile.v0, v1, plane_.depth(), tile.width, tile.height, inside,
                         inside_[t]);
  }
}

double SunBeam::depthOf(uint32_t id, double u, double v) const {
  const ItemPlane& k = items_.plane(id);
  const glm::dvec3 p = plane_.origin() + u * plane_.right() + v * plane_.up();
  const double denom = glm::dot(k.normal, plane_.forward());
  if (std::abs(denom) < 1e-12) return 1e300;
  return glm::dot(k.normal, k.point - p) / denom;
}

double SunBeam::deliver(RadiositySolver& interior) {
  const Mesh& mesh = items_.mesh();
  const double cell = plane_.cellSize();
  const double cell_flux = normal_illuminance_ * cell * cell;
  std::vector<glm::dvec3> flux(mesh.elements.size(), glm::dvec3(0));
  std::vector<uint32_t> cells(mesh.elements.size(), 0);
  auto litThrough = [&](uint32_t window_id, const glm::dvec3& q, double receiver_depth,
                        glm::dvec3& t) {
    if (!items_.isElement(window_id)) return false;
    const Element& w = mesh.elements[window_id - 1];
    if (!isTransition(w.role)) return false;
    const double cos_w = -glm::dot(w.normal, to_sun_);
    if (cos_w <= 0) return false;  // the sun is on the room's side of this transition
    if (depthOf(window_id, q.x, q.y) > receiver_depth) return false;
    t = optics_.transmittance(w, cos_w);
    return true;
  };
  for (size_t ti = 0; ti < plane_.tiles().size(); ++ti) {
    const ProjectionTile& tile = plane_.tiles()[ti];
    const auto& a = outside_[ti];
    const auto& b = inside_[ti];
    for (int r = 0; r < tile.height; ++r) {
      for (int c = 0; c < tile.width; ++c) {
        const size_t idx = size_t(r) * tile.width + c;
        const uint32_t j_id = b[idx];
        if (!items_.isElement(j_id)) continue;
        ++cells[j_id - 1];
        const Element& j = mesh.elements[j_id - 1];
        if (glm::dot(j.normal, to_sun_) <= 0 || !interior.receives(j_id - 1)) continue;
        const glm::dvec3 q(tile.u0 + (c + 0.5) * cell, tile.v0 + (r + 0.5) * cell, 0);
        glm::dvec3 t;
        if (litThrough(a[idx], q, depthOf(j_id, q.x, q.y), t)) flux[j_id - 1] += cell_flux * t;
      }
    }
  }
  // Hybrid step for elements too small for the cells: one ray through the centre.
  const uint32_t threshold =
      options_.hybrid.enabled ? uint32_t(options_.hybrid.threshold_cells) : 0;
  double small_cells = 0, small_rays = 0;
  std::vector<std::pair<uint32_t, glm::dvec3>> rays;
  double total = 0;
  for (uint32_t j = 0; j < mesh.elements.size(); ++j) {
    const Element& e = mesh.elements[j];
    if (!interior.receives(j)) continue;
    const double cos_j = glm::dot(e.normal, to_sun_);
    if (cos_j <= 0) continue;
    if (cells[j] >= threshold) {
      if (photopic(flux[j]) > 0) {
        interior.addIncident(j, flux[j]);
        total += photopic(flux[j]);
      }
      continue;
    }
    small_cells += photopic(flux[j]);
    const glm::dvec3 q = plane_.project(e.centroid);
    int tile, cell_index;
    if (!plane_.cellAt(q.x, q.y, tile, cell_index)) continue;
    const uint32_t seen = inside_[size_t(tile)][size_t(cell_index)];
    if (seen != 0 && seen != j + 1 && depthOf(seen, q.x, q.y) < q.z * (1 - 1e-6) - 1e-6) continue;
    glm::dvec3 t;
    if (!litThrough(outside_[size_t(tile)][size_t(cell_index)], q, q.z, t)) continue;
    const glm::dvec3 f = normal_illuminance_ * e.area * cos_j * t;
    small_rays += photopic(f);
    rays.emplace_back(j, f);
  }
  const double scale = small_rays > 0 && small_cells > 0 ? small_cells / small_rays : 1.0;
  for (const auto& [j, f] : rays) {
    interior.addIncident(j, f * scale);
    total += photopic(f * scale);
  }
  return total;
}

glm::dvec3 SunBeam::at(const glm::dvec3& p, const glm::dvec3& normal, bool outdoors) const {
  const double cos_p = glm::dot(normal, to_sun_);
  if (cos_p <= 0 || normal_illuminance_ <= 0) return glm::dvec3(0);
  const glm::dvec3 q = plane_.project(p);
  int tile, cell;
  if (!plane_.cellAt(q.x, q.y, tile, cell)) return glm::dvec3(0);
  const uint32_t first = outside_[size_t(tile)][size_t(cell)];
  const bool clear = first == 0 || depthOf(first, q.x, q.y) >= q.z;
  if (clear) return outdoors ? glm::dvec3(normal_illuminance_ * cos_p) : glm::dvec3(0);
  if (!items_.isElement(first)) return glm::dvec3(0);
  const Element& w = items_.mesh().elements[first - 1];
  const double cos_w = -glm::dot(w.normal, to_sun_);
  if (!isTransition(w.role) || cos_w <= 0) return glm::dvec3(0);
  // Through the transition: anything of the interior between it and the point shades it.
  const uint32_t inner = inside_[size_t(tile)][size_t(cell)];
  if (inner != 0 && depthOf(inner, q.x, q.y) < q.z - 1e-6) return glm::dvec3(0);
  return normal_illuminance_ * cos_p * optics_.transmittance(w, cos_w);
}

}  // namespace dayflux
