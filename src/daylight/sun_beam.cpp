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

double beamCellSize(const Mesh& mesh, const ProjectionOptions& options) {
  // A twentieth of an element; finer where the room holds something thinner than three such
  // cells (a mullion, a glazing bar, a blind's slat), so its shadow is drawn at all and its
  // width to within a sixth, down to a quarter of the usual cell.
  const double usual = mesh.element_size / (2 * options.cells_per_element);
  double thinnest = 1e300;
  for (const Patch& p : mesh.patches) {
    if (mesh.elements[p.first_element].role == Role::Interior) thinnest = std::min(thinnest, leastWidth(p));
  }
  return std::min(usual, std::max(thinnest / 3, usual / 4));
}

SunBeam::SunBeam(ItemScene& items, TransitionOptics& optics, const glm::dvec3& to_sun,
                 double normal_illuminance, const std::vector<glm::dvec3>& points,
                 const ProjectionOptions& options, RoleMask receiver_roles)
    : to_sun_(glm::normalize(to_sun)), normal_illuminance_(normal_illuminance) {
  const Mesh& mesh = items.mesh();
  cell_ = beamCellSize(mesh, options);
  const double cell = cell_;
  const ProjectionPlane plane(-to_sun_, items.boundsLow(), items.boundsHigh(),
                              beamPoints(mesh, points), cell, options.max_tile);
  auto depthOf = [&](uint32_t id, const glm::dvec3& q) {
    const ItemPlane& k = items.plane(id);
    const glm::dvec3 p = plane.origin() + q.x * plane.right() + q.y * plane.up();
    const double denom = glm::dot(k.normal, plane.forward());
    if (std::abs(denom) < 1e-12) return 1e300;
    return glm::dot(k.normal, k.point - p) / denom;
  };
  // The transmittance of a transition element the sun meets from outside, before `depth`.
  auto through = [&](uint32_t id, const glm::dvec3& q, double depth, glm::dvec3& t) {
    if (!items.isElement(id)) return false;
    const Element& w = mesh.elements[id - 1];
    if (!isTransition(w.role)) return false;
    const double cos_w = -glm::dot(w.normal, to_sun_);
    if (cos_w <= 0) return false;  // the sun is on the room's side of this transition
    if (depthOf(id, q) > depth) return false;
    t = optics.transmittance(w, cos_w);
    return true;
  };

  // Receivers, their outlines on the plane and the probe at each one's centre (settled by the
  // tile it falls in, as each point is).
  std::vector<int> receiver_index(mesh.elements.size(), -1);
  struct Probe {
    uint32_t receiver;
    glm::dvec3 q;  // plane coordinates and depth
    int tile, cell;
  };
  std::vector<Probe> probes;
  std::vector<std::vector<glm::dvec2>> outlines;
  for (uint32_t j = 0; j < mesh.elements.size(); ++j) {
    const Element& e = mesh.elements[j];
    if (!((receiver_roles >> uint32_t(e.role)) & 1u) || glm::dot(e.normal, to_sun_) <= 0) continue;
    receiver_index[j] = int(receivers_.size());
    Probe p{uint32_t(receivers_.size()), plane.project(e.centroid), -1, -1};
    plane.cellAt(p.q.x, p.q.y, p.tile, p.cell);
    probes.push_back(p);
    outlines.emplace_back();
    for (int k = 0; k < e.corners; ++k) {
      const glm::dvec3 q = plane.project(mesh.corner(e, k));
      outlines.back().push_back({q.x, q.y});
    }
    receivers_.push_back(j);
  }
  FullLightCount full(plane, std::move(outlines));
  element_flux_.assign(receivers_.size(), glm::dvec3(0));
  std::vector<glm::dvec3> cell_flux(receivers_.size(), glm::dvec3(0));
  std::vector<uint8_t> centre_lit(receivers_.size(), 0);
  std::vector<glm::dvec3> centre_t(receivers_.size(), glm::dvec3(0));
  struct PointProbe {
    PointKey key;
    glm::dvec3 q;
    int tile, cell;
  };
  std::vector<PointProbe> point_probes;
  for (const auto& p : points) {
    PointProbe pp{{p.x, p.y, p.z}, plane.project(p), -1, -1};
    plane.cellAt(pp.q.x, pp.q.y, pp.tile, pp.cell);
    point_probes.push_back(pp);
    points_[pp.key] = PointSun{};
  }

  const DrawSet outside{roleBit(Role::Window) | roleBit(Role::Opening),
                        roleBit(Role::Interior) | roleBit(Role::Exterior)};
  const DrawSet inside{roleBit(Role::Interior), 0};
  std::vector<uint32_t> a, b;
  const double beam_flux = normal_illuminance_ * cell * cell;
  for (size_t ti = 0; ti < plane.tiles().size(); ++ti) {
    const ProjectionTile& tile = plane.tiles()[ti];
    const double u1 = tile.u0 + tile.width * cell, v1 = tile.v0 + tile.height * cell;
    items.renderParallel(plane.origin(), plane.right(), plane.up(), plane.forward(), tile.u0, u1,
                         tile.v0, v1, plane.depth(), tile.width, tile.height, outside, a);
    items.renderParallel(plane.origin(), plane.right(), plane.up(), plane.forward(), tile.u0, u1,
                         tile.v0, v1, plane.depth(), tile.width, tile.height, inside, b);
    projections_ += 2;
    // Cells: the beam through the transition onto the interior element behind it.
    for (int r = 0; r < tile.height; ++r) {
      for (int c = 0; c < tile.width; ++c) {
        const size_t idx = size_t(r) * tile.width + c;
        const uint32_t id = b[idx];
        if (!items.isElement(id) || receiver_index[id - 1] < 0) continue;
        const size_t rec = size_t(receiver_index[id - 1]);
        const glm::dvec3 q(tile.u0 + (c + 0.5) * cell, tile.v0 + (r + 0.5) * cell, 0);
        glm::dvec3 t;
        const bool lit = through(a[idx], q, depthOf(id, q), t);
        if (lit) cell_flux[rec] += beam_flux * t;
        full.seen(rec, int(ti), int(idx), lit);
      }
    }
    // Centre probes of receivers falling in this tile.
    for (const Probe& p : probes) {
      if (p.tile != int(ti)) continue;
      const uint32_t j = receivers_[p.receiver];
      const uint32_t seen = b[size_t(p.cell)];
      if (seen != 0 && seen != j + 1 && depthOf(seen, p.q) < p.q.z * (1 - 1e-6) - 1e-6) continue;
      glm::dvec3 t;
      if (!through(a[size_t(p.cell)], p.q, p.q.z, t)) continue;
      centre_lit[p.receiver] = 1;
      centre_t[p.receiver] = t;
    }
    // Sensor points in this tile.
    for (const PointProbe& pp : point_probes) {
      if (pp.tile != int(ti)) continue;
      PointSun& s = points_[pp.key];
      const uint32_t first = a[size_t(pp.cell)];
      s.clear = first == 0 || depthOf(first, pp.q) >= pp.q.z;
      glm::dvec3 t;
      if (!s.clear && through(first, pp.q, pp.q.z, t)) {
        // Through the transition: anything of the interior between it and the point shades it.
        const uint32_t inner = b[size_t(pp.cell)];
        if (inner == 0 || depthOf(inner, pp.q) >= pp.q.z - 1e-6) s.through = t;
      }
    }
  }

  // Per element: in full sun (every cell inside its outline lit) the exact beam on its projected
  // area; too small for the cells, its centre's ray decides; partly lit, the cells count.
  const double threshold = options.hybrid.enabled ? options.hybrid.threshold_cells : 0;
  for (size_t r = 0; r < receivers_.size(); ++r) {
    const Element& e = mesh.elements[receivers_[r]];
    const double projected = e.area * glm::dot(e.normal, to_sun_);
    const bool small = projected < threshold * cell * cell;
    if ((full.full(r) && centre_lit[r]) || (small && centre_lit[r])) {
      element_flux_[r] = normal_illuminance_ * projected * centre_t[r];
    } else if (!small) {
      element_flux_[r] = cell_flux[r];
    }
  }
}

double SunBeam::deliver(RadiositySolver& interior) const {
  double total = 0;
  for (size_t r = 0; r < receivers_.size(); ++r) {
    const double f = photopic(element_flux_[r]);
    if (f <= 0) continue;
    interior.addIncident(receivers_[r], element_flux_[r]);
    total += f;
  }
  return total;
}

glm::dvec3 SunBeam::at(const glm::dvec3& p, const glm::dvec3& normal, bool outdoors) const {
  const double cos_p = glm::dot(normal, to_sun_);
  if (cos_p <= 0 || normal_illuminance_ <= 0) return glm::dvec3(0);
  const auto it = points_.find(PointKey{p.x, p.y, p.z});
  if (it == points_.end()) return glm::dvec3(0);
  if (it->second.clear) return outdoors ? glm::dvec3(normal_illuminance_ * cos_p) : glm::dvec3(0);
  return normal_illuminance_ * cos_p * it->second.through;
}

}  // namespace dayflux
