#include "scene/mesh.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

#include "core/error.h"
#include "core/math.h"

namespace dayflux {

size_t Mesh::count(Role r) const {
  size_t n = 0;
  for (const auto& e : elements) n += e.role == r;
  return n;
}

namespace {

double triangleArea(const Triangle& t) {
  return 0.5 * glm::length(glm::cross(t.p[1] - t.p[0], t.p[2] - t.p[0]));
}

// Positions are compared after rounding to 1e-7 m: what glTF writers share by index arrives
// here bit-identical, and rounding also joins what was written twice.
struct PointKey {
  int64_t x, y, z;
  bool operator==(const PointKey&) const = default;
  bool operator<(const PointKey& o) const { return std::tie(x, y, z) < std::tie(o.x, o.y, o.z); }
};
struct PointKeyHash {
  size_t operator()(const PointKey& k) const {
    return size_t(k.x * 73856093) ^ size_t(k.y * 19349663) ^ size_t(k.z * 83492791);
  }
};
PointKey keyOf(const glm::dvec3& p) {
  return {int64_t(std::llround(p.x * 1e7)), int64_t(std::llround(p.y * 1e7)),
          int64_t(std::llround(p.z * 1e7))};
}

// Shared display vertices of one side of one surface, per plane: a vertex is shared only between
// elements of nearly the same plane, so a bent surface (a barrel vault) keeps its facets.
class SurfaceVertices {
 public:
  explicit SurfaceVertices(Mesh& mesh) : mesh_(mesh) {}
  uint32_t get(const glm::dvec3& p, const glm::dvec3& n) {
    const int64_t plane = (int64_t(std::llround(n.x * 100)) * 1000 + int64_t(std::llround(n.y * 100))) *
                              1000 + int64_t(std::llround(n.z * 100));
    auto& index = planes_[plane];
    auto [it, inserted] = index.try_emplace(keyOf(p), uint32_t(mesh_.vertices.size()));
    if (inserted) {
      mesh_.vertices.push_back(p);
      mesh_.vertex_normals.push_back(n);
    }
    return it->second;
  }

 private:
  Mesh& mesh_;
  std::map<int64_t, std::unordered_map<PointKey, uint32_t, PointKeyHash>> planes_;
};

// A parallelogram o, o + u, o + u + v, o + v (front u x v), or a triangle p0 p1 p2.
struct Piece {
  bool quad = false;
  glm::dvec3 o{0}, u{0}, v{0};  // quad
  Triangle tri;                 // triangle
};

// Pairs each triangle with a neighbour across an edge when the two make a parallelogram in one
// plane; what is left stays a triangle.
std::vector<Piece> pieces(const std::vector<Triangle>& triangles) {
  std::vector<Piece> out;
  std::vector<bool> used(triangles.size(), false);
  std::map<std::pair<PointKey, PointKey>, size_t> edges;  // directed edge -> triangle
  for (size_t t = 0; t < triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      edges.emplace(std::make_pair(keyOf(triangles[t].p[k]), keyOf(triangles[t].p[(k + 1) % 3])), t);
    }
  }
  auto normalOf = [](const Triangle& t) {
    return glm::normalize(glm::cross(t.p[1] - t.p[0], t.p[2] - t.p[0]));
  };
  for (size_t t = 0; t < triangles.size(); ++t) {
    if (used[t]) continue;
    const Triangle& a = triangles[t];
    bool paired = false;
    for (int k = 0; k < 3 && !paired; ++k) {
      // Edge s -> e of a; a neighbour wound the same way has it as e -> s.
      const glm::dvec3 s = a.p[k], e = a.p[(k + 1) % 3], x = a.p[(k + 2) % 3];
      const auto it = edges.find(std::make_pair(keyOf(e), keyOf(s)));
      if (it == edges.end() || it->second == t || used[it->second]) continue;
      const Triangle& b = triangles[it->second];
      glm::dvec3 y{0};
      for (const auto& p : b.p) {
        if (!(keyOf(p) == keyOf(s)) && !(keyOf(p) == keyOf(e))) y = p;
      }
      if (glm::dot(normalOf(a), normalOf(b)) < 1 - 1e-9) continue;
      // Parallelogram: the corners opposite the shared diagonal are symmetric about its middle.
      const double scale = glm::length(e - s) + glm::length(y - x);
      if (glm::length((x + y) - (s + e)) > 1e-9 * scale) continue;
      // a = (x, s, e) counter-clockwise, so the quad is x, s, y, e.
      Piece q;
      q.quad = true;
      q.o = x;
      q.u = s - x;
      q.v = e - x;
      out.push_back(q);
      used[t] = used[it->second] = true;
      paired = true;
    }
    if (!paired) {
      Piece p;
      p.tri = a;
      out.push_back(p);
      used[t] = true;
    }
  }
  return out;
}

struct Divisions {
  int patches, per_patch;
  int total() const { return patches * per_patch; }
};
Divisions divide(double length, double patch_size, double element_size) {
  const int p = std::max(1, int(std::ceil(length / patch_size - 1e-9)));
  const int k = std::max(1, int(std::ceil(length / p / element_size - 1e-9)));
  return {p, k};
}

class Mesher {
 public:
  Mesher(const Scene& scene, Mesh& mesh, size_t max_elements)
      : scene_(scene), mesh_(mesh), max_elements_(max_elements) {}

