// Thin occluders between a sensor and a window: mullions, glazing bars, a grille, louvres, the
// slats of a venetian blind modelled as geometry. A sensor credits an element in full view with
// its exact form factor; that must never happen for an element with anything in front of it.
// Each case: a black room, an opening in the facade, bars 1 to 5 cm wide, 10 to 50 cm apart, 1 to
// 20 cm inside the opening, under the uniform and the CIE overcast sky, against the opening less
// each bar's shadow on the opening plane (central projection from the sensor), integrated
// exactly: every bar spans the opening, so its shadow is a band across it, and what stays
// visible is the product of the free intervals in x and in y, each integrated by Gauss-Legendre.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "analytic.h"
#include "daylight/pipeline.h"
#include "daylight/sun_beam.h"
#include "radiosity/item_scene.h"
#include "gl_fixture.h"
#include "scene_builder.h"
#include "validation_log.h"

using namespace dayflux;

namespace {
const test::ValidationCase kGrilles{
    "Thin occluders", "grilles, louvres and a blind in front of an opening",
    "six sensors behind bars, mullions, slats, a 45-degree blind and a grille (1-5 cm wide, 10-50 cm apart, 1-20 cm inside) in front of a 2 x 1.5 m opening in a black room, uniform and CIE overcast",
    "the opening less each bar's shadow on its plane (central projection from the sensor), integrated by Gauss-Legendre over the free rectangles, checked against Lambert's formula"};
}  // namespace

