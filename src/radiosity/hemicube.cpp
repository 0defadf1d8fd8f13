#include "radiosity/hemicube.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace dayflux {

double formFactorParallelCorner(double a, double b) {
  const double sa = std::sqrt(1 + a * a), sb = std::sqrt(1 + b * b);
  return (a / sa * std::atan(b / sa) + b / sb * std::atan(a / sb)) / (2 * kPiValue);
}

double formFactorPerpendicularCorner(double w, double h) {
  const double s = std::sqrt(1 + h * h);
  return (std::atan(w) - std::atan(w / s) / s) / (2 * kPiValue);
}

namespace {
// Signed "antiderivatives": the integrands are even in the sideways coordinates, so the corner
// form factors extended as odd functions give any rectangle by inclusion and exclusion.
double parallelG(double x, double y) {
  const double sx = x < 0 ? -1 : 1, sy = y < 0 ? -1 : 1;
  return sx * sy * formFactorParallelCorner(std::abs(x), std::abs(y));
}
double perpendicularP(double u, double v) {
  return (u < 0 ? -1 : 1) * formFactorPerpendicularCorner(std::abs(u), v);
}
}  // namespace

HemicubeLayout::HemicubeLayout(int resolution) : n_(resolution) {
  if (n_ < 8 || n_ % 2 != 0 || n_ > 8192) {
    throw InputError("option --hemicube", "",
                     "resolution " + std::to_string(n_) + " must be even and within 8..8192");
  }
  const glm::dvec3 X(1, 0, 0), Y(0, 1, 0), Z(0, 0, 1);
  // right = forward x up, so each face camera is right-handed.
  faces_[0] = {glm::cross(Z, Y), Y, Z, -1.0, 0, n_};
  const glm::dvec3 side_forward[4] = {X, -X, Y, -Y};
  for (int k = 0; k < 4; ++k) {
    faces_[1 + k] = {glm::cross(side_forward[k], Z), Z, side_forward[k], 0.0, n_ + k * n_ / 2,
                     n_ / 2};
  }
  const size_t cells = size_t(n_) * size_t(3 * n_);
  delta_ff_.assign(cells, 0.0);
  direction_.assign(cells, glm::dvec3(0));
  const double step = 2.0 / n_;
  for (int f = 0; f < 5; ++f) {
    const Face& face = faces_[f];
    for (int row = 0; row < face.rows; ++row) {
      const double v0 = face.v0 + row * step, v1 = v0 + step;
      for (int col = 0; col < n_; ++col) {
        const double u0 = -1 + col * step, u1 = u0 + step;
        const size_t cell = size_t(face.row0 + row) * n_ + col;
        delta_ff_[cell] = rectangleFormFactor(f, u0, u1, v0, v1);
        direction_[cell] = faceDirection(f, 0.5 * (u0 + u1), 0.5 * (v0 + v1));
      }
    }
  }
  mirror_.resize(cells);
  for (size_t c = 0; c < cells; ++c) {
    const glm::dvec3 d = direction_[c];
    const int m = cellOf({-d.x, d.y, d.z});
    DAYFLUX_CHECK_GE(m, 0);
    mirror_[c] = uint32_t(m);
  }
}

double HemicubeLayout::rectangleFormFactor(int f, double u0, double u1, double v0,
                                           double v1) const {
  return f == 0 ? parallelG(u1, v1) - parallelG(u0, v1) - parallelG(u1, v0) + parallelG(u0, v0)
                : perpendicularP(u1, v1) - perpendicularP(u0, v1) - perpendicularP(u1, v0) +
                      perpendicularP(u0, v0);
}

glm::dvec3 HemicubeLayout::faceDirection(int f, double u, double v) const {
  const Face& face = faces_[f];
  return glm::normalize(face.right * u + face.up * v + face.forward);
}

gl::View HemicubeLayout::fineView(const glm::dvec3& eye, const Frame& frame, double near,
                                  const CellBox& box, int k, int x, int y) const {
  const Face& face = faces_[box.face];
  const double step = 2.0 / n_;
  const double u0 = -1 + box.col0 * step, v0 = face.v0 + box.row0 * step;
  gl::View v;
  v.x = x;
  v.y = y;
  v.width = box.cols * k;
  v.height = box.rows * k;
  const glm::dmat4 camera = gl::cameraMatrix(eye, frame.toWorld(face.right), frame.toWorld(face.up),
                                             frame.toWorld(face.forward));
  v.view_projection =
      gl::reversedPerspective(u0, u0 + box.cols * step, v0, v0 + box.rows * step, near) * camera;
  return v;
}