  void surface(uint32_t si, double size, double psize, bool back) {
    const Surface& s = scene_.surfaces[si];
    std::vector<Triangle> tris = s.triangles;
    if (back) {
      for (auto& t : tris) std::swap(t.p[1], t.p[2]);
    }
    SurfaceVertices verts(mesh_);
    for (const Piece& piece : pieces(tris)) {
      if (piece.quad) {
        quad(si, piece, size, psize, back, verts);
      } else {
        triangle(si, piece.tri, size, psize, back, verts);
      }
    }
  }

 private:
  void checkBudget(const Surface& s, size_t more) {
    if (mesh_.elements.size() + more > max_elements_) {
      throw InputError(scene_.file, s.name,
                       "meshing would make more than " + std::to_string(max_elements_) +
                           " elements; use a larger --element-size");
    }
  }

  Element base(uint32_t si, bool back, uint32_t patch) const {
    const Surface& s = scene_.surfaces[si];
    const Material& m = scene_.materials.at(size_t(s.material));
    Element e;
    e.reflectance = isTransition(s.role) ? glm::dvec3(0) : m.reflectance;
    e.exitance_emitted = isTransition(s.role) ? glm::dvec3(0) : kPiValue * m.luminance;
    e.role = s.role;
    e.two_sided = m.double_sided && !isTransition(s.role);
    e.back_side = back;
    e.surface = si;
    e.patch = patch;
    return e;
  }