namespace {

enum class Sky { Uniform, Overcast };

// The opening: x in [-1, 1], y in [1, 2.5], in the wall z = 0; the room is z > 0.
constexpr double kX0 = -1, kX1 = 1, kY0 = 1, kY1 = 2.5;

// A bar across the opening at depth `inside` (z) from the opening plane: vertical bars span y,
// horizontal ones span x. `width` is across the bar; `tilt` (degrees, horizontal bars only)
// turns the strip about its long axis out of the opening's plane, as a blind's slats are.
struct Bar {
  bool vertical;
  double centre;  // x of a vertical bar, y of a horizontal one
  double width, inside, tilt = 0;
};

struct Grille {
  std::string name;
  std::vector<Bar> bars;
};

std::vector<Bar> rowOfBars(bool vertical, double width, double spacing, double inside,
                           double tilt = 0) {
  std::vector<Bar> bars;
  const double lo = vertical ? kX0 : kY0, hi = vertical ? kX1 : kY1;
  // Centred on the opening, so the row is symmetric and both edges get part of a gap.
  const int n = int(std::floor((hi - lo) / spacing));
  const double first = 0.5 * (lo + hi) - 0.5 * (n - 1) * spacing;
  for (int k = 0; k < n; ++k) bars.push_back({vertical, first + k * spacing, width, inside, tilt});
  return bars;
}

// The bar's two long edges (a point on each, in the plane y-z for a horizontal bar or x-z for a
// vertical one).
void barEdges(const Bar& b, glm::dvec2 edge[2]) {
  const double t = b.tilt * 3.14159265358979323846 / 180;
  const double half = 0.5 * b.width;
  // (across-coordinate, z)
  edge[0] = {b.centre - half * std::cos(t), b.inside - half * std::sin(t)};
  edge[1] = {b.centre + half * std::cos(t), b.inside + half * std::sin(t)};
}

Scene grilleRoom(const Grille& g) {
  test::SceneBuilder sb;
  const int black = sb.material(glm::dvec3(0));
  const double W = 6, D = 6, H = 3.5;
  sb.rectangle({-3, 0, 0}, {0, 0, D}, {W, 0, 0}, black);
  sb.rectangle({-3, H, 0}, {W, 0, 0}, {0, 0, D}, black);
  sb.rectangle({-3, 0, 0}, {0, H, 0}, {0, 0, D}, black);
  sb.rectangle({3, 0, 0}, {0, 0, D}, {0, H, 0}, black);
  sb.rectangle({-3, 0, D}, {0, H, 0}, {W, 0, 0}, black);
  sb.rectangleWithHole({-3, 0, 0}, {W, 0, 0}, {0, H, 0}, (3 + kX0) / W, (3 + kX1) / W, kY0 / H,
                       kY1 / H, black);
  sb.rectangle({kX0, kY0, 0}, {kX1 - kX0, 0, 0}, {0, kY1 - kY0, 0}, black, Role::Opening, "opening");
  // The bars reach 0.3 m past the opening on both ends, so only their long edges cast shadows
  // on it.
  for (const Bar& b : g.bars) {
    glm::dvec2 e[2];
    barEdges(b, e);
    if (b.vertical) {
      const glm::dvec3 p(e[0].x, kY0 - 0.3, e[0].y), q(e[1].x, kY0 - 0.3, e[1].y);
      sb.rectangle(p, glm::dvec3(0, kY1 - kY0 + 0.6, 0), q - p, black, Role::Interior, "bar");
    } else {
      const glm::dvec3 p(kX0 - 0.3, e[0].x, e[0].y), q(kX0 - 0.3, e[1].x, e[1].y);
      sb.rectangle(p, q - p, glm::dvec3(kX1 - kX0 + 0.6, 0, 0), black, Role::Interior, "slat");
    }
  }
  return sb.build();
}

double skyOverHorizontal(Sky sky, const glm::dvec3& d) {
  if (d.y <= 0) return 0;
  if (sky == Sky::Uniform) return 1 / 3.14159265358979323846;
  return (1 + 2 * d.y) / 3 / (7 * 3.14159265358979323846 / 9);
}

// Intervals of [lo, hi] not covered by `bands`.
std::vector<std::pair<double, double>> freeIntervals(double lo, double hi,
                                                      std::vector<std::pair<double, double>> bands) {
  std::sort(bands.begin(), bands.end());
  std::vector<std::pair<double, double>> out;
  double at = lo;
  for (const auto& [a, b] : bands) {
    if (a > at) out.push_back({at, std::min(a, hi)});
    at = std::max(at, b);
    if (at >= hi) break;
  }
  if (at < hi) out.push_back({at, hi});
  out.erase(std::remove_if(out.begin(), out.end(), [](auto& i) { return i.second <= i.first; }),
            out.end());
  return out;
}

// What the sensor at p (normal n) sees of the opening past the bars: the free rectangles.
struct Visible {
  std::vector<std::pair<double, double>> xs, ys;
};

Visible visibleOpening(const Grille& g, const glm::dvec3& p) {
  std::vector<std::pair<double, double>> x_bands, y_bands;
  for (const Bar& b : g.bars) {
    glm::dvec2 e[2];
    barEdges(b, e);
    // A point at across-coordinate a and depth z projects from p onto z = 0 at
    // p_a + (a - p_a) p.z / (p.z - z).
    const double pa = b.vertical ? p.x : p.y;
    double s[2];
    for (int k = 0; k < 2; ++k) s[k] = pa + (e[k].x - pa) * p.z / (p.z - e[k].y);
    (b.vertical ? x_bands : y_bands).push_back({std::min(s[0], s[1]), std::max(s[0], s[1])});
  }
  return {freeIntervals(kX0, kX1, x_bands), freeIntervals(kY0, kY1, y_bands)};
}

// Illuminance over the sky's horizontal illuminance, through the visible rectangles, by an
// 8-point Gauss-Legendre rule on pieces at most 2 cm long.
double referenceShare(const Visible& v, Sky sky, const glm::dvec3& p, const glm::dvec3& n) {
  static const double x8[] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                              -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                              0.7966664774136267,  0.9602898564975363};
  static const double w8[] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                              0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                              0.2223810344533745, 0.1012285362903763};
  auto pieces = [](const std::vector<std::pair<double, double>>& iv) {
    std::vector<std::pair<double, double>> out;
    for (const auto& [a, b] : iv) {
      const int k = std::max(1, int(std::ceil((b - a) / 0.02)));
      for (int i = 0; i < k; ++i) out.push_back({a + (b - a) * i / k, a + (b - a) * (i + 1) / k});
    }
    return out;
  };
  const auto xs = pieces(v.xs), ys = pieces(v.ys);
  double e = 0;
  for (const auto& [x0, x1] : xs) {
    for (const auto& [y0, y1] : ys) {
      for (int i = 0; i < 8; ++i) {
        for (int j = 0; j < 8; ++j) {
          const glm::dvec3 q(0.5 * (x0 + x1) + 0.5 * (x1 - x0) * x8[i],
                             0.5 * (y0 + y1) + 0.5 * (y1 - y0) * x8[j], 0);
          const glm::dvec3 d = q - p;
          const double r2 = glm::dot(d, d);
          const glm::dvec3 dir = d / std::sqrt(r2);
          const double cos_p = glm::dot(dir, n), cos_w = std::abs(dir.z);
          if (cos_p <= 0) continue;
          e += skyOverHorizontal(sky, dir) * cos_p * cos_w / r2 * w8[i] * w8[j] * 0.25 *
               (x1 - x0) * (y1 - y0);
        }
      }
    }
  }
  return e;
}

