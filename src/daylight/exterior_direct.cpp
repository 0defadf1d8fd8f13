#include "daylight/exterior_direct.h"

#include <algorithm>
#include <cmath>

#include "daylight/projection_tiles.h"
#include "sky/tregenza.h"

namespace dayflux {

void projectDirectional(ItemScene& items, const glm::dvec3& to_source, double normal_illuminance,
                        RoleMask receivers, DrawSet draw, double cell_size,
                        const ProjectionOptions& options,
                        const std::function<void(uint32_t, double)>& deliver) {
  const Mesh& mesh = items.mesh();
  const glm::dvec3 source = glm::normalize(to_source);
  std::vector<glm::dvec3> points;
  std::vector<uint32_t> facing;
  glm::dvec3 lo(1e300), hi(-1e300);
  for (uint32_t j = 0; j < mesh.elements.size(); ++j) {
    const Element& e = mesh.elements[j];
    if (!((receivers >> uint32_t(e.role)) & 1u) || glm::dot(e.normal, source) <= 0) continue;
    facing.push_back(j);
    for (int k = 0; k < e.corners; ++k) {
      lo = glm::min(lo, mesh.corner(e, k));
      hi = glm::max(hi, mesh.corner(e, k));
    }
  }
  if (facing.empty()) return;
  for (int c = 0; c < 8; ++c) {
    points.push_back({c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z});
  }
  const ProjectionPlane plane(-source, items.boundsLow(), items.boundsHigh(), points, cell_size,
                              options.max_tile);
  std::vector<std::vector<uint32_t>> tile_ids(plane.tiles().size());
  std::vector<uint32_t> cells(mesh.elements.size(), 0);
  std::vector<int> receiver(mesh.elements.size(), -1);
  std::vector<std::vector<glm::dvec2>> outlines;
  for (uint32_t j : facing) {
    receiver[j] = int(outlines.size());
    const Element& e = mesh.elements[j];
    outlines.emplace_back();
    for (int k = 0; k < e.corners; ++k) {
      const glm::dvec3 q = plane.project(mesh.corner(e, k));
      outlines.back().push_back({q.x, q.y});
    }
  }
  FullLightCount full(plane, std::move(outlines));
  for (size_t t = 0; t < plane.tiles().size(); ++t) {
    const ProjectionTile& tile = plane.tiles()[t];
    items.renderParallel(plane.origin(), plane.right(), plane.up(), plane.forward(), tile.u0,
                         tile.u0 + tile.width * cell_size, tile.v0,
                         tile.v0 + tile.height * cell_size, plane.depth(), tile.width, tile.height,
                         draw, tile_ids[t]);
    for (size_t c = 0; c < tile_ids[t].size(); ++c) {
      const uint32_t id = tile_ids[t][c];
      if (!items.isElement(id)) continue;
      ++cells[id - 1];
      if (receiver[id - 1] >= 0) full.seen(size_t(receiver[id - 1]), int(t), int(c), true);
    }
  }
  // Is element j what the light meets first at point q on it?
  auto litAt = [&](uint32_t j, const glm::dvec3& point) {
    const glm::dvec3 q = plane.project(point);
    int tile, cell;
    if (!plane.cellAt(q.x, q.y, tile, cell)) return false;
    const uint32_t seen = tile_ids[size_t(tile)][size_t(cell)];
    if (seen == 0 || seen == j + 1) return true;
    const ItemPlane& k = items.plane(seen);
    const double denom = glm::dot(k.normal, plane.forward());
    if (std::abs(denom) < 1e-12) return true;
    const glm::dvec3 start = plane.origin() + q.x * plane.right() + q.y * plane.up();
    return glm::dot(k.normal, k.point - start) / denom >= q.z * (1 - 1e-6) - 1e-6;
  };
  const double cell_area = cell_size * cell_size;
  const double threshold = options.hybrid.enabled ? options.hybrid.threshold_cells : 0;
  for (uint32_t j : facing) {
    const Element& e = mesh.elements[j];
    const double projected = e.area * glm::dot(e.normal, source);
    if (full.full(size_t(receiver[j]))) {
      // In full light: the exact projected area, free of the cells' quantisation.
      deliver(j, normal_illuminance * projected);
    } else if (projected < threshold * cell_area) {
      // Too small for the cells (the hybrid step): all or nothing by the ray through its centre.
      if (litAt(j, e.centroid)) deliver(j, normal_illuminance * projected);
    } else if (cells[j] > 0) {
      // Partly shaded: the cells it covers.
      deliver(j, std::min(projected, cells[j] * cell_area) * normal_illuminance);
    }
  }
}

std::vector<std::pair<uint32_t, double>> projectedFlux(ItemScene& items, const glm::dvec3& to_source,
                                                       double normal_illuminance, RoleMask receivers, DrawSet draw,
                                                       double cell_size, const ProjectionOptions& options) {
  std::vector<std::pair<uint32_t, double>> flux;
  projectDirectional(items, to_source, normal_illuminance, receivers, draw, cell_size, options,
                     [&](uint32_t j, double f) { flux.emplace_back(j, f); });
  return flux;
}

size_t shineOnExterior(ItemWorkers& workers, const sky::DaylightConditions& daylight,
                       const Orientation& orientation, RadiositySolver& exterior,
                       const ProjectionOptions& options, Progress* progress) {
  const Mesh& mesh = workers.items(0).mesh();
  if (mesh.count(Role::Exterior) == 0 || !daylight.sky) return 0;
  const double cell = mesh.exterior_element_size / options.cells_per_element;
  // Everything occludes; only exterior elements receive. The interior and the transition
  // surfaces are drawn as their few original triangles.
  const DrawSet draw{roleBit(Role::Exterior),
                     roleBit(Role::Interior) | roleBit(Role::Window) | roleBit(Role::Opening)};
  const auto& patches = sky::tregenzaPatches();
  const auto luminance = sky::integratePatches(*daylight.sky, patches);
  struct Beam {
    glm::dvec3 to_source;  // scene frame, unit
    double normal_illuminance;
  };
  std::vector<Beam> beams;
  if (daylight.sun.up) beams.push_back({orientation.toScene(daylight.sun.direction()), daylight.sun.direct_normal});
  // Each patch shines as one beam along its luminance-weighted mean direction (see
  // PatchLuminance::vector), so planes that see a whole patch get exactly its light.
  for (size_t p = 0; p < patches.size(); ++p) {
    const double e = glm::length(luminance[p].vector);
    if (e > 0) beams.push_back({orientation.toScene(luminance[p].vector / e), e});
  }
  if (daylight.ground_luminance > 0) {
    // The virtual ground: an inverted dome of uniform luminance, the sky patches mirrored
    // below the horizon.
    const sky::Sky unit(std::shared_ptr<const sky::SkyModel>(sky::makeSkyModel("uniform", 0, 0)),
                        kPiValue);
    const auto solid = sky::integratePatches(unit, patches);
    for (size_t p = 0; p < patches.size(); ++p) {
      sky::Enu d = solid[p].vector;
      d.z = -d.z;
      beams.push_back({orientation.toScene(glm::normalize(d)), daylight.ground_luminance * glm::length(d)});
    }
  }
  if (progress) progress->begin("exterior direct (sun, 145 sky and 145 ground projections)", double(beams.size()));
  // Drawn on the workers; each beam's flux is delivered in beam order, so the sums do not
  // depend on the workers.
  workers.forEachInOrder(
      beams.size(), 8,
      [&](int k, size_t i) {
        return projectedFlux(workers.items(k), beams[i].to_source, beams[i].normal_illuminance,
                             roleBit(Role::Exterior), draw, cell, options);
      },
      [&](size_t, const std::vector<std::pair<uint32_t, double>>& beam) {
        for (const auto& [j, flux] : beam) exterior.addIncident(j, glm::dvec3(flux));
        return true;
      },
      [&](size_t done) {
        if (progress) progress->update(double(done));
      });
  if (progress) progress->end(std::to_string(beams.size()) + " projections");
  return beams.size();
}

}  // namespace dayflux
