#include "scene/model_check.h"

#include "scene/transition_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <unordered_map>

namespace dayflux {

void ModelReport::add(std::string message) {
  problems.push_back({std::move(message)});
}

namespace {

// Rounded to the centimetre, and never "-0.00" for what a rotation left a hair below zero.
double tidy(double v) { return std::abs(v) < 0.005 ? 0.0 : v; }

std::string at(const glm::dvec3& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.2f, %.2f, %.2f)", tidy(p.x), tidy(p.y), tidy(p.z));
  return buf;
}

// Corners are joined when they agree to a micrometre: what a writer shared by index arrives
// bit-identical, and what it wrote twice within rounding.
struct Key {
  int64_t x, y, z;
  bool operator==(const Key&) const = default;
};
struct KeyHash {
  size_t operator()(const Key& k) const {
    return size_t(k.x * 73856093) ^ size_t(k.y * 19349663) ^ size_t(k.z * 83492791);
  }
};
Key keyOf(const glm::dvec3& p) {
  return {int64_t(std::llround(p.x * 1e6)), int64_t(std::llround(p.y * 1e6)),
          int64_t(std::llround(p.z * 1e6))};
}

// One triangle of the check: which surface and which of its triangles.
struct Ref {
  uint32_t surface, triangle;
};

// Triangles joined across edges that exactly two of them share: the shells of the model. An
// edge shared by more (two rooms' faces on one wall, a T-junction) joins nothing: orientation is
// not inferred across it.
struct Shells {
  std::vector<Ref> tris;
  std::vector<uint32_t> vertex;               // 3 per triangle, welded indices
  std::vector<std::vector<uint32_t>> members;  // per shell, its triangles
  std::vector<bool> closed;                    // every edge of the shell has a partner
  struct Edge {
    glm::dvec3 a, b;
    uint32_t triangle;  // the one that uses it
  };
  std::vector<std::vector<Edge>> open_edges;   // per shell, the edges only one triangle uses
  std::vector<std::pair<uint32_t, uint32_t>> flipped_within;  // per shell (made consistent)
  std::vector<uint32_t> turned;  // the triangles turned to agree with their neighbours
  std::vector<int> shell_of;     // per triangle, its shell
};

const glm::dvec3& cornerOf(const Scene& scene, const Ref& r, int k) {
  return scene.surfaces[r.surface].triangles[r.triangle].p[k];
}

Shells findShells(Scene& scene, bool (*wanted)(Role), bool fix) {
  Shells sh;
  std::unordered_map<Key, uint32_t, KeyHash> ids;
  for (uint32_t s = 0; s < scene.surfaces.size(); ++s) {
    if (!wanted(scene.surfaces[s].role)) continue;
    for (uint32_t t = 0; t < scene.surfaces[s].triangles.size(); ++t) {
      sh.tris.push_back({s, t});
      for (int k = 0; k < 3; ++k) {
        const auto [it, fresh] = ids.try_emplace(keyOf(scene.surfaces[s].triangles[t].p[k]),
                                                 uint32_t(ids.size()));
        sh.vertex.push_back(it->second);
      }
    }
  }
  // Undirected edge -> the triangles using it.
  std::unordered_map<uint64_t, std::vector<uint32_t>> edges;
  auto edgeKey = [](uint32_t a, uint32_t b) {
    return (uint64_t(std::min(a, b)) << 32) | uint64_t(std::max(a, b));
  };
  for (uint32_t t = 0; t < sh.tris.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      edges[edgeKey(sh.vertex[3 * t + k], sh.vertex[3 * t + (k + 1) % 3])].push_back(t);
    }
  }
  // Whether triangle t runs along a -> b (rather than b -> a).
  auto runs = [&](uint32_t t, uint32_t a, uint32_t b) {
    for (int k = 0; k < 3; ++k) {
      if (sh.vertex[3 * t + k] == a && sh.vertex[3 * t + (k + 1) % 3] == b) return true;
    }
    return false;
  };
  std::vector<int> shell_of(sh.tris.size(), -1);
  std::vector<uint8_t> flip(sh.tris.size(), 0);
  for (uint32_t seed = 0; seed < sh.tris.size(); ++seed) {
    if (shell_of[seed] >= 0) continue;
    const int id = int(sh.members.size());
    sh.members.emplace_back();
    sh.closed.push_back(true);
    sh.open_edges.emplace_back();
    uint32_t made_consistent = 0;
    std::vector<uint32_t> stack{seed};
    shell_of[seed] = id;
    while (!stack.empty()) {
      const uint32_t t = stack.back();
      stack.pop_back();
      sh.members[size_t(id)].push_back(t);
      for (int k = 0; k < 3; ++k) {
        uint32_t a = sh.vertex[3 * t + k], b = sh.vertex[3 * t + (k + 1) % 3];
        if (a == b) continue;
        const auto& users = edges[edgeKey(a, b)];
        if (users.size() != 2) {
          sh.closed[size_t(id)] = false;
          if (users.size() == 1) {
            sh.open_edges[size_t(id)].push_back(
                {cornerOf(scene, sh.tris[t], k), cornerOf(scene, sh.tris[t], (k + 1) % 3), t});
          }
          continue;
        }
        const uint32_t u = users[0] == t ? users[1] : users[0];
        // As flipped so far, t runs a -> b; a consistent neighbour runs b -> a.
        if (flip[t]) std::swap(a, b);
        const bool wants_flip = runs(u, a, b);
        if (shell_of[u] < 0) {
          shell_of[u] = id;
          flip[u] = wants_flip;
          made_consistent += wants_flip;
          stack.push_back(u);
        }
      }
    }
    // Relative to the seed; the majority's way is the shell's way, so the few that disagree are
    // the ones turned.
    const auto& members = sh.members[size_t(id)];
    if (2 * made_consistent > members.size()) {
      for (uint32_t t : members) flip[t] = !flip[t];
      made_consistent = uint32_t(members.size()) - made_consistent;
    }
    sh.flipped_within.push_back({uint32_t(id), made_consistent});
  }
  sh.shell_of = shell_of;
  // Apply the consistency flips found (the minority of each shell).
  for (uint32_t t = 0; t < sh.tris.size(); ++t) {
    if (!flip[t]) continue;
    sh.turned.push_back(t);
    if (!fix) continue;
    Triangle& tri = scene.surfaces[sh.tris[t].surface].triangles[sh.tris[t].triangle];
    std::swap(tri.p[1], tri.p[2]);
    std::swap(sh.vertex[3 * t + 1], sh.vertex[3 * t + 2]);
  }
  return sh;
}

