#pragma once
// The hemicube: one full face and four half faces around a point, N x N cells on the full face.
// All five are packed into one N x 3N item buffer (full face in rows 0..N-1, then the four half
// faces of N/2 rows each) so a hemicube is drawn and read back in one go. Each cell's delta form
// factor is the exact form factor from the differential area at the centre to the cell (the
// closed forms for a differential element to a parallel and to a perpendicular rectangle), not
// the value at the cell centre, so the cells of a face sum to the face's exact share.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/math.h"
#include "gl/item_buffer.h"

namespace dayflux {

// A rectangle of cells on one face of a hemicube (rows counted from the face's first row).
struct CellBox {
  int face = 0, col0 = 0, row0 = 0, cols = 0, rows = 0;
};

class HemicubeLayout {
 public:
  explicit HemicubeLayout(int resolution);

  int resolution() const { return n_; }
  int width() const { return n_; }
  int height() const { return 3 * n_; }
  size_t cellCount() const { return delta_ff_.size(); }
  double deltaFormFactor(size_t cell) const { return delta_ff_[cell]; }
  const std::vector<double>& deltaFormFactors() const { return delta_ff_; }
  // Unit direction through the cell centre in the hemicube's local frame (z along the normal).
  const glm::dvec3& localDirection(size_t cell) const { return direction_[cell]; }
  // The cell seen in local direction d (d.z >= 0), or -1 when d is below the horizon.
  int cellOf(const glm::dvec3& d) const;
  // Which of the k x k fine cells of its cell direction d falls in (0..k*k-1, row by row), as
  // RefinedCells orders them.
  int subCellOf(const glm::dvec3& d, int k) const;
  // The cell whose direction is this cell's mirrored in the local t1 axis: (-x, y, z). With the
  // outward frame (t1, -t2, -n), a cell of the inward hemicube at (x, y, z) looks along the
  // reverse of the outward cell at (-x, y, z): the window's "reversed" hemicube.
  size_t mirroredCell(size_t cell) const { return mirror_[cell]; }

  // The cells whose centre directions pass through the convex planar polygon `local` (corners in
  // the hemicube's local frame, relative to its eye; below the horizon there are no cells), at
  // least `margin` cells inside its outline: what the polygon covers in the item buffer, without the cells a
  // rasteriser's edge rule could give either way. Appended to `cells`.
  void cellsInside(const glm::dvec3* local, int count, double margin,
                   std::vector<uint32_t>& cells) const;

  // The five views of a hemicube at `eye` with local axes `frame`.
  std::vector<gl::View> views(const glm::dvec3& eye, const Frame& frame, double near) const;

  // Refinement: a box of cells drawn `k` times finer in each direction. The bounds (u0, v0, u1,
  // v1) on face f of the convex polygon `local` where it lies in front of that face, clipped to
  // the face (false if it misses it); the box of cells covering such bounds; the view that
  // draws a box k times finer into the framebuffer at (x, y); fine cell (i, j) of a box
  // (0 <= i < k cols, 0 <= j < k rows): its local direction and the coarse cell it lies in.
  bool projectedBounds(int f, const glm::dvec3* local, int count, glm::dvec4& bounds) const;
  // The polygon projected onto face f, clipped to what lies in front of it: its corners in
  // face coordinates (u, v), how many; 0 if nothing is.
  int projectOntoFace(int f, const glm::dvec3* local, int count, glm::dvec2 uv[5]) const;
  // The cell of face f holding face coordinates (u, v), clamped to the face: (col, face row).
  glm::ivec2 cellAt(int f, double u, double v) const;
  CellBox cellsCovering(int f, const glm::dvec4& bounds) const;
  int faceRows(int f) const { return faces_[f].rows; }
  gl::View fineView(const glm::dvec3& eye, const Frame& frame, double near, const CellBox& box,
                    int k, int x, int y) const;
  glm::dvec3 fineDirection(const CellBox& box, int k, int i, int j) const;
  uint32_t coarseCell(const CellBox& box, int k, int i, int j) const;

 private:
  struct Face {
    glm::dvec3 right, up, forward;  // local
    double v0;                      // -1 for the full face, 0 for the half faces
    int row0, rows;
  };
  // Exact form factor from the eye to [u0,u1] x [v0,v1] of face f.
  double rectangleFormFactor(int f, double u0, double u1, double v0, double v1) const;
  glm::dvec3 faceDirection(int f, double u, double v) const;
  void faceCoordinates(const glm::dvec3& d, int& f, double& u, double& v) const;


  int n_;
  Face faces_[5];
  std::vector<double> delta_ff_;
  std::vector<glm::dvec3> direction_;
  std::vector<uint32_t> mirror_;
};

// Closed forms (docs/validation.md, Form factors), exposed for the tests.
// Differential element to the rectangle [0,a]x[0,b] in a parallel plane at distance 1, with the
// element's normal through the corner (0,0).
double formFactorParallelCorner(double a, double b);
// Differential element (normal up) to the rectangle of width w and height h in a perpendicular
// plane at distance 1, its lower edge in the element's plane and one lower corner at the foot of
// the perpendicular.
double formFactorPerpendicularCorner(double w, double h);

}  // namespace dayflux
