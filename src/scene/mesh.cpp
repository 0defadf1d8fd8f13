#include "scene/mesh.h"

#include <algorithm>
#include <cmath>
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

double longestEdge(const Triangle& t) {
  return std::max({glm::length(t.p[1] - t.p[0]), glm::length(t.p[2] - t.p[1]),
                   glm::length(t.p[0] - t.p[2])});
}

double surfaceArea(const Triangle& t) {
  return 0.5 * glm::length(glm::cross(t.p[1] - t.p[0], t.p[2] - t.p[0]));
}

// Vertices of one surface side are shared when they coincide (to 1e-7 m); keyed by the
// position rounded to that grid.
struct VertexKey {
  int64_t x, y, z;
  bool operator==(const VertexKey&) const = default;
};
struct VertexKeyHash {
  size_t operator()(const VertexKey& k) const {
    return size_t(k.x * 73856093) ^ size_t(k.y * 19349663) ^ size_t(k.z * 83492791);
  }
};

class SurfaceVertices {
 public:
  SurfaceVertices(Mesh& mesh, const glm::dvec3& normal) : mesh_(mesh), normal_(normal) {}
  uint32_t get(const glm::dvec3& p) {
    const VertexKey key{int64_t(std::llround(p.x * 1e7)), int64_t(std::llround(p.y * 1e7)),
                        int64_t(std::llround(p.z * 1e7))};
    auto [it, inserted] = index_.try_emplace(key, uint32_t(mesh_.vertices.size()));
    if (inserted) {
      mesh_.vertices.push_back(p);
      mesh_.vertex_normals.push_back(normal_);
    }
    return it->second;
  }
  // A surface may bend (a barrel vault): a vertex is shared only between triangles of nearly
  // the same plane, so each plane gets its own map.
  void setNormal(const glm::dvec3& n) { normal_ = n; }

 private:
  Mesh& mesh_;
  glm::dvec3 normal_;
  std::unordered_map<VertexKey, uint32_t, VertexKeyHash> index_;
};

}  // namespace