// Six times the signed volume the shell's triangles enclose: positive where their fronts face
// out.
double signedVolume(const Scene& scene, const Shells& sh, size_t shell) {
  glm::dvec3 c(0);
  for (uint32_t t : sh.members[shell]) c += cornerOf(scene, sh.tris[t], 0);
  c /= double(sh.members[shell].size());
  double v = 0;
  for (uint32_t t : sh.members[shell]) {
    const glm::dvec3 a = cornerOf(scene, sh.tris[t], 0) - c, b = cornerOf(scene, sh.tris[t], 1) - c,
                     d = cornerOf(scene, sh.tris[t], 2) - c;
    v += glm::dot(a, glm::cross(b, d));
  }
  return v;
}

void boundsOf(const Scene& scene, const Shells& sh, size_t shell, glm::dvec3& lo, glm::dvec3& hi) {
  lo = glm::dvec3(1e300);
  hi = glm::dvec3(-1e300);
  for (uint32_t t : sh.members[shell]) {
    for (int k = 0; k < 3; ++k) {
      lo = glm::min(lo, cornerOf(scene, sh.tris[t], k));
      hi = glm::max(hi, cornerOf(scene, sh.tris[t], k));
    }
  }
}

// The distance along the ray p + t d (t > 0) at which it crosses triangle t of the shells, or
// nothing (Moller-Trumbore).
std::optional<double> crossing(const Scene& scene, const Shells& sh, uint32_t t, const glm::dvec3& p,
                               const glm::dvec3& d) {
  const glm::dvec3 &a = cornerOf(scene, sh.tris[t], 0), &b = cornerOf(scene, sh.tris[t], 1),
                   &c = cornerOf(scene, sh.tris[t], 2);
  const glm::dvec3 e1 = b - a, e2 = c - a, q = glm::cross(d, e2);
  const double det = glm::dot(e1, q);
  if (std::abs(det) < 1e-15) return std::nullopt;
  const glm::dvec3 s = p - a;
  const double u = glm::dot(s, q) / det;
  if (u < 0 || u > 1) return std::nullopt;
  const glm::dvec3 r = glm::cross(s, e1);
  const double v = glm::dot(d, r) / det;
  if (v < 0 || u + v > 1) return std::nullopt;
  const double dist = glm::dot(e2, r) / det;
  if (dist <= 0) return std::nullopt;
  return dist;
}

