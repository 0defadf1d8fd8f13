#include "daylight/projection_tiles.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/math.h"

namespace dayflux {

ProjectionPlane::ProjectionPlane(const glm::dvec3& travel, const glm::dvec3& scene_lo,
                                 const glm::dvec3& scene_hi,
                                 const std::vector<glm::dvec3>& receivers, double cell_size,
                                 int max_tile)
    : forward_(glm::normalize(travel)), cell_(cell_size), max_tile_(max_tile) {
  DAYFLUX_CHECK_GT(cell_size, 0.0);
  const Frame f = Frame::fromNormal(forward_);
  right_ = f.t1;
  up_ = f.t2;
  // right x up = forward here, but the camera convention wants right x up = -forward: flip up.
  up_ = -up_;
  const glm::dvec3 centre = 0.5 * (scene_lo + scene_hi);
  const double radius = 0.5 * glm::length(scene_hi - scene_lo) + 1.0;
  origin_ = centre - forward_ * radius;
  depth_ = 2 * radius;
  double ulo = 1e300, uhi = -1e300, vlo = 1e300, vhi = -1e300;
  for (const auto& p : receivers) {
    const glm::dvec3 q = project(p);
    ulo = std::min(ulo, q.x);
    uhi = std::max(uhi, q.x);
    vlo = std::min(vlo, q.y);
    vhi = std::max(vhi, q.y);
  }
  if (receivers.empty()) ulo = uhi = vlo = vhi = 0;
  // One cell of margin on each side so receivers on the boundary are fully inside.
  u_lo_ = ulo - cell_;
  v_lo_ = vlo - cell_;
  cols_ = std::max(1, int(std::ceil((uhi - ulo) / cell_)) + 2);
  rows_ = std::max(1, int(std::ceil((vhi - vlo) / cell_)) + 2);
  if (double(cols_) * rows_ > 4e9) throw InternalError("projection plane of too many cells");
  tiles_x_ = (cols_ + max_tile - 1) / max_tile;
  tiles_y_ = (rows_ + max_tile - 1) / max_tile;
  for (int ty = 0; ty < tiles_y_; ++ty) {
    for (int tx = 0; tx < tiles_x_; ++tx) {
      ProjectionTile t;
      t.u0 = u_lo_ + double(tx) * max_tile * cell_;
      t.v0 = v_lo_ + double(ty) * max_tile * cell_;
      t.width = std::min(max_tile, cols_ - tx * max_tile);
      t.height = std::min(max_tile, rows_ - ty * max_tile);
      tiles_.push_back(t);
    }
  }
}

bool ProjectionPlane::cellAt(double u, double v, int& tile, int& cell) const {
  const double fc = std::floor((u - u_lo_) / cell_), fr = std::floor((v - v_lo_) / cell_);
  if (fc < 0 || fr < 0 || fc >= cols_ || fr >= rows_) return false;
  const int c = int(fc), r = int(fr);
  const int tx = c / max_tile_, ty = r / max_tile_;
  tile = ty * tiles_x_ + tx;
  const ProjectionTile& t = tiles_[size_t(tile)];
  cell = (r - ty * max_tile_) * t.width + (c - tx * max_tile_);
  return true;
}

glm::dvec2 ProjectionPlane::cellCentre(int tile, int cell) const {
  const ProjectionTile& t = tiles_[size_t(tile)];
  return {t.u0 + (cell % t.width + 0.5) * cell_, t.v0 + (cell / t.width + 0.5) * cell_};
}

namespace {
constexpr double kInnerMargin = 1.0 / 64;  // of a cell
}  // namespace

FullLightCount::FullLightCount(const ProjectionPlane& plane,
                               std::vector<std::vector<glm::dvec2>> outlines)
    : plane_(plane),
      outlines_(std::move(outlines)),
      inner_(outlines_.size(), 0),
      lit_inner_(outlines_.size(), 0),
      dark_(outlines_.size(), 0) {
  edges_.resize(outlines_.size());
  for (size_t r = 0; r < outlines_.size(); ++r) {
    const auto& o = outlines_[r];
    // The winding, from the signed area: the inward side of each edge is to its left when the
    // outline runs counter-clockwise.
    double area = 0;
    for (size_t e = 0; e < o.size(); ++e) {
      const glm::dvec2 &a = o[e], &b = o[(e + 1) % o.size()];
      area += a.x * b.y - a.y * b.x;
    }
    const double sign = area > 0 ? 1.0 : -1.0;
    for (size_t e = 0; e < o.size(); ++e) {
      const glm::dvec2 d = o[(e + 1) % o.size()] - o[e];
      const double len = glm::length(d);
      if (len <= 0) continue;
      const glm::dvec2 n = sign * glm::dvec2(-d.y, d.x) / len;
      edges_[r].push_back({n, glm::dot(n, o[e])});
    }
  }
  // How many cell centres lie inside each outline: a scan over the rows it spans.
  const double c = plane.cellSize(), m = kInnerMargin * c;
  for (size_t r = 0; r < outlines_.size(); ++r) {
    const auto& o = outlines_[r];
    double v_lo = 1e300, v_hi = -1e300;
    for (const auto& q : o) {
      v_lo = std::min(v_lo, q.y);
      v_hi = std::max(v_hi, q.y);
    }
    // Cell centres sit at origin + (k + 0.5) c in the plane's grid; any tile's corner is on it.
    const double v0 = plane.tiles().empty() ? 0.0 : plane.tiles()[0].v0;
    const double u0 = plane.tiles().empty() ? 0.0 : plane.tiles()[0].u0;
    for (long k = long(std::ceil((v_lo + m - v0) / c - 0.5)); v0 + (k + 0.5) * c < v_hi - m; ++k) {
      const double v = v0 + (k + 0.5) * c;
      double u_lo = 1e300, u_hi = -1e300;
      for (size_t e = 0; e < o.size(); ++e) {
        const glm::dvec2 &a = o[e], &b = o[(e + 1) % o.size()];
        if ((a.y - v) * (b.y - v) > 0 || a.y == b.y) continue;
        const double u = a.x + (v - a.y) / (b.y - a.y) * (b.x - a.x);
        u_lo = std::min(u_lo, u);
        u_hi = std::max(u_hi, u);
      }
      if (u_lo > u_hi) continue;
      // The outline is convex (an element's parallelogram or triangle, projected), so the cells
      // of the row inside it by the margin are one run: found from both ends, not cell by cell.
      auto before_end = [&](long j) { return u0 + (j + 0.5) * c < u_hi - m; };
      const long first_candidate = long(std::ceil((u_lo + m - u0) / c - 0.5));
      long first = first_candidate, last = long(std::ceil((u_hi - m - u0) / c - 0.5)) - 1;
      while (before_end(last + 1)) ++last;  // the scan's own end test decides, not the estimate
      while (last >= first_candidate && !before_end(last)) --last;
      auto in = [&](long j) { return inside(r, {u0 + (j + 0.5) * c, v}); };
      while (first <= last && !in(first)) ++first;
      while (last >= first && !in(last)) --last;
      if (first <= last) inner_[r] += uint32_t(last - first + 1);
    }
  }
}

bool FullLightCount::inside(size_t r, const glm::dvec2& q) const {
  // Inside a convex outline by the margin: that far inside every edge.
  const double m = kInnerMargin * plane_.cellSize();
  for (const Edge& e : edges_[r]) {
    if (glm::dot(e.n, q) - e.offset < m) return false;
  }
  return !edges_[r].empty();
}

void FullLightCount::seen(size_t r, int tile, int cell, bool lit) {
  if (dark_[r] || inner_[r] == 0) return;
  if (!inside(r, plane_.cellCentre(tile, cell))) return;
  if (lit) {
    ++lit_inner_[r];
  } else {
    dark_[r] = 1;
  }
}

}  // namespace dayflux