  void quad(uint32_t si, const Piece& q, double size, double psize, bool back,
            SurfaceVertices& verts) {
    const Divisions du = divide(glm::length(q.u), psize, size);
    const Divisions dv = divide(glm::length(q.v), psize, size);
    const int nu = du.total(), nv = dv.total();
    checkBudget(scene_.surfaces[si], size_t(nu) * nv);
    const glm::dvec3 n = glm::normalize(glm::cross(q.u, q.v));
    const uint32_t first_patch = uint32_t(mesh_.patches.size());
    mesh_.patches.resize(first_patch + size_t(du.patches) * dv.patches);
    for (int pi = 0; pi < du.patches; ++pi) {
      for (int pj = 0; pj < dv.patches; ++pj) {
        Patch& p = mesh_.patches[first_patch + size_t(pi * dv.patches + pj)];
        p.quad = true;
        p.axis_u = q.u / double(du.patches);
        p.axis_v = q.v / double(dv.patches);
        p.origin = q.o + p.axis_u * double(pi) + p.axis_v * double(pj);
        p.corner[0] = p.origin;
        p.corner[1] = p.origin + p.axis_u;
        p.corner[2] = p.origin + p.axis_u + p.axis_v;
        p.corner[3] = p.origin + p.axis_v;
        p.div_u = du.per_patch;
        p.div_v = dv.per_patch;
      }
    }
    std::vector<uint32_t> grid(size_t(nu + 1) * (nv + 1));
    for (int i = 0; i <= nu; ++i) {
      for (int j = 0; j <= nv; ++j) {
        grid[size_t(i) * (nv + 1) + j] =
            verts.get(q.o + q.u * (double(i) / nu) + q.v * (double(j) / nv), n);
      }
    }
    const double area = glm::length(glm::cross(q.u, q.v)) / (double(nu) * nv);
    for (int i = 0; i < nu; ++i) {
      for (int j = 0; j < nv; ++j) {
        Element e = base(si, back, first_patch + uint32_t((i / du.per_patch) * dv.patches +
                                                          j / dv.per_patch));
        e.corners = 4;
        e.vertex[0] = grid[size_t(i) * (nv + 1) + j];
        e.vertex[1] = grid[size_t(i + 1) * (nv + 1) + j];
        e.vertex[2] = grid[size_t(i + 1) * (nv + 1) + j + 1];
        e.vertex[3] = grid[size_t(i) * (nv + 1) + j + 1];
        e.centroid = q.o + q.u * ((i + 0.5) / nu) + q.v * ((j + 0.5) / nv);
        e.normal = n;
        e.area = area;
        mesh_.elements.push_back(e);
      }
    }
  }

  void triangle(uint32_t si, const Triangle& t, double size, double psize, bool back,
                SurfaceVertices& verts) {
    const double edge = std::max({glm::length(t.p[1] - t.p[0]), glm::length(t.p[2] - t.p[1]),
                                  glm::length(t.p[0] - t.p[2])});
    const Divisions d = divide(edge, psize, size);
    const int m = d.patches, k = d.per_patch, n = d.total();
    checkBudget(scene_.surfaces[si], size_t(n) * n);
    const glm::dvec3 normal = glm::normalize(glm::cross(t.p[1] - t.p[0], t.p[2] - t.p[0]));
    // Up patches (I + J <= m - 1) first, then down patches, row by row.
    const uint32_t first_patch = uint32_t(mesh_.patches.size());
    mesh_.patches.resize(first_patch + size_t(m) * m);
    const uint32_t table = uint32_t(mesh_.triangle_tables.size());
    mesh_.triangle_tables.resize(table + size_t(n) * n * 2, 0);
    const glm::dvec3 e1 = t.p[1] - t.p[0], e2 = t.p[2] - t.p[0];
    for (int pi = 0; pi < m; ++pi) {
      for (int pj = 0; pi + pj < m; ++pj) {
        for (int down = 0; down < 2; ++down) {
          if (down && pi + pj > m - 2) continue;
          int idx = 0;
          for (int a = 0; a < pi; ++a) idx += down ? m - 1 - a : m - a;
          idx += pj;
          Patch& p = mesh_.patches[first_patch + size_t(down ? m * (m + 1) / 2 + idx : idx)];
          p.quad = false;
          p.origin = t.p[0];
          p.axis_u = e1;
          p.axis_v = e2;
          p.div_u = p.div_v = n;
          p.table = table;
          auto at = [&](double a, double b) { return t.p[0] + e1 * (a / m) + e2 * (b / m); };
          if (!down) {
            p.corner[0] = at(pi, pj);
            p.corner[1] = at(pi + 1, pj);
            p.corner[2] = at(pi, pj + 1);
          } else {
            p.corner[0] = at(pi + 1, pj);
            p.corner[1] = at(pi + 1, pj + 1);
            p.corner[2] = at(pi, pj + 1);
          }
          p.corner[3] = p.corner[2];
        }
      }
    }
    auto patchIndex = [&](int pi, int pj, bool down) {
      int idx = 0;
      for (int a = 0; a < pi; ++a) idx += down ? m - 1 - a : m - a;
      idx += pj;
      return first_patch + uint32_t(down ? m * (m + 1) / 2 + idx : idx);
    };
    std::vector<uint32_t> grid(size_t(n + 1) * (n + 1));
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; i + j <= n; ++j) {
        grid[size_t(i) * (n + 1) + j] = verts.get(
            t.p[0] + (t.p[1] - t.p[0]) * (double(i) / n) + (t.p[2] - t.p[0]) * (double(j) / n),
            normal);
      }
    }
    auto vid = [&](int i, int j) { return grid[size_t(i) * (n + 1) + j]; };
    auto add = [&](uint32_t a, uint32_t b, uint32_t c, uint32_t patch, int i, int j, int down) {
      mesh_.triangle_tables[table + size_t(i * n + j) * 2 + down] = uint32_t(mesh_.elements.size());
      Element e = base(si, back, patch);
      const glm::dvec3 pa = mesh_.vertices[a], pb = mesh_.vertices[b], pc = mesh_.vertices[c];
      e.vertex[0] = a;
      e.vertex[1] = b;
      e.vertex[2] = c;
      e.vertex[3] = c;
      e.corners = 3;
      e.centroid = (pa + pb + pc) / 3.0;
      e.normal = normal;
      e.area = 0.5 * glm::length(glm::cross(pb - pa, pc - pa));
      mesh_.elements.push_back(e);
    };
    // Element (i, j) of the fine grid lies in the coarse "up" patch (i / k, j / k) when its
    // local coordinates stay below that patch's diagonal, in the "down" patch otherwise.
    for (int i = 0; i < n; ++i) {
      for (int j = 0; i + j < n; ++j) {
        const int li = i % k, lj = j % k;
        add(vid(i, j), vid(i + 1, j), vid(i, j + 1), patchIndex(i / k, j / k, li + lj > k - 1),
            i, j, 0);
        if (i + j < n - 1) {
          add(vid(i + 1, j), vid(i + 1, j + 1), vid(i, j + 1),
              patchIndex(i / k, j / k, li + lj > k - 2), i, j, 1);
        }
      }
    }
  }

  const Scene& scene_;
  Mesh& mesh_;
  size_t max_elements_;
};