Mesh buildMesh(const Scene& scene, const MeshOptions& options) {
  Mesh mesh;
  double inside_area = 0, outside_area = 0;
  for (const auto& s : scene.surfaces) {
    for (const auto& t : s.triangles) {
      (s.role == Role::Exterior ? outside_area : inside_area) += surfaceArea(t);
    }
  }
  // About 4 A / size^2 triangular elements cover an area A: aim at ~12 000 elements inside and
  // ~3 000 outside unless told otherwise, which keeps a default solve to seconds.
  auto choose = [](double area, double target, double lo, double hi) {
    if (area <= 0) return hi;
    return std::clamp(std::sqrt(4 * area / target), lo, hi);
  };
  mesh.element_size =
      options.element_size > 0 ? options.element_size : choose(inside_area, 12000, 0.05, 1.0);
  mesh.exterior_element_size =
      options.exterior_element_size > 0
          ? options.exterior_element_size
          : std::max(options.element_size > 0 ? options.element_size : mesh.element_size,
                     choose(outside_area, 3000, 0.1, 10.0));
  mesh.patch_size = options.patch_size > 0 ? options.patch_size : 3 * mesh.element_size;

  for (uint32_t si = 0; si < scene.surfaces.size(); ++si) {
    const Surface& s = scene.surfaces[si];
    const Material& m = scene.materials.at(size_t(s.material));
    const double size = s.role == Role::Exterior ? mesh.exterior_element_size : mesh.element_size;
    const double psize = std::max(size, s.role == Role::Exterior ? 3 * size : mesh.patch_size);
    const bool two_sides = m.double_sided && !isTransition(s.role);
    for (int side = 0; side < (two_sides ? 2 : 1); ++side) {
      const bool back = side == 1;
      std::unordered_map<int64_t, SurfaceVertices> planes;
      for (const Triangle& tri : s.triangles) {
        Triangle t = tri;
        if (back) std::swap(t.p[1], t.p[2]);
        const glm::dvec3 n = glm::normalize(glm::cross(t.p[1] - t.p[0], t.p[2] - t.p[0]));
        // Plane key: the normal quantised to ~0.5 degree.
        const int64_t key = (int64_t(std::llround(n.x * 100)) * 1000 +
                             int64_t(std::llround(n.y * 100))) * 1000 +
                            int64_t(std::llround(n.z * 100));
        auto it = planes.try_emplace(key, mesh, n).first;
        SurfaceVertices& verts = it->second;

        const double edge = longestEdge(t);
        const int m_div = std::max(1, int(std::ceil(edge / psize - 1e-9)));
        const int k_div = std::max(1, int(std::ceil(edge / m_div / size - 1e-9)));
        const int n_div = m_div * k_div;
        if (mesh.elements.size() + size_t(n_div) * n_div > options.max_elements) {
          throw InputError(scene.file, s.name,
                           "meshing would make more than " + std::to_string(options.max_elements) +
                               " elements; use a larger --element-size");
        }
        auto gridPoint = [&](int i, int j) {
          return t.p[0] + (t.p[1] - t.p[0]) * (double(i) / n_div) +
                 (t.p[2] - t.p[0]) * (double(j) / n_div);
        };
        // Patches of this triangle: up/down at each (I, J) of the coarse grid.
        const uint32_t first_patch = uint32_t(mesh.patches.size());
        auto patchIndex = [&](int pi, int pj, bool down) {
          // Up patches (I + J <= m - 1) then down patches, row by row.
          int idx = 0;
          for (int a = 0; a < pi; ++a) idx += m_div - a;
          idx += pj;
          if (!down) return first_patch + uint32_t(idx);
          int didx = 0;
          for (int a = 0; a < pi; ++a) didx += m_div - 1 - a;
          didx += pj;
          return first_patch + uint32_t(m_div * (m_div + 1) / 2 + didx);
        };
        mesh.patches.resize(first_patch + size_t(m_div) * m_div);

        std::vector<uint32_t> grid((n_div + 1) * (n_div + 1));
        for (int i = 0; i <= n_div; ++i) {
          for (int j = 0; i + j <= n_div; ++j) grid[i * (n_div + 1) + j] = verts.get(gridPoint(i, j));
        }
        auto vid = [&](int i, int j) { return grid[i * (n_div + 1) + j]; };
        auto addElement = [&](uint32_t a, uint32_t b, uint32_t c, uint32_t patch) {
          Element e;
          const glm::dvec3 pa = mesh.vertices[a], pb = mesh.vertices[b], pc = mesh.vertices[c];
          e.centroid = (pa + pb + pc) / 3.0;
          e.normal = n;
          e.area = 0.5 * glm::length(glm::cross(pb - pa, pc - pa));
          e.reflectance = isTransition(s.role) ? glm::dvec3(0) : m.reflectance;
          e.exitance_emitted = isTransition(s.role) ? glm::dvec3(0) : kPiValue * m.luminance;
          e.role = s.role;
          e.two_sided = two_sides;
          e.back_side = back;
          e.surface = si;
          e.patch = patch;
          e.vertex[0] = a;
          e.vertex[1] = b;
          e.vertex[2] = c;
          mesh.elements.push_back(e);
        };
        for (int i = 0; i < n_div; ++i) {
          for (int j = 0; i + j < n_div; ++j) {
            const int li = i % k_div, lj = j % k_div;
            addElement(vid(i, j), vid(i + 1, j), vid(i, j + 1),
                       patchIndex(i / k_div, j / k_div, li + lj > k_div - 1));
            if (i + j < n_div - 1) {
              addElement(vid(i + 1, j), vid(i + 1, j + 1), vid(i, j + 1),
                         patchIndex(i / k_div, j / k_div, li + lj > k_div - 2));
            }
          }
        }
      }
    }
  }

  // Elements were emitted triangle by triangle; group them by patch so each patch owns a
  // contiguous range (its elements are shot and summed together).
  std::stable_sort(mesh.elements.begin(), mesh.elements.end(),
                   [](const Element& a, const Element& b) { return a.patch < b.patch; });
  for (auto& p : mesh.patches) p = Patch{};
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
    for (uint32_t v : e.vertex) {
      sum[v] += e.area * per_element[i];
      weight[v] += e.area;
    }
  }
  for (size_t v = 0; v < sum.size(); ++v) {
    if (weight[v] > 0) sum[v] /= weight[v];
  }
  return sum;
}

}  // namespace dayflux
