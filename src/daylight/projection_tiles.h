#pragma once
// Parallel projection planes for a directional source (the sun, a sky or ground patch): a plane
// normal to the direction the light travels, placed in front of the whole scene, divided into
// square cells and, where the receivers' extent needs more cells than one framebuffer should
// hold, into tiles, so memory stays bounded however large the site is.
#include <vector>

#include <glm/glm.hpp>

namespace dayflux {

struct ProjectionTile {
  double u0 = 0, v0 = 0;  // lower-left corner of the tile in plane coordinates
  int width = 0, height = 0;
};

class ProjectionPlane {
 public:
  // `travel`: unit direction the light travels. `scene_lo/hi`: bounds of everything that can
  // occlude (fixes the depth range). `receivers`: points that must be covered laterally.
  ProjectionPlane(const glm::dvec3& travel, const glm::dvec3& scene_lo, const glm::dvec3& scene_hi,
                  const std::vector<glm::dvec3>& receivers, double cell_size, int max_tile);

  const glm::dvec3& origin() const { return origin_; }
  const glm::dvec3& right() const { return right_; }
  const glm::dvec3& up() const { return up_; }
  const glm::dvec3& forward() const { return forward_; }
  double depth() const { return depth_; }
  double cellSize() const { return cell_; }
  const std::vector<ProjectionTile>& tiles() const { return tiles_; }

  // Plane coordinates (u, v) and depth t (distance along the light from the plane) of a point.
  glm::dvec3 project(const glm::dvec3& p) const {
    const glm::dvec3 d = p - origin_;
    return {glm::dot(d, right_), glm::dot(d, up_), glm::dot(d, forward_)};
  }
  // Tile and cell (row-major from the bottom) holding plane coordinates (u, v); false if none.
  bool cellAt(double u, double v, int& tile, int& cell) const;
  // Plane coordinates of the centre of cell `cell` of tile `tile`.
  glm::dvec2 cellCentre(int tile, int cell) const;

 private:
  glm::dvec3 origin_, right_, up_, forward_;
  double depth_ = 1, cell_ = 1;
  double u_lo_ = 0, v_lo_ = 0;
  int tiles_x_ = 1, tiles_y_ = 1, max_tile_ = 1, cols_ = 1, rows_ = 1;
  std::vector<ProjectionTile> tiles_;
};

// Whether each receiver is in full light: every cell whose centre lies inside its projected
// outline (by more than a sixty-fourth of a cell, so the rasteriser's edge rule cannot matter)
// must show it lit. A few probe rays missed an occluder between them: a blind's slats, a
// mullion's shadow. Cells are counted tile by tile as they are read.
class FullLightCount {
 public:
  // `outlines`: per receiver, its corners (3 or 4, in order) projected onto the plane.
  FullLightCount(const ProjectionPlane& plane, std::vector<std::vector<glm::dvec2>> outlines);
  // Cell `cell` of tile `tile` shows receiver r, lit or not.
  void seen(size_t r, int tile, int cell, bool lit);
  // Every inner cell of receiver r was seen lit (and it has some).
  bool full(size_t r) const { return inner_[r] > 0 && lit_inner_[r] == inner_[r]; }

 private:
  bool inside(size_t r, const glm::dvec2& q) const;
  // Per receiver, its edges as inward unit normals and offsets (n . q - offset is the distance
  // inside that edge): the test runs for every cell read, so the square roots are taken once.
  struct Edge {
    glm::dvec2 n{0};
    double offset = 0;
  };
  const ProjectionPlane& plane_;
  std::vector<std::vector<glm::dvec2>> outlines_;
  std::vector<std::vector<Edge>> edges_;
  std::vector<uint32_t> inner_, lit_inner_;
  std::vector<uint8_t> dark_;
};

}  // namespace dayflux
