// Interreflection in daylit rooms against an independent method: the brute-force Monte Carlo
// path tracer of tests/path_tracer.h (which shares no code with the engine) on two rooms with
// reflective surfaces, under the uniform and the CIE overcast skies. The radiosity illuminance
// at the sensors must lie within 2 % mean and 5 % max of the tracer's, with the tracer's own
// standard error small enough (asserted below 1 %, aimed at 0.4 %) for that to mean something.
//
// What both methods are given, so that they model the same thing:
//  * the same rectangles: walls single-sided facing into the room, their outsides absent;
//  * windows with the pane's angular transmittance (exact Fresnel, n = 1.52, Tn the normal
//    transmittance), no frame, and no reflection off the pane back into the room (the engine's
//    glass has no reflectance and the interior solve does not receive on windows);
//  * a hard horizon: the sky's luminance above it, the virtual ground below it with luminance
//    rho_g E_h / pi (E_h = the sky's unobstructed horizontal illuminance, no sun).
#include <doctest/doctest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "daylight/pipeline.h"
#include "escape_check.h"
#include "gl_fixture.h"
#include "path_tracer.h"
#include "scene_builder.h"
#include "validation_log.h"

using namespace dayflux;

namespace {
const test::ValidationCase kMonteCarlo{
    "Interreflection", "daylit rooms against a path tracer",
    "sensors in a side-lit glazed room and a roof-lit room with reflective surfaces, uniform and CIE overcast skies: within 2 % mean and 5 % max of the tracer",
    "a brute-force Monte Carlo path tracer written in tests/ (no engine code), whose standard error is below 0.4 %"};
}  // namespace

namespace {

using glm::dvec3;

constexpr double kHorizontalLux = 10000;
constexpr double kGroundReflectance = 0.2;

enum class Face { Opaque, Window, Opening };

// One rectangle of a room, described once and handed to both methods.
struct Rect {
  dvec3 origin, u, v;  // front faces u x v, as in SceneBuilder and mc::Quad
  Face face = Face::Opaque;
  double reflectance = 0;
};

struct Room {
  std::string name;
  std::vector<Rect> rects;
  double normal_transmittance = 0;  // of the glazing of any Window rect
  double ior = 1.52;
  std::vector<dvec3> sensors;       // at the work plane, facing up
};

// The rectangle origin + [0,1]u + [0,1]v less the hole [a0,a1] x [b0,b1] (fractions of u and
// v), as up to eight opaque pieces, plus the hole itself as `hole` (same front side).
void withHole(std::vector<Rect>& out, dvec3 o, dvec3 u, dvec3 v, double a0, double a1, double b0,
              double b1, double reflectance, Face hole) {
  const double as[] = {0, a0, a1, 1}, bs[] = {0, b0, b1, 1};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (as[i + 1] <= as[i] || bs[j + 1] <= bs[j]) continue;
      Rect r{o + u * as[i] + v * bs[j], u * (as[i + 1] - as[i]), v * (bs[j + 1] - bs[j]),
             Face::Opaque, reflectance};
      if (i == 1 && j == 1) {
        r.face = hole;
        r.reflectance = 0;
      }
      out.push_back(r);
    }
  }
}

// Four inward faces of the box [0,W] x [0,H] x [0,D] (y up): the floor and the walls x = 0,
// x = W and z = D. Each room adds its ceiling and its wall z = 0, one of them with the hole.
struct BoxSpec {
  double w, h, d;
  double floor, walls, ceiling;
};

std::vector<Rect> box(const BoxSpec& b) {
  const dvec3 X(b.w, 0, 0), Y(0, b.h, 0), Z(0, 0, b.d), O(0);
  return {
      {O, Z, X, Face::Opaque, b.floor},        // floor, facing +y
      {O, Y, Z, Face::Opaque, b.walls},        // x = 0, facing +x
      {O + X, Z, Y, Face::Opaque, b.walls},    // x = W, facing -x
      {O + Z, Y, X, Face::Opaque, b.walls},    // z = D, facing -z
  };
}

