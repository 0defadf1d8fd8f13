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

// Probe points of an element: its centre and points 95 % of the way to each corner.
int probesOf(const Mesh& mesh, const Element& e, glm::dvec3 out[5]) {
  out[0] = e.centroid;
  for (int k = 0; k < e.corners; ++k) out[1 + k] = e.centroid + 0.95 * (mesh.corner(e, k) - e.centroid);
  return 1 + e.corners;
}
}  // namespace

SunBeam::SunBeam(ItemScene& items, TransitionOptics& optics, const glm::dvec3& to_sun,
                 double normal_illuminance, const std::vector<glm::dvec3>& points,
                 const ProjectionOptions& options, RoleMask receiver_roles)
    : to_sun_(glm::normalize(to_sun)), normal_illuminance_(normal_illuminance) {
  const Mesh& mesh = items.mesh();
  const double cell = mesh.element_size / (2 * options.cells_per_element);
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

  // Receivers and their probes; each probe (and each point) is settled by the tile it falls in.
  std::vector<int> receiver_index(mesh.elements.size(), -1);
  struct Probe {
    uint32_t receiver;
    glm::dvec3 q;  // plane coordinates and depth
    int tile, cell;
  };
  std::vector<Probe> probes;
  for (uint32_t j = 0; j < mesh.elements.size(); ++j) {
    const Element& e = mesh.elements[j];
    if (!((receiver_roles >> uint32_t(e.role)) & 1u) || glm::dot(e.normal, to_sun_) <= 0) continue;
    receiver_index[j] = int(receivers_.size());
    glm::dvec3 pts[5];
    const int n = probesOf(mesh, e, pts);
    for (int k = 0; k < n; ++k) {
      Probe p{uint32_t(receivers_.size()), plane.project(pts[k]), -1, -1};
      plane.cellAt(p.q.x, p.q.y, p.tile, p.cell);
      probes.push_back(p);
    }
    receivers_.push_back(j);
  }
  element_flux_.assign(receivers_.size(), glm::dvec3(0));
  std::vector<glm::dvec3> cell_flux(receivers_.size(), glm::dvec3(0));
  std::vector<uint8_t> probe_lit(probes.size(), 0);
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
        const glm::dvec3 q(tile.u0 + (c + 0.5) * cell, tile.v0 + (r + 0.5) * cell, 0);
        glm::dvec3 t;
        if (through(a[idx], q, depthOf(id, q), t)) cell_flux[size_t(receiver_index[id - 1])] += beam_flux * t;
      }
    }
    // Probes of receivers falling in this tile.
    for (size_t k = 0; k < probes.size(); ++k) {
      const Probe& p = probes[k];
      if (p.tile != int(ti)) continue;
      const uint32_t j = receivers_[p.receiver];
      const uint32_t seen = b[size_t(p.cell)];
      if (seen != 0 && seen != j + 1 && depthOf(seen, p.q) < p.q.z * (1 - 1e-6) - 1e-6) continue;
      glm::dvec3 t;
      if (!through(a[size_t(p.cell)], p.q, p.q.z, t)) continue;
      probe_lit[k] = 1;
      if (glm::length(mesh.elements[j].centroid - (plane.origin() + p.q.x * plane.right() +
                                                    p.q.y * plane.up() + p.q.z * plane.forward())) < 1e-9) {
        centre_t[p.receiver] = t;
      }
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

  // Per element: in full sun (every probe lit) the exact beam on its projected area; too small
  // for the cells, its centre's ray decides; partly lit, the cells count.
  const double threshold = options.hybrid.enabled ? options.hybrid.threshold_cells : 0;
  size_t k = 0;
  for (size_t r = 0; r < receivers_.size(); ++r) {
    const Element& e = mesh.elements[receivers_[r]];
    const int n = 1 + e.corners;
    bool all = true;
    for (int i = 0; i < n; ++i) all = all && probe_lit[k + size_t(i)];
    const bool centre = probe_lit[k];
    k += size_t(n);
    const double projected = e.area * glm::dot(e.normal, to_sun_);
    const bool small = projected < threshold * cell * cell;
    if (all || (small && centre)) {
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