// Whether some point of triangle t lies in front of the plane through `origin` with normal
// `ahead` and faces one of `eyes` (any point does, for a double-sided surface). Exact: the
// triangle is clipped to the half-space, and a planar piece faces a point when its nearest
// point along its normal lies below the point.
bool seenFrom(const Triangle& t, const glm::dvec3& origin, const glm::dvec3& ahead, const std::vector<glm::dvec3>& eyes,
              bool double_sided) {
  constexpr double kEps = 1e-6;
  std::vector<glm::dvec3> piece;
  for (int k = 0; k < 3; ++k) {
    const glm::dvec3 a = t.p[k], b = t.p[(k + 1) % 3];
    const double da = glm::dot(a - origin, ahead) - kEps, db = glm::dot(b - origin, ahead) - kEps;
    if (da > 0) piece.push_back(a);
    if ((da > 0) != (db > 0)) piece.push_back(a + (b - a) * (da / (da - db)));
  }
  if (piece.empty()) return false;
  if (double_sided) return true;
  const glm::dvec3 n = glm::cross(t.p[1] - t.p[0], t.p[2] - t.p[0]);
  const double len = glm::length(n);
  if (len <= 0) return false;
  double nearest = 1e300, highest = -1e300;
  for (const glm::dvec3& x : piece) nearest = std::min(nearest, glm::dot(x, n) / len);
  for (const glm::dvec3& e : eyes) highest = std::max(highest, glm::dot(e, n) / len);
  return nearest < highest - kEps;
}