// (A) 4 m wide (x), 6 m deep (z), 2.8 m high; floor 0.2, walls 0.5, ceiling 0.7; a glazed
// 2.4 x 1.3 m side window in the wall z = 0, sill 0.9 m, Tn = 0.8, n = 1.52.
Room sideLitRoom() {
  Room room;
  room.name = "side-lit, glazed";
  const BoxSpec b{4, 2.8, 6, 0.2, 0.5, 0.7};
  room.rects = box(b);
  room.rects.push_back({{0, b.h, 0}, {b.w, 0, 0}, {0, 0, b.d}, Face::Opaque, b.ceiling});
  withHole(room.rects, {0, 0, 0}, {b.w, 0, 0}, {0, b.h, 0}, 0.8 / b.w, 3.2 / b.w, 0.9 / b.h,
           2.2 / b.h, b.walls, Face::Window);
  room.normal_transmittance = 0.8;
  // Spread from the window to the back wall, clear of the walls and of the elements' edges.
  room.sensors = {{1.13, 0.85, 0.77}, {2.41, 0.85, 1.62}, {3.29, 0.85, 0.93}, {0.63, 0.85, 3.07},
                  {2.07, 0.85, 2.83}, {3.37, 0.85, 4.41}, {1.21, 0.85, 4.87}, {2.07, 0.85, 5.37}};
  return room;
}

// (B) 5 m wide (x), 4 m deep (z), 3.2 m high; floor 0.3, walls 0.6, ceiling 0.8; an unglazed
// 1.2 x 1.2 m roof light off the centre (x 2.9-4.1, z 0.9-2.1).
Room roofLitRoom() {
  Room room;
  room.name = "roof-lit, unglazed";
  const BoxSpec b{5, 3.2, 4, 0.3, 0.6, 0.8};
  room.rects = box(b);
  room.rects.push_back({{0, 0, 0}, {b.w, 0, 0}, {0, b.h, 0}, Face::Opaque, b.walls});  // z = 0
  withHole(room.rects, {0, b.h, 0}, {b.w, 0, 0}, {0, 0, b.d}, 2.9 / b.w, 4.1 / b.w, 0.9 / b.d,
           2.1 / b.d, b.ceiling, Face::Opening);
  room.sensors = {{3.47, 0.85, 1.53}, {2.21, 0.85, 1.17}, {4.43, 0.85, 3.29}, {0.71, 0.85, 0.63},
                  {1.37, 0.85, 2.61}, {2.83, 0.85, 3.41}, {0.59, 0.85, 3.47}, {4.39, 0.85, 0.57}};
  return room;
}

Scene radiosityScene(const Room& room) {
  test::SceneBuilder sb;
  const int glass = sb.glass(room.normal_transmittance > 0 ? room.normal_transmittance : 0.8,
                             room.ior);
  const int black = sb.material(dvec3(0));
  for (const Rect& r : room.rects) {
    switch (r.face) {
      case Face::Opaque:
        sb.rectangle(r.origin, r.u, r.v, sb.material(dvec3(r.reflectance)));
        break;
      case Face::Window:
        sb.rectangle(r.origin, r.u, r.v, glass, Role::Window, "window");
        break;
      case Face::Opening:
        sb.rectangle(r.origin, r.u, r.v, black, Role::Opening, "opening");
        break;
    }
  }
  return sb.build();
}

mc::Scene tracerScene(const Room& room, const mc::Pane& pane) {
  mc::Scene s;
  for (const Rect& r : room.rects) {
    mc::Quad q;
    q.origin = r.origin;
    q.u = r.u;
    q.v = r.v;
    q.reflectance = r.reflectance;
    if (r.face == Face::Window) {
      q.kind = mc::Kind::Window;
      q.pane = &pane;
    } else if (r.face == Face::Opening) {
      q.kind = mc::Kind::Opening;
    }
    s.add(q);
  }
  return s;
}

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// Paths in batches until the relative standard error is at most 0.4 % (or a cap): the far
// corners of a side-lit room need several times the paths of the points near the window.
mc::Estimate traceSensor(const mc::Scene& scene, const mc::Outside& outside, const dvec3& p,
                         uint64_t seed) {
  const long batch = 250000, cap = 4000000;
  mc::Accumulator all;
  mc::Rng rng(seed);
  for (long n = 0; n < cap; n += batch) {
    for (long i = 0; i < batch; ++i) {
      all.add(mc::kPi *
              mc::radiance(scene, outside, p, mc::cosineDirection({0, 1, 0}, rng), -1, rng));
    }
    if (all.estimate().relativeError() <= 0.004) break;
  }
  return all.estimate();
}

struct Comparison {
  double mean_abs = 0, max_abs = 0, max_rel_se = 0;
};

struct Comparisons {
  Comparison exact_view, hemicube_only;  // sensors with and without the exact credit
};