// Whether p lies inside the closed shell: the parity of a ray's crossings.
bool inside(const Scene& scene, const Shells& sh, size_t shell, const glm::dvec3& p) {
  const glm::dvec3 d = glm::normalize(glm::dvec3(0.5773, 0.5792, 0.5754));
  int crossings = 0;
  for (uint32_t t : sh.members[shell]) crossings += crossing(scene, sh, t, p, d).has_value();
  return crossings % 2 == 1;
}

bool roomRole(Role r) { return r == Role::Interior || isTransition(r); }
bool exteriorRole(Role r) { return r == Role::Exterior; }

void flipShell(Scene& scene, Shells& sh, size_t shell) {
  for (uint32_t t : sh.members[shell]) {
    Triangle& tri = scene.surfaces[sh.tris[t].surface].triangles[sh.tris[t].triangle];
    std::swap(tri.p[1], tri.p[2]);
  }
}

std::string surfaceNames(const Scene& scene, const Shells& sh, size_t shell) {
  std::vector<uint32_t> surfaces;
  for (uint32_t t : sh.members[shell]) surfaces.push_back(sh.tris[t].surface);
  std::sort(surfaces.begin(), surfaces.end());
  surfaces.erase(std::unique(surfaces.begin(), surfaces.end()), surfaces.end());
  std::string names;
  for (size_t i = 0; i < surfaces.size() && i < 3; ++i) {
    names += (i ? ", " : "") + scene.surfaces[surfaces[i]].name;
  }
  if (surfaces.size() > 3) names += " and " + std::to_string(surfaces.size() - 3) + " more";
  return names;
}

// The nearest triangle of an open group (not a closed shell) that a ray from p along d meets: its
// index, and whether the ray meets its front. -1 when it meets none.
struct RayHit {
  int triangle = -1;
  bool front = false;
};
RayHit nearestOpenHit(const Scene& scene, const Shells& sh, const glm::dvec3& p, const glm::dvec3& d) {
  RayHit hit;
  double best = 1e300;
  for (uint32_t t = 0; t < sh.tris.size(); ++t) {
    if (sh.closed[size_t(sh.shell_of[t])]) continue;
    const auto dist = crossing(scene, sh, t, p, d);
    if (!dist || *dist >= best) continue;
    best = *dist;
    hit.triangle = int(t);
    const glm::dvec3 front = glm::cross(cornerOf(scene, sh.tris[t], 1) - cornerOf(scene, sh.tris[t], 0),
                                        cornerOf(scene, sh.tris[t], 2) - cornerOf(scene, sh.tris[t], 0));
    hit.front = glm::dot(front, d) < 0;
  }
  return hit;
}

// Whether a closed shell stands among the fronts of open room surfaces (a desk in an office whose
// walls meet its windows at T-junctions, so that the office is no closed shell itself): most of
// the axis directions from its middle meet the front of an open group first. Other closed shells
// are looked through: their own orientation is what is being decided (a block of rooms all
// exported inside out show each other their fronts), and the furniture beside a desk is no room.
bool amongFronts(const Scene& scene, const Shells& sh, const glm::dvec3& middle) {
  static const glm::dvec3 directions[] = {
      {1, 0.013, 0.007},  {-1, 0.011, -0.009}, {0.012, 1, 0.008},
      {-0.007, -1, 0.01}, {0.009, -0.012, 1},  {-0.011, 0.006, -1}};
  int fronts = 0;
  for (const auto& d : directions) {
    const RayHit h = nearestOpenHit(scene, sh, middle, glm::normalize(d));
    fronts += h.triangle >= 0 && h.front;
  }
  return fronts >= 4;
}

glm::dvec3 closestOnTriangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                             const glm::dvec3& c) {
  // Ericson, Real-Time Collision Detection, 5.1.5: by the Voronoi region of p.
  const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const glm::dvec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const glm::dvec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  }
  const double denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