// Per surface: whether it is an exterior surface that nothing sees directly. The outside
// reaches the rooms only through the transitions' outward views: a point is in one only if it
// lies in front of the transition's outer side while facing it. What stands outside the rooms'
// bounds (an outdoor sensor, a camera in the street) sees the exterior directly, over its
// front hemisphere. A building's own skin lies in or behind the plane of every window of its
// facade and faces away from those of the others.
std::vector<bool> exteriorUnseen(const Scene& scene, const std::vector<Viewpoint>& viewpoints) {
  struct Eye {
    glm::dvec3 origin, ahead;
    std::vector<glm::dvec3> points;
  };
  std::vector<Eye> eyes;
  glm::dvec3 lo(1e300), hi(-1e300);
  for (const auto& s : scene.surfaces) {
    if (s.role == Role::Exterior) continue;
    for (const auto& t : s.triangles) {
      for (const glm::dvec3& p : t.p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
      }
    }
    if (!isTransition(s.role)) continue;
    for (const auto& t : s.triangles) {
      const glm::dvec3 n = glm::cross(t.p[1] - t.p[0], t.p[2] - t.p[0]);
      if (glm::length(n) <= 0) continue;
      // The transition's normal faces its room: its outer side looks along -normal.
      eyes.push_back({t.p[0], -glm::normalize(n), {t.p[0], t.p[1], t.p[2]}});
    }
  }
  std::vector<bool> unseen(scene.surfaces.size(), false);
  if (eyes.empty()) return unseen;
  const double margin = 1e-3;
  for (const Viewpoint& v : viewpoints) {
    const bool inside = glm::all(glm::greaterThan(v.position, lo - margin)) && glm::all(glm::lessThan(v.position, hi + margin));
    if (!inside && glm::length(v.direction) > 0) eyes.push_back({v.position, glm::normalize(v.direction), {v.position}});
  }
  for (size_t si = 0; si < scene.surfaces.size(); ++si) {
    const Surface& s = scene.surfaces[si];
    if (s.role != Role::Exterior) continue;
    const bool double_sided = scene.materials.at(size_t(s.material)).double_sided;
    bool seen = false;
    for (const auto& t : s.triangles) {
      for (const Eye& e : eyes) {
        if (seenFrom(t, e.origin, e.ahead, e.points, double_sided)) {
          seen = true;
          break;
        }
      }
      if (seen) break;
    }
    unseen[si] = !seen;
  }
  return unseen;
}

}  // namespace

