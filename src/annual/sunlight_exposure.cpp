#include "annual/sunlight_exposure.h"

#include <algorithm>
#include <cmath>

#include "scene/orientation.h"

namespace dayflux::annual {

namespace {

glm::dvec3 normalOf(const Triangle& t) {
  const glm::dvec3 c = glm::cross(t.p[1] - t.p[0], t.p[2] - t.p[0]);
  const double len = glm::length(c);
  return len > 0 ? c / len : glm::dvec3(0);
}

// The area-weighted normal of a surface (its front, which for a window faces the room).
glm::dvec3 surfaceNormal(const Surface& s) {
  glm::dvec3 sum(0);
  for (const Triangle& t : s.triangles) sum += glm::cross(t.p[1] - t.p[0], t.p[2] - t.p[0]);
  const double len = glm::length(sum);
  return len > 0 ? sum / len : glm::dvec3(0, 0, 1);
}

// Moeller-Trumbore: the ray's distance to the triangle, or a negative number.
double hit(const glm::dvec3& o, const glm::dvec3& d, const Triangle& t) {
  const glm::dvec3 e1 = t.p[1] - t.p[0], e2 = t.p[2] - t.p[0];
  const glm::dvec3 p = glm::cross(d, e2);
  const double det = glm::dot(e1, p);
  if (std::abs(det) < 1e-14) return -1;
  const glm::dvec3 s = o - t.p[0];
  const double u = glm::dot(s, p) / det;
  if (u < 0 || u > 1) return -1;
  const glm::dvec3 q = glm::cross(s, e1);
  const double v = glm::dot(d, q) / det;
  if (v < 0 || u + v > 1) return -1;
  return glm::dot(e2, q) / det;
}

// The highest upward-facing interior surface under `p` (in plan), or p.y - 1.2 where none is.
double floorUnder(const Scene& scene, const glm::dvec3& p) {
  double best = -1e300;
  for (const Surface& s : scene.surfaces) {
    if (s.role != Role::Interior) continue;
    for (const Triangle& t : s.triangles) {
      if (normalOf(t).y < 0.95) continue;
      const double d = hit({p.x, p.y + 1e-6, p.z}, {0, -1, 0}, t);
      if (d >= 0) best = std::max(best, p.y + 1e-6 - d);
    }
  }
  return best > -1e299 ? best : p.y - 1.2;
}

}  // namespace

glm::dvec3 sunlightReferencePoint(const Scene& scene, size_t si) {
  const Surface& s = scene.surfaces[si];
  const glm::dvec3 n = surfaceNormal(s);
  glm::dvec3 across = glm::cross(glm::dvec3(0, 1, 0), n);
  across = glm::length(across) > 1e-9 ? glm::normalize(across) : glm::dvec3(1, 0, 0);
  double a_lo = 1e300, a_hi = -1e300, sill = 1e300, head = -1e300;
  glm::dvec3 anchor = s.triangles.front().p[0];
  for (const Triangle& t : s.triangles) {
    for (const glm::dvec3& p : t.p) {
      a_lo = std::min(a_lo, glm::dot(p - anchor, across));
      a_hi = std::max(a_hi, glm::dot(p - anchor, across));
      sill = std::min(sill, p.y);
      head = std::max(head, p.y);
    }
  }
  glm::dvec3 p = anchor + 0.5 * (a_lo + a_hi) * across;
  // On the window's plane at the sill's height, then up as the standard asks.
  p += n * glm::dot(anchor - p, n);
  p.y = sill;
  const double floor = floorUnder(scene, p + 0.5 * n);
  const double height = std::max(floor + 1.2, sill + 0.3);
  p.y = std::min(height, head - 0.01);
  // Back onto the plane along the horizontal (a sloping window's plane moves with height).
  const glm::dvec3 flat = glm::dvec3(n.x, 0, n.z);
  if (std::abs(n.y) > 1e-9 && glm::dot(flat, n) > 1e-9) p += flat * (glm::dot(anchor - p, n) / glm::dot(flat, n));
  return p;
}

bool SunTracer::seen(size_t s, const glm::dvec3& point, const glm::dvec3& to_sun) const {
  if (glm::dot(to_sun, normals_[s]) >= 0) return false;  // the sun is on the room's side
  const glm::dvec3 origin = point + 1e-4 * to_sun;
  for (size_t k = 0; k < scene_.surfaces.size(); ++k) {
    const Surface& other = scene_.surfaces[k];
    if (isTransition(other.role) || !boxes_[k].crossedBy(origin, to_sun)) continue;  // glazing lets the sun through
    for (const Triangle& t : other.triangles) {
      if (hit(origin, to_sun, t) > 0) return false;
    }
  }
  return true;
}

SunTracer::SunTracer(const Scene& scene) : scene_(scene) {
  for (const Surface& s : scene.surfaces) {
    normals_.push_back(surfaceNormal(s));
    Box b;
    for (const Triangle& t : s.triangles) {
      for (const glm::dvec3& p : t.p) {
        b.lo = glm::min(b.lo, p);
        b.hi = glm::max(b.hi, p);
      }
    }
    boxes_.push_back(b);
  }
}

bool SunTracer::Box::crossedBy(const glm::dvec3& o, const glm::dvec3& d) const {
  double t0 = 0, t1 = 1e300;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-15) {
      if (o[a] < lo[a] - 1e-9 || o[a] > hi[a] + 1e-9) return false;
      continue;
    }
    double ta = (lo[a] - 1e-9 - o[a]) / d[a], tb = (hi[a] + 1e-9 - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

SunlightExposure sunlightExposure(const Scene& scene, const EpwLocation& location, double north, int year,
                                  int month, int day, double minimum_altitude_deg) {
  SunlightExposure out;
  out.year = year;
  out.month = month;
  out.day = day;
  out.minimum_altitude_deg = minimum_altitude_deg;
  const en17037::SunlightSite site = en17037::sunlightSite(location);
  const Orientation orientation(north);
  const SunTracer tracer(scene);
  std::vector<size_t> windows;
  std::vector<glm::dvec3> points;
  for (size_t s = 0; s < scene.surfaces.size(); ++s) {
    const Surface& surface = scene.surfaces[s];
    if (!isTransition(surface.role) || surface.triangles.empty()) continue;
    if (std::abs(surfaceNormal(surface).y) > 0.5) continue;  // a roof light
    windows.push_back(s);
    points.push_back(sunlightReferencePoint(scene, s));
  }
  for (size_t w = 0; w < windows.size(); ++w) {
    WindowSunlight r{scene.surfaces[windows[w]].name, points[w], 0, en17037::Recommendation::NotMet};
    r.hours = en17037::sunlightExposureHours(site, year, month, day, [&](const sky::Enu& sun) {
      return tracer.seen(windows[w], points[w], glm::normalize(orientation.toScene(sun)));
    }, minimum_altitude_deg);
    r.level = en17037::sunlightLevel(r.hours);
    out.windows.push_back(r);
  }
  // The hours when any of `which` windows sees the sun.
  auto joined = [&](const std::vector<size_t>& which) {
    return en17037::sunlightExposureHours(site, year, month, day, [&](const sky::Enu& sun) {
      const glm::dvec3 d = glm::normalize(orientation.toScene(sun));
      for (size_t w : which) {
        if (tracer.seen(windows[w], points[w], d)) return true;
      }
      return false;
    }, minimum_altitude_deg);
  };
  std::vector<size_t> all;
  for (size_t w = 0; w < windows.size(); ++w) {
    all.push_back(w);
    const std::string& room = scene.surfaces[windows[w]].room;
    auto it = std::find_if(out.rooms.begin(), out.rooms.end(), [&](const RoomSunlight& r) { return r.room == room; });
    if (it == out.rooms.end()) it = out.rooms.insert(out.rooms.end(), RoomSunlight{room, {}, 0, {}});
    it->windows.push_back(w);
  }
  for (RoomSunlight& r : out.rooms) {
    r.hours = r.windows.size() == 1 ? out.windows[r.windows[0]].hours : joined(r.windows);
    r.level = en17037::sunlightLevel(r.hours);
  }
  out.hours = joined(all);
  out.level = en17037::sunlightLevel(out.hours);
  return out;
}

}  // namespace dayflux::annual