// The shells' triangles binned in a uniform grid, for "does any surface come within tol of p".
class TriangleGrid {
 public:
  TriangleGrid(const Scene& scene, const Shells& sh, double tol) : scene_(scene), sh_(sh), tol_(tol) {
    glm::dvec3 lo(1e300), hi(-1e300);
    for (const Ref& r : sh.tris) {
      for (int k = 0; k < 3; ++k) {
        lo = glm::min(lo, cornerOf(scene, r, k));
        hi = glm::max(hi, cornerOf(scene, r, k));
      }
    }
    const double extent = sh.tris.empty() ? 1.0 : std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
    cell_ = std::max(extent / 64, 4 * tol);
    for (uint32_t t = 0; t < sh.tris.size(); ++t) {
      glm::dvec3 a(1e300), b(-1e300);
      for (int k = 0; k < 3; ++k) {
        a = glm::min(a, cornerOf(scene, sh.tris[t], k));
        b = glm::max(b, cornerOf(scene, sh.tris[t], k));
      }
      const Key l = cellOf(a - tol), h = cellOf(b + tol);
      for (int64_t x = l.x; x <= h.x; ++x)
        for (int64_t y = l.y; y <= h.y; ++y)
          for (int64_t z = l.z; z <= h.z; ++z) cells_[Key{x, y, z}].push_back(t);
    }
  }
  bool touched(const glm::dvec3& p, uint32_t except) const {
    const auto it = cells_.find(cellOf(p));
    if (it == cells_.end()) return false;
    for (uint32_t t : it->second) {
      if (t == except) continue;
      const glm::dvec3 q = closestOnTriangle(p, cornerOf(scene_, sh_.tris[t], 0),
                                             cornerOf(scene_, sh_.tris[t], 1),
                                             cornerOf(scene_, sh_.tris[t], 2));
      if (glm::length(q - p) <= tol_) return true;
    }
    return false;
  }

 private:
  Key cellOf(const glm::dvec3& p) const {
    return {int64_t(std::floor(p.x / cell_)), int64_t(std::floor(p.y / cell_)),
            int64_t(std::floor(p.z / cell_))};
  }
  const Scene& scene_;
  const Shells& sh_;
  double tol_, cell_ = 1;
  std::unordered_map<Key, std::vector<uint32_t>, KeyHash> cells_;
};

double areaOf(const Scene& scene, const Shells& sh, size_t shell) {
  double a = 0;
  for (uint32_t t : sh.members[shell]) {
    a += 0.5 * glm::length(glm::cross(cornerOf(scene, sh.tris[t], 1) - cornerOf(scene, sh.tris[t], 0),
                                      cornerOf(scene, sh.tris[t], 2) - cornerOf(scene, sh.tris[t], 0)));
  }
  return a;
}

// Gaps to the sky: edges of a room's envelope that no other room surface comes within a
// centimetre of. A roof left out, a wall short of the ceiling, a face missing from a wall: the
// light of the sky would come in there as well as through the windows. A T-junction, a window
// set into a hole, walls that overlap at a corner: another surface touches the edge, which is no
// gap. The envelope is every open group of room surfaces, interior ones among them, that is at
// least a fifth the size of the largest group or has most of its open edges touched by others (a
// wall joined to its neighbours at T-junctions); a loose panel or shelf, touched along one edge
// at most, is not checked.
// Returns the number of envelopes (rooms that are not closed shells).
size_t reportGaps(const Scene& scene, const Shells& rooms, ModelReport& report) {
  constexpr double touch = 0.01, envelope_share = 0.2;
  const TriangleGrid grid(scene, rooms, touch);
  std::vector<double> area(rooms.members.size());
  double largest = 0;
  for (size_t s = 0; s < rooms.members.size(); ++s) {
    area[s] = areaOf(scene, rooms, s);
    largest = std::max(largest, area[s]);
  }
  size_t envelopes = 0, edges = 0;
  double length = 0, longest = 0;
  const Shells::Edge* example = nullptr;
  std::vector<uint32_t> surfaces;
  for (size_t s = 0; s < rooms.members.size(); ++s) {
    if (rooms.closed[s]) continue;
    bool interior = false;
    for (uint32_t t : rooms.members[s]) {
      interior = interior || scene.surfaces[rooms.tris[t].surface].role == Role::Interior;
    }
    if (!interior) continue;
    std::vector<const Shells::Edge*> open;
    double open_length = 0, all_length = 0;
    for (const Shells::Edge& e : rooms.open_edges[s]) {
      bool gap = false;
      for (double f : {0.1, 0.3, 0.5, 0.7, 0.9}) {
        gap = gap || !grid.touched(e.a + f * (e.b - e.a), e.triangle);
      }
      const double l = glm::length(e.b - e.a);
      all_length += l;
      if (!gap) continue;
      open.push_back(&e);
      open_length += l;
    }
    const bool stitched = open_length < 0.5 * all_length;
    if (area[s] < envelope_share * largest && !stitched) continue;
    ++envelopes;
    for (const Shells::Edge* e : open) {
      const double l = glm::length(e->b - e->a);
      ++edges;
      length += l;
      surfaces.push_back(rooms.tris[e->triangle].surface);
      if (l > longest) {
        longest = l;
        example = e;
      }
    }
  }
  if (edges == 0) return envelopes;
  std::sort(surfaces.begin(), surfaces.end());
  surfaces.erase(std::unique(surfaces.begin(), surfaces.end()), surfaces.end());
  std::string names;
  for (size_t i = 0; i < surfaces.size() && i < 3; ++i) names += (i ? ", " : "") + scene.surfaces[surfaces[i]].name;
  if (surfaces.size() > 3) names += " and " + std::to_string(surfaces.size() - 3) + " more";
  char buf[160];
  std::snprintf(buf, sizeof buf, "%zu edge(s), %.2f m in all,", edges, length);
  report.add(
             std::string("a gap to the outside: ") + buf + " of the room surfaces " + names +
                 " touch no other surface, e.g. from " + at(example->a) + " to " + at(example->b) +
                 "; daylight would enter there other than through a window (close the room, or "
                 "model the gap as an opening)");
  return envelopes;
}