Mesh buildMesh(const Scene& scene, const MeshOptions& options, const std::vector<Viewpoint>& viewpoints) {
  Mesh mesh;
  double inside_area = 0, outside_area = 0, transition_area = 0;
  for (const auto& s : scene.surfaces) {
    for (const auto& t : s.triangles) {
      (s.role == Role::Exterior ? outside_area : inside_area) += triangleArea(t);
      if (isTransition(s.role)) transition_area += triangleArea(t);
    }
  }
  // Defaults aim at ~12 000 elements inside and ~3 000 outside, which keeps a default solve to
  // seconds; indirect light is shot from patches of about a metre.
  auto choose = [](double area, double target, double lo, double hi) {
    if (area <= 0) return hi;
    return std::clamp(std::sqrt(area / target), lo, hi);
  };
  mesh.element_size =
      options.element_size > 0 ? options.element_size : choose(inside_area, 12000, 0.05, 1.0);
  mesh.exterior_element_size =
      options.exterior_element_size > 0
          ? options.exterior_element_size
          : std::max(mesh.element_size, choose(outside_area, 3000, 0.1, 20.0));
  // Each transition element costs two hemicubes (gather outside, shoot inside): about 600 of
  // them keep the transfer to seconds while staying small point sources seen from the room.
  mesh.transition_element_size =
      options.transition_element_size > 0
          ? options.transition_element_size
          : std::clamp(std::sqrt(transition_area / 600), mesh.element_size, 4 * mesh.element_size);
  mesh.patch_size = options.patch_size > 0 ? options.patch_size
                                           : std::max(3 * mesh.element_size, 1.0);

  // Where the exterior size is chosen, an exterior surface that no window and no viewpoint
  // outside the rooms sees sends nothing inside directly: it only reflects onto the rest of the
  // exterior, which is solved per patch, so one element per patch is enough (on a building's
  // skin, most of its exterior elements).
  const std::vector<bool> unseen =
      options.exterior_element_size > 0 ? std::vector<bool>() : exteriorUnseen(scene, viewpoints);
  Mesher mesher(scene, mesh, options.max_elements);
  for (uint32_t si = 0; si < scene.surfaces.size(); ++si) {
    const Surface& s = scene.surfaces[si];
    const Material& m = scene.materials.at(size_t(s.material));
    const bool outside = s.role == Role::Exterior;
    double size = outside                 ? mesh.exterior_element_size
                  : isTransition(s.role) ? mesh.transition_element_size
                                         : mesh.element_size;
    double psize = std::max(size, outside ? std::max(3 * size, mesh.patch_size) : mesh.patch_size);
    if (outside && !unseen.empty() && unseen[si]) {
      size = psize;
      ++mesh.exterior_surfaces_unseen;
    }
    // A light source's patches are its point sources for the direct light, the part of the
    // solution people look at most: pieces of at most 0.25 m keep the point-source error on a
    // work plane two metres below under half a percent.
    if (photopic(m.luminance) > 0) psize = std::max(size, std::min(psize, 0.25));
    const bool two_sides = m.double_sided && !isTransition(s.role);
    for (int side = 0; side < (two_sides ? 2 : 1); ++side) mesher.surface(si, size, psize, side == 1);
  }

  // Elements were made piece by piece; group them by patch so each patch owns a contiguous
  // range (its elements are shot and summed together).
  std::vector<uint32_t> order(mesh.elements.size());
  for (uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    return mesh.elements[a].patch < mesh.elements[b].patch;
  });
  std::vector<uint32_t> new_index(order.size());
  std::vector<Element> sorted;
  sorted.reserve(order.size());
  for (uint32_t k = 0; k < order.size(); ++k) {
    new_index[order[k]] = k;
    sorted.push_back(mesh.elements[order[k]]);
  }
  mesh.elements = std::move(sorted);
  for (auto& t : mesh.triangle_tables) t = new_index[t];
  for (auto& p : mesh.patches) {
    p.element_count = 0;
    p.area = 0;
    p.centroid = glm::dvec3(0);
  }
  for (uint32_t i = 0; i < mesh.elements.size(); ++i) {
    const Element& e = mesh.elements[i];
    Patch& p = mesh.patches[e.patch];
    if (p.element_count == 0) p.first_element = i;
    ++p.element_count;
    p.area += e.area;
    p.centroid += e.area * e.centroid;
    p.normal = e.normal;
  }
  for (auto& p : mesh.patches) {
    DAYFLUX_CHECK_GT(p.element_count, 0u);
    p.centroid /= p.area;
  }
  return mesh;
}

std::vector<glm::dvec3> interpolateToVertices(const Mesh& mesh,
                                              const std::vector<glm::dvec3>& per_element) {
  DAYFLUX_CHECK_EQ(per_element.size(), mesh.elements.size());
  std::vector<glm::dvec3> sum(mesh.vertices.size(), glm::dvec3(0));
  std::vector<double> weight(mesh.vertices.size(), 0);
  for (size_t i = 0; i < mesh.elements.size(); ++i) {
    const Element& e = mesh.elements[i];
    for (int k = 0; k < e.corners; ++k) {
      sum[e.vertex[k]] += e.area * per_element[i];
      weight[e.vertex[k]] += e.area;
    }
  }
  for (size_t v = 0; v < sum.size(); ++v) {
    if (weight[v] > 0) sum[v] /= weight[v];
  }
  return sum;
}

double leastWidth(const Patch& patch) {
  const int m = patch.quad ? 4 : 3;
  double least = 1e300;
  for (int e = 0; e < m; ++e) {
    const glm::dvec3 d = patch.corner[(e + 1) % m] - patch.corner[e];
    const double len = glm::length(d);
    if (len <= 0) continue;
    const glm::dvec3 across = glm::cross(patch.normal, d / len);
    double lo = 1e300, hi = -1e300;
    for (int k = 0; k < m; ++k) {
      const double x = glm::dot(across, patch.corner[k] - patch.corner[e]);
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
    least = std::min(least, hi - lo);
  }
  return least;
}

}  // namespace dayflux
