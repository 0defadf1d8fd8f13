#include "viewer/teach/projection_probe.h"

#include <algorithm>
#include <cmath>

#include "viewer/teach/hemicube_probe.h"

namespace dayflux::viewer {

ProjectionProbe probeProjection(ItemScene& items, const std::string& what, const glm::dvec3& to_source,
                                double normal_illuminance, double cell, const ProjectionOptions& options,
                                int display_size) {
  ProjectionProbe p;
  p.what = what;
  p.to_source = glm::normalize(to_source);
  p.normal_illuminance = normal_illuminance;
  p.cell = cell;
  const Mesh& mesh = items.mesh();
  const RoleMask receivers = roleBit(Role::Exterior);
  const DrawSet draw{roleBit(Role::Exterior), roleBit(Role::Interior) | roleBit(Role::Window) | roleBit(Role::Opening)};
  p.irradiance.assign(mesh.elements.size(), -1.0f);
  // The receivers and the plane exactly as projectDirectional finds them.
  glm::dvec3 lo(1e300), hi(-1e300);
  bool any = false;
  for (uint32_t j = 0; j < mesh.elements.size(); ++j) {
    const Element& e = mesh.elements[j];
    if (e.role != Role::Exterior) continue;
    p.irradiance[j] = 0;
    if (glm::dot(e.normal, p.to_source) <= 0) continue;
    any = true;
    for (int k = 0; k < e.corners; ++k) {
      lo = glm::min(lo, mesh.corner(e, k));
      hi = glm::max(hi, mesh.corner(e, k));
    }
  }
  if (!any) return p;
  std::vector<glm::dvec3> points;
  for (int c = 0; c < 8; ++c) points.push_back({c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z});
  const ProjectionPlane plane(-p.to_source, items.boundsLow(), items.boundsHigh(), points, cell, options.max_tile);
  p.origin = plane.origin();
  p.right = plane.right();
  p.up = plane.up();
  p.forward = plane.forward();
  p.depth = plane.depth();
  p.tiles = plane.tiles().size();
  p.u0 = p.v0 = 1e300;
  p.u1 = p.v1 = -1e300;
  for (const ProjectionTile& t : plane.tiles()) {
    p.u0 = std::min(p.u0, t.u0);
    p.v0 = std::min(p.v0, t.v0);
    p.u1 = std::max(p.u1, t.u0 + t.width * cell);
    p.v1 = std::max(p.v1, t.v0 + t.height * cell);
    p.solver_cells += size_t(t.width) * size_t(t.height);
  }
  const double aspect = (p.u1 - p.u0) / std::max(1e-9, p.v1 - p.v0);
  p.width = aspect >= 1 ? display_size : std::max(1, int(std::lround(display_size * aspect)));
  p.height = aspect >= 1 ? std::max(1, int(std::lround(display_size / aspect))) : display_size;
  items.renderParallel(p.origin, p.right, p.up, p.forward, p.u0, p.u1, p.v0, p.v1, p.depth, p.width,
                       p.height, draw, p.ids);
  projectDirectional(items, p.to_source, normal_illuminance, receivers, draw, cell, options,
                     [&](uint32_t j, double flux) {
                       p.irradiance[j] += float(flux / mesh.elements[j].area);
                     });
  for (uint32_t j = 0; j < mesh.elements.size(); ++j) p.lit += p.irradiance[j] > 0;
  return p;
}

RgbaImage projectionPicture(const ProjectionProbe& p, const ItemScene& items) {
  RgbaImage image;
  image.width = p.width;
  image.height = p.height;
  image.rgba.assign(size_t(p.width) * p.height * 4, 255);
  for (int y = 0; y < p.height; ++y) {
    for (int x = 0; x < p.width; ++x) {
      const uint32_t id = p.ids[size_t(p.height - 1 - y) * p.width + x];
      const Rgb8 c = itemColour(items, id, roleBit(Role::Exterior), 0);
      uint8_t* q = &image.rgba[(size_t(y) * p.width + x) * 4];
      q[0] = c.r;
      q[1] = c.g;
      q[2] = c.b;
    }
  }
  return image;
}

}  // namespace dayflux::viewer
