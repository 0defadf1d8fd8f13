#include "viewer/teach/hemicube_probe.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace dayflux::viewer {

HemicubeProbe probeHemicube(ItemScene& items, RadiositySolver& solver, DrawSet draw,
                            RoleMask receivers, const glm::dvec3& point, const glm::dvec3& normal) {
  HemicubeProbe p;
  const HemicubeLayout& layout = solver.layout();
  const Mesh& mesh = items.mesh();
  p.point = point;
  p.frame = Frame::fromNormal(normal);
  p.eye = point + items.eyeOffset() * p.frame.n;
  items.renderHemicube(layout, p.eye, p.frame, draw, p.ids);
  std::map<uint32_t, double> shares;
  for (size_t c = 0; c < p.ids.size(); ++c) {
    const uint32_t id = p.ids[c];
    const double dff = layout.deltaFormFactor(c);
    if (id == 0) {
      p.empty += dff;
      ++p.cell_count[1];
      continue;
    }
    const Role role = items.roleOf(id);
    if (isTransition(role)) {
      p.transitions += dff;
      ++p.cell_count[2];
      continue;
    }
    // A receiver counts when it is an element of a receiving role seen from its front: the
    // integrator's rule (the back of a single-sided surface absorbs; proxies never receive).
    bool receives = items.isElement(id) && ((receivers >> uint32_t(role)) & 1u);
    if (receives) {
      const Element& e = mesh.elements[id - 1];
      receives = glm::dot(e.normal, p.eye - e.centroid) > 0;
    }
    if (!receives) {
      p.occluders += dff;
      ++p.cell_count[3];
      continue;
    }
    shares[id - 1] += dff;
    ++p.cell_count[0];
  }
  p.cells.assign(shares.begin(), shares.end());
  for (const auto& [j, f] : p.cells) p.cells_total += f;
  p.row = solver.formFactorsFrom(point, p.frame);
  std::sort(p.row.begin(), p.row.end(),
            [](const HemicubeShare& a, const HemicubeShare& b) { return a.element < b.element; });
  for (const auto& s : p.row) p.row_total += s.value.x;
  return p;
}

int crossCell(const HemicubeLayout& layout, double u, double v) {
  const double au = std::abs(u), av = std::abs(v);
  if (au > 2 || av > 2 || (au > 1 && av > 1)) return -1;
  glm::dvec3 d;
  if (au <= 1 && av <= 1) {
    d = {u, v, 1};
  } else if (au > 1) {
    d = {u > 0 ? 1.0 : -1.0, v, 2 - au};
  } else {
    d = {u, v > 0 ? 1.0 : -1.0, 2 - av};
  }
  return layout.cellOf(glm::normalize(d));
}

Rgb8 itemColour(const ItemScene& items, uint32_t id, RoleMask receivers, uint32_t highlight) {
  if (id == 0) return {0, 0, 0};
  if (id == highlight) return {255, 255, 255};
  const Role role = items.roleOf(id);
  if (isTransition(role)) return {150, 200, 240};
  if (!items.isElement(id) || !((receivers >> uint32_t(role)) & 1u)) return {70, 70, 70};
  // A hue per surface (a hash of its index), and each element a little lighter or darker than
  // its neighbours, so surfaces read as wholes and their element grids still show.
  const Mesh& mesh = items.mesh();
  const uint32_t element = id - 1;
  uint32_t h = (mesh.elements[element].surface + 1) * 2654435761u;
  h ^= h >> 15;
  h *= 2246822519u;
  h ^= h >> 13;
  uint32_t k = id * 2246822519u;
  k ^= k >> 13;
  const double shade = 0.8 + 0.4 * double(k & 0xFF) / 255.0;
  auto channel = [&](uint32_t bits) {
    return uint8_t(std::clamp((60.0 + double(bits & 0xFF) * 150.0 / 255.0) * shade, 0.0, 255.0));
  };
  return {channel(h), channel(h >> 8), channel(h >> 16)};
}

namespace {
template <class Colour>
RgbaImage unfolded(const HemicubeLayout& layout, int size, Colour colour) {
  RgbaImage image;
  image.width = image.height = size;
  image.rgba.assign(size_t(size) * size * 4, 0);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const double u = (x + 0.5) / size * 4 - 2, v = 2 - (y + 0.5) / size * 4;
      const int cell = crossCell(layout, u, v);
      uint8_t* p = &image.rgba[(size_t(y) * size + x) * 4];
      if (cell < 0) continue;  // transparent outside the cross
      const Rgb8 c = colour(size_t(cell));
      p[0] = c.r;
      p[1] = c.g;
      p[2] = c.b;
      p[3] = 255;
    }
  }
  return image;
}
}  // namespace

RgbaImage unfoldedItemBuffer(const HemicubeLayout& layout, const std::vector<uint32_t>& ids,
                             const ItemScene& items, RoleMask receivers, uint32_t highlight, int size) {
  return unfolded(layout, size, [&](size_t cell) { return itemColour(items, ids[cell], receivers, highlight); });
}

RgbaImage unfoldedDeltaFormFactors(const HemicubeLayout& layout, int size) {
  const auto& dff = layout.deltaFormFactors();
  const double top = *std::max_element(dff.begin(), dff.end());
  return unfolded(layout, size, [&](size_t cell) { return colourMap(dff[cell] / top); });
}

}  // namespace dayflux::viewer