SolveResult solveRoom(const Room& room, mc::SkyModel sky, double solver_tolerance,
                      bool exact_view, const std::vector<Sensor>& sensors) {
  SolveRequest r;
  r.scene_path = "<mc comparison>";
  r.daylight.sky = sky == mc::SkyModel::Uniform ? "uniform" : "cie-overcast";
  r.daylight.sky_given = true;
  r.daylight.diffuse_horizontal_lux = kHorizontalLux;
  r.daylight.ground_reflectance = kGroundReflectance;
  r.mesh.element_size = 0.25;
  r.solver.tolerance = solver_tolerance;
  r.sensor_exact = exact_view;
  r.backend = test::testBackend();
  Progress quiet(true);
  SolveResult result = solveScene(radiosityScene(room), r, quiet, sensors);
  test::checkEscapeIsThroughTransitions(result, r, room.name.c_str());
  return result;
}

Comparison against(const SolveResult& result, const std::vector<mc::Estimate>& traced,
                   const Room& room, const char* label) {
  std::printf("mc:   %s\n", label);
  std::printf("mc:   sensor (x, z)    radiosity lx   tracer lx     SE lx   SE %%    diff %%\n");
  Comparison c;
  REQUIRE(result.readings.size() == room.sensors.size());
  for (size_t i = 0; i < room.sensors.size(); ++i) {
    const double rad = result.readings[i].illuminance;
    const mc::Estimate& e = traced[i];
    const double diff = rad / e.mean - 1;
    std::printf("mc:   (%4.2f, %4.2f)  %12.2f  %11.2f  %8.2f  %5.2f  %+7.2f\n", room.sensors[i].x,
                room.sensors[i].z, rad, e.mean, e.standard_error, 100 * e.relativeError(),
                100 * diff);
    test::logValidation(kMonteCarlo, room.name + ", " + label + ", sensor " + std::to_string(i), rad, e.mean, 0.05);
    c.mean_abs += std::fabs(diff) / double(room.sensors.size());
    c.max_abs = std::max(c.max_abs, std::fabs(diff));
    c.max_rel_se = std::max(c.max_rel_se, e.relativeError());
  }
  std::printf("mc:   mean |diff| %.2f %%, max |diff| %.2f %%, max SE %.2f %%\n", 100 * c.mean_abs,
              100 * c.max_abs, 100 * c.max_rel_se);
  std::fflush(stdout);
  return c;
}

Comparisons compare(const Room& room, mc::SkyModel sky, double solver_tolerance) {
  const bool uniform = sky == mc::SkyModel::Uniform;
  std::vector<Sensor> sensors;
  for (const dvec3& p : room.sensors) sensors.push_back({p, {0, 1, 0}});

  auto t0 = std::chrono::steady_clock::now();
  const SolveResult exact = solveRoom(room, sky, solver_tolerance, true, sensors);
  const double radiosity_s = seconds(t0);
  const SolveResult cells = solveRoom(room, sky, solver_tolerance, false, sensors);

  t0 = std::chrono::steady_clock::now();
  const mc::Pane pane(room.normal_transmittance > 0 ? room.normal_transmittance : 0.8, room.ior);
  const mc::Scene scene = tracerScene(room, pane);
  const mc::Outside outside{sky, kHorizontalLux, kGroundReflectance};
  std::vector<mc::Estimate> traced;
  for (size_t i = 0; i < room.sensors.size(); ++i) {
    traced.push_back(traceSensor(scene, outside, room.sensors[i], 1000 * (uniform ? 1 : 2) + i));
  }
  const double tracer_s = seconds(t0);

  std::printf("\nmc: %s room, %s sky (radiosity %.1f s, %.1f %% unshot; tracer %.1f s)\n",
              room.name.c_str(), uniform ? "uniform" : "CIE overcast", radiosity_s,
              100 * exact.interior.unshot / std::max(exact.interior.injected, 1e-300), tracer_s);
  return {against(exact, traced, room, "sensors with the exact credit for elements in full view"),
          against(cells, traced, room, "sensors from the hemicube's cells and rays alone")};
}

void checkRoom(const Room& room) {
  for (mc::SkyModel sky : {mc::SkyModel::Uniform, mc::SkyModel::CieOvercast}) {
    CAPTURE(room.name);
    CAPTURE(sky == mc::SkyModel::Uniform ? "uniform" : "cie-overcast");
    const Comparisons both = compare(room, sky, 0.01);
    for (const Comparison& c : {both.exact_view, both.hemicube_only}) {
      CHECK(c.max_rel_se < 0.01);
      CHECK(c.mean_abs <= 0.02);
      CHECK(c.max_abs <= 0.05);
    }
  }
}

}  // namespace

TEST_CASE("mc: side-lit room with glazing, uniform and CIE overcast skies, against a path tracer") {
  test::testContext();
  checkRoom(sideLitRoom());
}

TEST_CASE("mc: roof-lit room with an unglazed opening, uniform and CIE overcast skies, against a path tracer") {
  test::testContext();
  checkRoom(roofLitRoom());
}