std::vector<Sensor> sensors() {
  return {{{0, 0.85, 0.8}, {0, 1, 0}},   {{-0.7, 0.85, 1.5}, {0, 1, 0}},
          {{0.45, 0.85, 2.5}, {0, 1, 0}}, {{-1.6, 0.85, 3.7}, {0, 1, 0}},
          {{0.3, 1.6, 3.0}, {0, 0, -1}},  {{1.2, 1.2, 1.8}, {-0.3, 0.4, -0.866}}};
}

std::vector<Grille> grilles() {
  std::vector<Grille> g;
  g.push_back({"vertical bars 3 cm, 10 cm apart, 5 cm inside", rowOfBars(true, 0.03, 0.10, 0.05)});
  g.push_back({"vertical bars 1 cm, 25 cm apart, 1 cm inside", rowOfBars(true, 0.01, 0.25, 0.01)});
  g.push_back({"vertical mullions 5 cm, 50 cm apart, 20 cm inside", rowOfBars(true, 0.05, 0.50, 0.20)});
  g.push_back({"horizontal slats 5 cm, 20 cm apart, 20 cm inside", rowOfBars(false, 0.05, 0.20, 0.20)});
  g.push_back({"blind: slats 4 cm at 45 degrees, 10 cm apart, 10 cm inside",
               rowOfBars(false, 0.04, 0.10, 0.10, 45)});
  Grille grid{"grille: 2 cm bars, 15 cm (vertical) and 30 cm (horizontal) apart, 3 cm inside",
              rowOfBars(true, 0.02, 0.15, 0.03)};
  const auto slats = rowOfBars(false, 0.02, 0.30, 0.03);
  grid.bars.insert(grid.bars.end(), slats.begin(), slats.end());
  g.push_back(grid);
  return g;
}

SolveRequest request(Sky sky, bool exact_view) {
  SolveRequest r;
  r.scene_path = "<thin occluders>";
  r.daylight.sky = sky == Sky::Uniform ? "uniform" : "cie-overcast";
  r.daylight.sky_given = true;
  r.daylight.diffuse_horizontal_lux = 10000;
  r.daylight.ground_reflectance = 0;
  r.mesh.element_size = 0.25;
  r.sensor_exact = exact_view;
  r.backend = test::testBackend();
  return r;
}

void checkGrilles(bool exact_view) {
  const auto s = sensors();
  double worst = 0;
  for (const Grille& g : grilles()) {
    CAPTURE(g.name);
    const Scene scene = grilleRoom(g);
    for (Sky sky : {Sky::Uniform, Sky::Overcast}) {
      CAPTURE(sky == Sky::Uniform ? "uniform" : "cie-overcast");
      Progress quiet(true);
      const SolveResult r = solveScene(scene, request(sky, exact_view), quiet, s);
      REQUIRE(r.readings.size() == s.size());
      for (size_t i = 0; i < s.size(); ++i) {
        CAPTURE(i);
        const double expected =
            referenceShare(visibleOpening(g, s[i].position), sky, s[i].position, s[i].direction);
        const double got = r.readings[i].illuminance / 10000;
        worst = std::max(worst, std::abs(got / expected - 1));
        CHECK_VALIDATION(kGrilles,
                         std::string(exact_view ? "" : "hemicube only, ") + g.name + ", " +
                             (sky == Sky::Uniform ? "uniform" : "overcast") + ", sensor " + std::to_string(i),
                         got, expected, 0.02);
      }
    }
  }
  std::printf("thin occluders (%s): worst sensor %.2f %%\n",
              exact_view ? "exact view on" : "exact view off", 100 * worst);
}

}  // namespace

TEST_CASE("thin occluders: the reference integration reproduces the bare opening and Lambert's formula") {
  const auto s = sensors();
  const Grille bare{"none", {}};
  const Grille bars{"bars", rowOfBars(true, 0.03, 0.10, 0.05)};
  for (const Sensor& sensor : s) {
    CAPTURE(sensor.position.z);
    // No bars: the whole opening, by Lambert's contour integral (uniform sky: E / E_h = F).
    const double bare_ff = test::pointToPolygon(
        sensor.position, sensor.direction,
        {{kX0, kY0, 0}, {kX1, kY0, 0}, {kX1, kY1, 0}, {kX0, kY1, 0}});
    if (sensor.direction.y == 1) {
      CHECK(referenceShare(visibleOpening(bare, sensor.position), Sky::Uniform, sensor.position,
                           sensor.direction) == doctest::Approx(bare_ff).epsilon(1e-6).scale(0));
    }
    // With bars, the sum of the free rectangles' form factors, each by the contour integral.
    const Visible v = visibleOpening(bars, sensor.position);
    double ff = 0;
    for (const auto& [x0, x1] : v.xs) {
      for (const auto& [y0, y1] : v.ys) {
        std::vector<glm::dvec3> rect{{x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}};
        bool above = true;
        for (const auto& c : rect) above = above && glm::dot(c - sensor.position, sensor.direction) > 0;
        if (above) ff += test::pointToPolygon(sensor.position, sensor.direction, rect);
      }
    }
    if (sensor.direction.y == 1) {
      CHECK(referenceShare(v, Sky::Uniform, sensor.position, sensor.direction) ==
            doctest::Approx(ff).epsilon(1e-6).scale(0));
      CHECK(ff < 0.75 * bare_ff);  // 3 cm bars 10 cm apart hide about 30 % of the opening
    }
  }
}