// Rooms (and the objects in them) face the right way: a closed shell that no other closed shell
// encloses is a room, whose fronts face in; one inside a room is an object (a desk, a cabinet),
// whose fronts face out. Exterior shells (a neighbouring block, the building's skin) face out.
void orientShells(Scene& scene, ModelReport& report, bool fix) {
  Shells rooms = findShells(scene, roomRole, fix);
  size_t made_consistent = 0;
  for (const auto& [shell, n] : rooms.flipped_within) made_consistent += n;
  std::vector<size_t> closed;
  for (size_t s = 0; s < rooms.members.size(); ++s) {
    if (rooms.closed[s]) closed.push_back(s);
  }
  std::vector<glm::dvec3> lo(rooms.members.size()), hi(rooms.members.size());
  for (size_t s : closed) boundsOf(scene, rooms, s, lo[s], hi[s]);
  for (size_t s : closed) {
    bool enclosed = false;
    const glm::dvec3 probe = 0.5 * (lo[s] + hi[s]);
    for (size_t o : closed) {
      if (o == s) continue;
      if (glm::any(glm::lessThan(lo[s], lo[o] - 1e-9)) || glm::any(glm::greaterThan(hi[s], hi[o] + 1e-9))) continue;
      if (inside(scene, rooms, o, probe)) {
        enclosed = true;
        break;
      }
    }
    enclosed = enclosed || amongFronts(scene, rooms, probe);
    const double v = signedVolume(scene, rooms, s);
    const bool faces_out = v > 0;
    if (enclosed) {
      ++report.open_groups;  // an object in a room, counted with the other furniture
    } else {
      ++report.rooms;
    }
    if (faces_out == enclosed || v == 0) continue;
    const size_t n = rooms.members[s].size();
    if (fix) flipShell(scene, rooms, s);
    report.add(
               (enclosed ? "an object inside a room (" : "a closed room (") +
                   surfaceNames(scene, rooms, s) + ", " + std::to_string(n) + " triangles, around " +
                   at(0.5 * (lo[s] + hi[s])) + ") had its faces' fronts turned " +
                   (enclosed ? "inwards" : "outwards") +
                   (fix ? "; turned round (a room's faces must face into it, an object's out of it)"
                        : ""));
  }
  for (size_t s = 0; s < rooms.members.size(); ++s) {
    if (!rooms.closed[s]) ++report.open_groups;
  }
  report.envelope_groups = reportGaps(scene, rooms, report);
  if (made_consistent > 0) {
    std::vector<uint32_t> surfaces;
    for (uint32_t t : rooms.turned) surfaces.push_back(rooms.tris[t].surface);
    std::sort(surfaces.begin(), surfaces.end());
    surfaces.erase(std::unique(surfaces.begin(), surfaces.end()), surfaces.end());
    std::string names;
    for (size_t i = 0; i < surfaces.size() && i < 4; ++i) names += (i ? ", " : "") + scene.surfaces[surfaces[i]].name;
    if (surfaces.size() > 4) names += " and " + std::to_string(surfaces.size() - 4) + " more";
    report.add(std::to_string(made_consistent) + " triangle(s) of " + names +
                               " faced the other way from their neighbours in the same surface; "
                               "turned to agree with them");
  }
  Shells outside = findShells(scene, exteriorRole, fix);
  for (size_t s = 0; s < outside.members.size(); ++s) {
    if (!outside.closed[s] || signedVolume(scene, outside, s) >= 0) continue;
    glm::dvec3 l, h;
    boundsOf(scene, outside, s, l, h);
    if (fix) flipShell(scene, outside, s);
    report.add("a closed exterior shape (" + surfaceNames(scene, outside, s) +
                               ", around " + at(0.5 * (l + h)) +
                               ") had its faces' fronts turned inwards; turned round (the sun and "
                               "the sky light an exterior surface on its front)");
  }
}

}  // namespace

