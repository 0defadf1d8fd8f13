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

}  // namespace dayflux