TEST_CASE("thin occluders: grilles, louvres and a blind in front of an opening, per sensor within 2 %") {
  checkGrilles(true);
}

TEST_CASE("thin occluders: the same with the exact-view shortcut off (the hemicube alone)") {
  checkGrilles(false);
}

namespace {

// The sun due north (the opening faces north), 30 degrees up: every ray through the opening
// reaches the floor, at z = y / tan(30) for a ray through height y of the opening.
constexpr double kSunAltitude = 30;

// The bands of the floor that the bars' shadows cross, as rectangles [x0,x1] x [z0,z1].
std::vector<glm::dvec4> floorShadows(const Grille& g) {
  const double t = std::tan(kSunAltitude * 3.14159265358979323846 / 180);
  std::vector<glm::dvec4> bands;
  for (const Bar& b : g.bars) {
    glm::dvec2 e[2];
    barEdges(b, e);
    if (b.vertical) {
      bands.push_back({std::min(e[0].x, e[1].x), kY0 / t, std::max(e[0].x, e[1].x), kY1 / t});
    } else {
      // A slat's edge at height y, depth z shades the ray that crossed the opening at y + z t.
      const double s0 = e[0].x + e[0].y * t, s1 = e[1].x + e[1].y * t;
      bands.push_back({kX0, std::min(s0, s1) / t, kX1, std::max(s0, s1) / t});
    }
  }
  return bands;
}

}  // namespace

TEST_CASE("thin occluders: no floor element the sun reaches past a blind or a grille is credited in full sun") {
  const double normal_lux = 80000;
  const double a = kSunAltitude * 3.14159265358979323846 / 180;
  const glm::dvec3 to_sun(0, std::sin(a), -std::cos(a));
  for (const Grille& g : grilles()) {
    CAPTURE(g.name);
    const Scene scene = grilleRoom(g);
    MeshOptions mo;
    mo.element_size = 0.25;
    const Mesh mesh = buildMesh(scene, mo);
    ItemScene items(test::testContext(), scene, mesh);
    TransitionOptics optics(scene, FresnelModel::Exact);
    const SunBeam beam(items, optics, to_sun, normal_lux, {}, ProjectionOptions{},
                       roleBit(Role::Interior));
    const auto shadows = floorShadows(g);
    size_t crossed = 0, credited_in_full = 0;
    beam.forEachFlux([&](uint32_t j, const glm::dvec3& flux) {
      const Element& e = mesh.elements[j];
      if (std::abs(e.centroid.y) > 1e-9) return;
      glm::dvec2 lo(1e300), hi(-1e300);
      for (int k = 0; k < e.corners; ++k) {
        const glm::dvec3 c = mesh.corner(e, k);
        lo = glm::min(lo, glm::dvec2(c.x, c.z));
        hi = glm::max(hi, glm::dvec2(c.x, c.z));
      }
      // Shaded: a shadow covers at least one of the beam's cells' widths of it (the cells are
      // square on the plane normal to the sun; on the floor they are 1 / sin(altitude) long).
      const double wx = beam.cellSize(), wz = beam.cellSize() / std::sin(a);
      bool shaded = false;
      for (const auto& s : shadows) {
        shaded = shaded || (std::min(s.z, hi.x) - std::max(s.x, lo.x) >= wx &&
                            std::min(s.w, hi.y) - std::max(s.y, lo.y) >= wz);
      }
      if (!shaded) return;
      ++crossed;
      const double full = normal_lux * e.area * glm::dot(e.normal, to_sun);
      if (photopic(flux) >= full * (1 - 1e-9)) ++credited_in_full;
    });
    CAPTURE(crossed);
    CHECK(crossed > 0);
    CHECK(credited_in_full == 0);
  }
}
