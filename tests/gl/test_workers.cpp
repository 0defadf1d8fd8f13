// Item buffers drawn on several threads (radiosity/item_workers.h): every item is worked once,
// a worker's failure reaches the caller, and a solve and a set of daylight coefficients come out
// the same to the bit on one thread as on several, whichever worker drew which hemicube.
#include <doctest/doctest.h>

#include <atomic>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "annual/coefficients.h"
#include "core/error.h"
#include "daylight/pipeline.h"
#include "gl_fixture.h"
#include "radiosity/item_workers.h"
#include "street_scene.h"

using namespace dayflux;

namespace {

// The test street (street_scene.h: a room, its window, the skin, an overhang, the ground and
// the building across), its window under an operable blind: every kind of element the stages
// treat apart.
Scene blindStreet() {
  Scene scene = test::street().scene;
  for (Surface& s : scene.surfaces) {
    if (s.role == Role::Window) s.shade_group = 0;
  }
  scene.shade_groups.push_back({"blind", 0.1, 0.6, true, "test"});
  return scene;
}

SolveRequest settings(int threads) {
  SolveRequest r;
  r.scene_path = "<street>";
  r.mesh.element_size = 0.3;
  r.mesh.exterior_element_size = 2;
  r.solver.hemicube = 96;
  r.sensor_hemicube = 96;
  r.backend = test::testBackend();
  r.daylight.sky = "cie-clear";
  r.daylight.sky_given = true;
  r.daylight.sun_altitude = 35;
  r.daylight.sun_azimuth = 190;
  r.threads = threads;
  return r;
}

std::vector<Sensor> sensorsOf() {
  std::vector<Sensor> s;
  for (double x : {0.5, 2.0, 3.5}) {
    for (double z : {0.5, 2.5, 4.5}) s.push_back({{x, 0.8, z}, {0, 1, 0}});
  }
  s.push_back({{2, 1.5, 4.9}, {0, 0, 1}});   // facing the window from just inside it
  s.push_back({{2, 1.2, 8}, {0, 1, 0}});     // outdoors, in the street
  return s;
}

// The street's item scene on the test's context.
struct StreetItems {
  gl::Context& context = test::testContext();
  const Scene scene = blindStreet();
  const Mesh mesh = buildMesh(scene, settings(1).mesh);
  ItemScene items{context, scene, mesh};
};

// Draws the same hemicube as n items on the workers, each with its worker's copy of the item
// scene; checks every one against the caller's own, and returns which worker drew each.
std::vector<int> drawOnWorkers(ItemWorkers& workers, ItemScene& items, size_t n) {
  const HemicubeLayout layout(64);
  const glm::dvec3 eye(2, 1.2, 2.5);
  const Frame frame = Frame::fromNormal(glm::normalize(glm::dvec3(0.2, 0.3, 1)));
  std::vector<uint32_t> reference;
  items.renderHemicube(layout, eye, frame, DrawSet{}, reference);
  size_t seen = 0;
  for (uint32_t id : reference) seen += id != 0;
  CHECK(seen > reference.size() / 2);  // the room fills the view: a blank buffer proves nothing
  std::vector<std::vector<uint32_t>> drawn(n);
  std::vector<int> by(n, -1);
  workers.forEach(n, [&](int k, size_t i) {
    by[i] = k;
    workers.items(k).renderHemicube(layout, eye, frame, DrawSet{}, drawn[i]);
  });
  for (size_t i = 0; i < n; ++i) {
    CAPTURE(i);
    CHECK(drawn[i] == reference);
  }
  return by;
}

template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

}  // namespace

TEST_CASE("workers: every item is worked once, and a failure on any worker reaches the caller") {
  StreetItems s;
  ItemWorkers workers(s.items, s.context, s.scene, 3);
  REQUIRE(workers.size() == 3);
  CHECK(workers.startWarning().empty());
  std::vector<std::atomic<int>> calls(257);
  std::vector<std::atomic<int>> by_worker(3);
  size_t last_done = 0;
  workers.forEach(
      calls.size(),
      [&](int k, size_t i) {
        ++calls[i];
        ++by_worker[size_t(k)];
      },
      [&](size_t done) {
        CHECK(done >= last_done);
        last_done = done;
      });
  int wrong = 0;
  for (auto& c : calls) wrong += c.load() != 1;
  CHECK(wrong == 0);
  CHECK(last_done == calls.size());
  int total = 0;
  for (auto& w : by_worker) total += w.load();
  CHECK(total == int(calls.size()));

  // A throw on a worker's own thread (not the caller's) is rethrown here. The caller's thread
  // waits at item 0 until a worker has taken an item, so the workers surely get some.
  std::atomic<bool> worker_took{false};
  CHECK_THROWS_WITH(workers.forEach(100,
                                    [&](int k, size_t i) {
                                      if (k != 0) {
                                        worker_took = true;
                                        throw std::runtime_error("a worker failed");
                                      }
                                      while (i == 0 && !worker_took) std::this_thread::yield();
                                    }),
                    "a worker failed");
  // A throw on the caller's thread too, and a progress report that throws: the workers finish
  // the batch first, and stay usable.
  // (The workers hold on to their first items until it has, so that it surely takes one.)
  std::atomic<bool> caller_took{false};
  CHECK_THROWS_WITH(workers.forEach(100,
                                    [&](int k, size_t) {
                                      if (k == 0) {
                                        caller_took = true;
                                        throw std::runtime_error("the caller failed");
                                      }
                                      while (!caller_took) std::this_thread::yield();
                                    }),
                    "the caller failed");
  CHECK_THROWS_WITH(workers.forEach(
                        50, [&](int, size_t) {}, [&](size_t) { throw std::runtime_error("progress failed"); }),
                    "progress failed");
  std::atomic<int> after{0};
  workers.forEach(10, [&](int, size_t) { ++after; });
  CHECK(after.load() == 10);
}