glm::dvec3 HemicubeLayout::fineDirection(const CellBox& box, int k, int i, int j) const {
  const double step = 2.0 / n_, fine = step / k;
  return faceDirection(box.face, -1 + box.col0 * step + (i + 0.5) * fine,
                       faces_[box.face].v0 + box.row0 * step + (j + 0.5) * fine);
}

uint32_t HemicubeLayout::coarseCell(const CellBox& box, int k, int i, int j) const {
  return uint32_t((faces_[box.face].row0 + box.row0 + j / k) * n_ + box.col0 + i / k);
}

int HemicubeLayout::subCellOf(const glm::dvec3& d, int k) const {
  int f;
  double u, v;
  faceCoordinates(d, f, u, v);
  const double step = 2.0 / n_;
  const double x = (u + 1) / step, y = (v - faces_[f].v0) / step;
  const int i = std::clamp(int(std::floor((x - std::floor(x)) * k)), 0, k - 1);
  const int j = std::clamp(int(std::floor((y - std::floor(y)) * k)), 0, k - 1);
  return j * k + i;
}

void HemicubeLayout::faceCoordinates(const glm::dvec3& d, int& f, double& u, double& v) const {
  // The face is the one the direction leaves the cube through: the largest component.
  const double ax = std::abs(d.x), ay = std::abs(d.y);
  if (d.z >= ax && d.z >= ay) {
    f = 0;
  } else if (ax >= ay) {
    f = d.x > 0 ? 1 : 2;
  } else {
    f = d.y > 0 ? 3 : 4;
  }
  const Face& face = faces_[f];
  const double depth = glm::dot(d, face.forward);
  u = glm::dot(d, face.right) / depth;
  v = glm::dot(d, face.up) / depth;
}

int HemicubeLayout::cellOf(const glm::dvec3& d) const {
  if (d.z < 0) return -1;
  int f;
  double u, v;
  faceCoordinates(d, f, u, v);
  const Face& face = faces_[f];
  const int col = std::clamp(int(std::floor((u + 1) * 0.5 * n_)), 0, n_ - 1);
  const int row = std::clamp(int(std::floor((v - face.v0) * 0.5 * n_)), 0, face.rows - 1);
  return (face.row0 + row) * n_ + col;
}

int HemicubeLayout::projectOntoFace(int f, const glm::dvec3* local, int count,
                                    glm::dvec2 uv[5]) const {
  const Face& face = faces_[f];
  // The polygon in the face camera's coordinates, clipped to what lies in front of the face
  // (a polygon above the horizon may still pass behind a side face's eye plane).
  glm::dvec3 in[4], clipped[5];
  int n = 0;
  for (int k = 0; k < count; ++k) {
    in[k] = {glm::dot(local[k], face.right), glm::dot(local[k], face.up),
             glm::dot(local[k], face.forward)};
  }
  const double z_min = 1e-9;
  for (int k = 0; k < count; ++k) {
    const glm::dvec3 &a = in[k], &b = in[(k + 1) % count];
    if (a.z >= z_min) clipped[n++] = a;
    if ((a.z >= z_min) != (b.z >= z_min)) {
      const double t = (z_min - a.z) / (b.z - a.z);
      clipped[n++] = a + t * (b - a);
    }
  }
  if (n < 3) return 0;
  for (int k = 0; k < n; ++k) uv[k] = {clipped[k].x / clipped[k].z, clipped[k].y / clipped[k].z};
  return n;
}

