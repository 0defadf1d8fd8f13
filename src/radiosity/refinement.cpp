#include "radiosity/refinement.h"

#include <algorithm>

namespace dayflux {

namespace {

constexpr int kTile = 16;          // coarse cells along a tile's edge
constexpr double kThinCells = 8;   // narrower than this in view (coarse cells) ...
constexpr double kThinMetres = 0.15;  // ... and in fact: a bar, a slat, a mullion, a glazing bar

// The least width of a convex polygon in face coordinates: its extent across the direction
// of one of its edges.
double leastWidth(const glm::dvec2* p, int m) {
  double least = 1e300;
  for (int e = 0; e < m; ++e) {
    const glm::dvec2 d = p[(e + 1) % m] - p[e];
    const double len = glm::length(d);
    if (len <= 0) continue;
    const glm::dvec2 across(-d.y / len, d.x / len);
    double lo = 1e300, hi = -1e300;
    for (int k = 0; k < m; ++k) {
      const double x = glm::dot(across, p[k] - p[e]);
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
    least = std::min(least, hi - lo);
  }
  return least;
}

struct Outline {
  glm::dvec3 local[4];
  int corners = 0;
};

Outline localOutline(const Patch& patch, const glm::dvec3& eye, const Frame& frame) {
  Outline o;
  o.corners = patch.quad ? 4 : 3;
  for (int c = 0; c < o.corners; ++c) o.local[c] = frame.toLocal(patch.corner[c] - eye);
  return o;
}

// A transition patch facing the eye: its outline, its plane and the side planes of the pyramid
// from the eye (the origin) through it, and where it falls on each face.
struct WindowView {
  Outline outline;
  glm::dvec3 normal{0}, point{0};
  glm::dvec3 sides[4];
  bool on_face[5] = {};
  glm::dvec4 bounds[5];
};

// Whether the outline `p` lies, at least in part, between the eye and window `w`: some corner
// nearer than the window's plane, and not wholly outside one side of its pyramid.
bool inFront(const Outline& p, const WindowView& w) {
  bool nearer = false;
  for (int c = 0; c < p.corners && !nearer; ++c) {
    // Distance on the eye's side of the window's plane; a surface in that plane (the wall the
    // window sits in) is not in front of it.
    const double s = glm::dot(w.normal, p.local[c] - w.point);
    nearer = s > 1e-4 + 1e-6 * glm::length(p.local[c]);
  }
  if (!nearer) return false;
  for (int e = 0; e < w.outline.corners; ++e) {
    bool all_outside = true;
    for (int c = 0; c < p.corners && all_outside; ++c) all_outside = glm::dot(w.sides[e], p.local[c]) < 0;
    if (all_outside) return false;
  }
  return true;
}

}  // namespace

void refineOverTransitions(ItemScene& scene, const HemicubeLayout& layout, const glm::dvec3& eye,
                           const Frame& frame, int k, DrawSet draw, RefinedCells& fine) {
  fine.clear();
  if (k <= 1) return;
  const Mesh& mesh = scene.mesh();
  std::vector<WindowView> windows;
  for (const Patch& patch : mesh.patches) {
    if (!isTransition(mesh.elements[patch.first_element].role)) continue;
    if (glm::dot(patch.normal, eye - patch.centroid) <= 0) continue;
    WindowView w;
    w.outline = localOutline(patch, eye, frame);
    w.normal = frame.toLocal(patch.normal);
    w.point = frame.toLocal(patch.centroid - eye);
    glm::dvec3 centre(0);
    for (int c = 0; c < w.outline.corners; ++c) centre += w.outline.local[c];
    for (int e = 0; e < w.outline.corners; ++e) {
      glm::dvec3 n = glm::cross(w.outline.local[e], w.outline.local[(e + 1) % w.outline.corners]);
      if (glm::dot(n, centre) < 0) n = -n;
      w.sides[e] = n;
    }
    bool any = false;
    for (int f = 0; f < 5; ++f) {
      w.on_face[f] = layout.projectedBounds(f, w.outline.local, w.outline.corners, w.bounds[f]);
      any = any || w.on_face[f];
    }
    if (any) windows.push_back(w);
  }
  if (windows.empty()) return;

  // Tiles where the outline of something thin in front of a window crosses the window. The
  // coarse cells place any outline within half a cell, which over a window's many cells averages
  // out; but an occluder only a few cells wide (a bar, a slat, a reveal seen edge-on) is
  // counted a whole cell too wide or too narrow, or missed by every cell centre, and that does
  // not average out.
  const int n = layout.resolution();
  const int tiles_across = (n + kTile - 1) / kTile;
  std::vector<uint8_t> marked(size_t(5) * size_t(tiles_across) * size_t(tiles_across), 0);
  const double grow = 2.0 / n;           // one coarse cell
  const double tile_uv = kTile * grow;   // a tile's edge in face coordinates
  auto mark = [&](int f, double u, double v) {
    for (double du : {-grow, grow}) {
      for (double dv : {-grow, grow}) {
        const glm::ivec2 c = layout.cellAt(f, u + du, v + dv);
        marked[(size_t(f) * tiles_across + size_t(c.y / kTile)) * tiles_across + size_t(c.x / kTile)] = 1;
      }
    }
  };
  for (const Patch& patch : mesh.patches) {
    if (isTransition(mesh.elements[patch.first_element].role)) continue;
    if (leastWidth(patch) > kThinMetres) continue;
    const Outline p = localOutline(patch, eye, frame);
    for (const WindowView& w : windows) {
      if (!inFront(p, w)) continue;
      for (int f = 0; f < 5; ++f) {
        if (!w.on_face[f]) continue;
        glm::dvec2 uv[5];
        const int m = layout.projectOntoFace(f, p.local, p.corners, uv);
        if (m == 0 || leastWidth(uv, m) > kThinCells * grow) continue;
        const glm::dvec4 box = w.bounds[f] + glm::dvec4(-grow, -grow, grow, grow);
        for (int e = 0; e < m; ++e) {
          // The edge clipped to the window's bounds (Liang-Barsky), walked in half tiles.
          glm::dvec2 a = uv[e], b = uv[(e + 1) % m];
          const glm::dvec2 d = b - a;
          double t0 = 0, t1 = 1;
          const double q[4] = {a.x - box.x, box.z - a.x, a.y - box.y, box.w - a.y};
          const double pp[4] = {-d.x, d.x, -d.y, d.y};
          bool inside = true;
          for (int i = 0; i < 4 && inside; ++i) {
            if (pp[i] == 0) {
              inside = q[i] >= 0;
            } else {
              const double t = q[i] / pp[i];
              if (pp[i] < 0) t0 = std::max(t0, t);
              else t1 = std::min(t1, t);
              inside = t0 <= t1;
            }
          }
          if (!inside) continue;
          const glm::dvec2 s0 = a + t0 * d, s1 = a + t1 * d;
          const int steps = 1 + int(glm::length(s1 - s0) / (0.5 * tile_uv));
          for (int i = 0; i <= steps; ++i) {
            const glm::dvec2 at = s0 + (s1 - s0) * (double(i) / steps);
            mark(f, at.x, at.y);
          }
        }
      }
    }
  }
  std::vector<CellBox> tiles;
  for (int f = 0; f < 5; ++f) {
    for (int tr = 0; tr < tiles_across; ++tr) {
      for (int tc = 0; tc < tiles_across; ++tc) {
        if (!marked[(size_t(f) * tiles_across + size_t(tr)) * tiles_across + size_t(tc)]) continue;
        CellBox b;
        b.face = f;
        b.col0 = tc * kTile;
        b.row0 = tr * kTile;
        b.cols = std::min(kTile, n - b.col0);
        b.rows = std::min(kTile, layout.faceRows(f) - b.row0);
        if (b.rows > 0) tiles.push_back(b);
      }
    }
  }
  if (tiles.empty()) return;
  const size_t budget = layout.cellCount() * 4;
  const size_t coarse = tiles.size() * size_t(kTile) * size_t(kTile);
  while (k > 1 && coarse * size_t(k) * size_t(k) > budget) --k;
  if (k <= 1) return;

  // The tiles side by side in rows of an item buffer.
  const int side = kTile * k;
  const int per_row = std::max(1, std::min(int(tiles.size()), 2048 / side));
  const int width = per_row * side;
  const int height = int((tiles.size() + size_t(per_row) - 1) / size_t(per_row)) * side;
  std::vector<gl::View> views;
  for (size_t t = 0; t < tiles.size(); ++t) {
    views.push_back(layout.fineView(eye, frame, scene.nearPlane(), tiles[t], k,
                                    int(t % size_t(per_row)) * side, int(t / size_t(per_row)) * side));
  }
  std::vector<uint32_t> ids;
  scene.renderViews(views, width, height, draw, ids);
  fine.k = k;
  fine.views = views;
  fine.width = width;
  fine.height = height;
  fine.first.assign(layout.cellCount(), RefinedCells::kNone);
  const size_t total = coarse * size_t(k) * size_t(k);
  fine.ids.reserve(total);
  fine.dff.reserve(total);
  fine.dir.reserve(total);
  fine.parent.reserve(total);
  fine.pixel.reserve(total);
  // A fine cell's delta form factor is its coarse cell's over k^2: exact in sum, and the form
  // factor's variation across one coarse cell is far below what refining is for.
  const double share = 1.0 / (double(k) * double(k));
  for (size_t t = 0; t < tiles.size(); ++t) {
    const CellBox& b = tiles[t];
    const int x0 = views[t].x, y0 = views[t].y;
    for (int row = 0; row < b.rows; ++row) {
      for (int col = 0; col < b.cols; ++col) {
        const uint32_t parent = layout.coarseCell(b, k, col * k, row * k);
        fine.first[parent] = uint32_t(fine.ids.size());
        const double dff = layout.deltaFormFactor(parent) * share;
        for (int fj = 0; fj < k; ++fj) {
          for (int fi = 0; fi < k; ++fi) {
            const int i = col * k + fi, j = row * k + fj;
            const uint32_t pixel = uint32_t(size_t(y0 + j) * size_t(width) + size_t(x0 + i));
            fine.ids.push_back(ids[pixel]);
            fine.pixel.push_back(pixel);
            fine.dff.push_back(dff);
            fine.dir.push_back(layout.fineDirection(b, k, i, j));
            fine.parent.push_back(parent);
          }
        }
      }
    }
  }
}

}  // namespace dayflux