TEST_CASE("workers: a worker whose context cannot be made is left out, and the rest work on") {
  StreetItems s;
  // Of workers 1..3, the second cannot make its context.
  ItemWorkers workers(s.items, s.context, s.scene, 4, [&](int k) -> std::unique_ptr<gl::Context> {
    if (k == 2) throw InternalError("no context for worker 2");
    return gl::createOffscreenContext(test::testBackend());
  });
  CHECK(workers.size() == 3);
  CHECK(workers.startWarning().find("only 3 of 4 GL worker contexts") != std::string::npos);
  CHECK(workers.startWarning().find("no context for worker 2") != std::string::npos);
  // The workers left are numbered 0..2, each drawing with its own scene.
  for (int k : drawOnWorkers(workers, s.items, 12)) {
    CHECK(k >= 0);
    CHECK(k < 3);
  }
  // None can: the caller works alone.
  ItemWorkers alone(s.items, s.context, s.scene, 3, [](int) -> std::unique_ptr<gl::Context> { throw InternalError("none"); });
  CHECK(alone.size() == 1);
  size_t count = 0;
  alone.forEach(7, [&](int k, size_t) {
    CHECK(k == 0);
    ++count;
  });
  CHECK(count == 7);
}

TEST_CASE("workers: each worker's copy of the item scene draws the caller's item buffer") {
  StreetItems s;
  ItemWorkers workers(s.items, s.context, s.scene, 3);
  drawOnWorkers(workers, s.items, 6);
}

TEST_CASE("workers: a solve reads the same bits on one thread and on three") {
  Progress quiet(true);
  for (bool closed : {false, true}) {
    CAPTURE(closed);
    SolveRequest one = settings(1), three = settings(3);
    if (closed) one.shade_states = three.shade_states = {{"blind", true}};
    const SolveResult a = solveScene(blindStreet(), one, quiet, sensorsOf());
    const SolveResult b = solveScene(blindStreet(), three, quiet, sensorsOf());
    REQUIRE(a.readings.size() == sensorsOf().size());
    REQUIRE(b.readings.size() == a.readings.size());
    double brightest = 0;
    for (size_t i = 0; i < a.readings.size(); ++i) {
      CAPTURE(i);
      CHECK(a.readings[i].illuminance == b.readings[i].illuminance);
      CHECK(a.readings[i].sun == b.readings[i].sun);
      CHECK(a.readings[i].status == b.readings[i].status);
      brightest = std::max(brightest, a.readings[i].illuminance);
    }
    CHECK(brightest > 100);  // daylight got in: equal zeros would prove nothing
    CHECK(sameBits(a.exitance, b.exitance));
    CHECK(a.interior.shots == b.interior.shots);
    CHECK(a.window_elements == b.window_elements);
  }
}

TEST_CASE("workers: daylight coefficients are the same bits on one thread and on three") {
  Progress quiet(true);
  const Scene scene = blindStreet();
  for (bool shaded : {false, true}) {
    CAPTURE(shaded);
    annual::CoefficientRequest q;
    q.sun_directions = {{0.3, -0.8, 0.52}, {-0.5, -0.6, 0.62}, {0.0, -0.9, 0.44}};
    for (auto& d : q.sun_directions) d = glm::normalize(d);
    q.sun_subdivision = 2;
    if (shaded) q.surface_states = surfaceStates(scene, [](int g) { return g == 0 ? TransitionState::Shaded : TransitionState::Clear; });
    q.solve = settings(1);
    const annual::Coefficients a = annual::computeCoefficients(scene, sensorsOf(), q, quiet);
    q.solve = settings(3);
    const annual::Coefficients b = annual::computeCoefficients(scene, sensorsOf(), q, quiet);
    double largest = 0;
    for (float v : a.sky) largest = std::max(largest, double(v));
    CHECK(largest > 0);
    CHECK(sameBits(a.sky, b.sky));
    CHECK(sameBits(a.ground, b.ground));
    CHECK(sameBits(a.sun, b.sun));
    CHECK(sameBits(a.direct, b.direct));
    CHECK(a.hemicubes == b.hemicubes);
    CHECK(a.projections == b.projections);
    REQUIRE(a.surroundings.size() == b.surroundings.size());
    for (size_t i = 0; i < a.surroundings.size(); ++i) CHECK(a.surroundings[i].enclosed == b.surroundings[i].enclosed);
  }
}