bool HemicubeLayout::projectedBounds(int f, const glm::dvec3* local, int count,
                                     glm::dvec4& bounds) const {
  glm::dvec2 uv[5];
  const int n = projectOntoFace(f, local, count, uv);
  if (n == 0) return false;
  bounds = {1e300, 1e300, -1e300, -1e300};
  for (int k = 0; k < n; ++k) {
    bounds.x = std::min(bounds.x, uv[k].x);
    bounds.y = std::min(bounds.y, uv[k].y);
    bounds.z = std::max(bounds.z, uv[k].x);
    bounds.w = std::max(bounds.w, uv[k].y);
  }
  bounds = {std::max(bounds.x, -1.0), std::max(bounds.y, faces_[f].v0), std::min(bounds.z, 1.0),
            std::min(bounds.w, 1.0)};
  return bounds.x < bounds.z && bounds.y < bounds.w;
}

glm::ivec2 HemicubeLayout::cellAt(int f, double u, double v) const {
  const double step = 2.0 / n_;
  return {std::clamp(int(std::floor((u + 1) / step)), 0, n_ - 1),
          std::clamp(int(std::floor((v - faces_[f].v0) / step)), 0, faces_[f].rows - 1)};
}

CellBox HemicubeLayout::cellsCovering(int f, const glm::dvec4& bounds) const {
  const double step = 2.0 / n_;
  CellBox b;
  b.face = f;
  b.col0 = std::clamp(int(std::floor((bounds.x + 1) / step)), 0, n_ - 1);
  b.row0 = std::clamp(int(std::floor((bounds.y - faces_[f].v0) / step)), 0, faces_[f].rows - 1);
  b.cols = std::clamp(int(std::floor((bounds.z + 1) / step)), 0, n_ - 1) - b.col0 + 1;
  b.rows = std::clamp(int(std::floor((bounds.w - faces_[f].v0) / step)), 0, faces_[f].rows - 1) -
           b.row0 + 1;
  return b;
}

void HemicubeLayout::cellsInside(const glm::dvec3* local, int count, double margin,
                                 std::vector<uint32_t>& cells) const {
  const double step = 2.0 / n_;
  const double m = margin * step;
  for (int f = 0; f < 5; ++f) {
    const Face& face = faces_[f];
    glm::dvec2 uv[5];
    const int n = projectOntoFace(f, local, count, uv);
    if (n == 0) continue;
    double v_lo = 1e300, v_hi = -1e300;
    for (int k = 0; k < n; ++k) {
      v_lo = std::min(v_lo, uv[k].y);
      v_hi = std::max(v_hi, uv[k].y);
    }
    const int row_lo = std::max(0, int(std::ceil((v_lo + m - face.v0) / step - 0.5)));
    const int row_hi = std::min(face.rows - 1, int(std::floor((v_hi - m - face.v0) / step - 0.5)));
    for (int row = row_lo; row <= row_hi; ++row) {
      const double v = face.v0 + (row + 0.5) * step;
      // A convex polygon meets the line at height v in one interval.
      double u_lo = 1e300, u_hi = -1e300;
      for (int k = 0; k < n; ++k) {
        const glm::dvec2 &a = uv[k], &b = uv[(k + 1) % n];
        if ((a.y - v) * (b.y - v) > 0 || a.y == b.y) continue;
        const double u = a.x + (v - a.y) / (b.y - a.y) * (b.x - a.x);
        u_lo = std::min(u_lo, u);
        u_hi = std::max(u_hi, u);
      }
      if (u_lo > u_hi) continue;
      const int col_lo = std::max(0, int(std::ceil((u_lo + m + 1) / step - 0.5)));
      const int col_hi = std::min(n_ - 1, int(std::floor((u_hi - m + 1) / step - 0.5)));
      for (int col = col_lo; col <= col_hi; ++col) {
        cells.push_back(uint32_t((face.row0 + row) * n_ + col));
      }
    }
  }
}

std::vector<gl::View> HemicubeLayout::views(const glm::dvec3& eye, const Frame& frame,
                                            double near) const {
  std::vector<gl::View> out;
  out.reserve(5);
  for (const Face& face : faces_) {
    gl::View v;
    v.x = 0;
    v.y = face.row0;
    v.width = n_;
    v.height = face.rows;
    const glm::dmat4 camera = gl::cameraMatrix(eye, frame.toWorld(face.right),
                                               frame.toWorld(face.up), frame.toWorld(face.forward));
    v.view_projection = gl::reversedPerspective(-1, 1, face.v0, 1, near) * camera;
    out.push_back(v);
  }
  return out;
}

}  // namespace dayflux