ModelReport checkModel(Scene& scene, const ModelCheckOptions& options) {
  ModelReport report;
  report.bounds_low = glm::dvec3(1e300);
  report.bounds_high = glm::dvec3(-1e300);
  report.rooms_low = glm::dvec3(1e300);
  report.rooms_high = glm::dvec3(-1e300);
  for (const Surface& s : scene.surfaces) {
    switch (s.role) {
      case Role::Interior: ++report.interior_surfaces; break;
      case Role::Exterior: ++report.exterior_surfaces; break;
      case Role::Window: ++report.windows; break;
      case Role::Opening: ++report.openings; break;
    }
    const Material& m = scene.materials[size_t(s.material)];
    if (!isTransition(s.role) && (m.luminance.x > 0 || m.luminance.y > 0 || m.luminance.z > 0)) {
      ++report.luminous_surfaces;
    }
    for (const Triangle& t : s.triangles) {
      for (const auto& p : t.p) {
        report.bounds_low = glm::min(report.bounds_low, p);
        report.bounds_high = glm::max(report.bounds_high, p);
        if (s.role != Role::Exterior) {
          report.rooms_low = glm::min(report.rooms_low, p);
          report.rooms_high = glm::max(report.rooms_high, p);
        }
      }
    }
  }
  if (scene.surfaces.empty()) report.bounds_low = report.bounds_high = glm::dvec3(0);
  if (report.rooms_low.x > report.rooms_high.x) {
    report.rooms_low = report.bounds_low;
    report.rooms_high = report.bounds_high;
  }
  for (const std::string& w : scene.warnings) report.add(w);
  orientShells(scene, report, options.fix_orientation);
  // Windows face the room once the room faces itself; their test casts rays and turns what it
  // finds, so it runs only where fixing is wanted.
  if (options.fix_orientation) {
    for (std::string& w : orientTransitions(scene)) report.add(std::move(w));
  }
  // A model far larger or smaller than a building in metres was probably written in other units.
  const glm::dvec3 size = report.bounds_high - report.bounds_low;
  const double extent = std::max({size.x, size.y, size.z});
  if (!scene.surfaces.empty() && (extent > 2000 || extent < 0.5)) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "the model is %.4g units across: implausible for metres; if it is in other units "
                  "give --units mm|cm|m|in|ft",
                  extent);
    report.add(buf);
  }
  return report;
}

std::vector<std::string> formatReport(const ModelReport& r) {
  std::vector<std::string> lines;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "model: %zu closed room(s), %zu open group(s) of room surfaces (%zu of them walls, "
                "floors or ceilings checked for gaps); %zu interior, %zu exterior surface(s), %zu "
                "window(s), %zu opening(s), %zu luminous",
                r.rooms, r.open_groups, r.envelope_groups, r.interior_surfaces, r.exterior_surfaces, r.windows,
                r.openings, r.luminous_surfaces);
  lines.push_back(buf);
  lines.push_back("bounds: " + at(r.bounds_low) + " to " + at(r.bounds_high) + " m");
  for (const ModelProblem& p : r.problems) lines.push_back("warning: " + p.message);
  if (r.problems.empty()) lines.push_back("no problems found");
  return lines;
}

}  // namespace dayflux
