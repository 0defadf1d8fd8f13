// Diffusing shades in the daylight coefficients: a closed shade is a Lambertian panel that sends
// tau of what its glazing lets through into the room and reflects rho of the room's light, beam
// sunlight included; the sets of a split room add up to the room solved at once.
#include <doctest/doctest.h>

#include <cmath>

#include "analytic.h"
#include "annual/annual_run.h"
#include "annual/shade_sets.h"
#include "gl_fixture.h"
#include "scene_builder.h"
#include "validation_log.h"

using namespace dayflux;

namespace {

constexpr double kTau = 0.3;

const test::ValidationCase kLambertPanel{
    "Shades", "closed shade in a black room",
    "floor points under a roof light whose shade (tau 0.3) is closed, uniform sky",
    "Lambert's contour integral for a panel of luminance tau L"};
const test::ValidationCase kShadedBox{
    "Shades", "closed shade as a face of an integrating box",
    "the mean irradiance over a 4 x 3 x 5 m box's faces, the shade's room side one of them (rho 0.3, 0.6)",
    "the integrating-box balance E = tau phi / (A (1 - rho)), phi the flux the opening or pane passes"};

SolveRequest settings(double element_size) {
  SolveRequest r;
  r.scene_path = "<shade test>";
  r.mesh.element_size = element_size;
  r.solver.tolerance = 1e-4;
  r.solver.hemicube = 128;
  r.sensor_hemicube = 128;
  r.backend = test::testBackend();
  return r;
}

// A 4 x 3 x 5 m box (y up) whose whole ceiling is a roof opening under a closed shade of
// transmittance kTau and room-side reflectance `shade_rho`; the other faces reflect `rho`.
Scene shadedBox(double rho, double shade_rho, bool operable = true, bool glazed = false) {
  test::SceneBuilder sb;
  sb.boxInside({0, 0, 0}, {4, 3, 5}, sb.material(glm::dvec3(rho)));
  const int pane = sb.glass(0.8, 1.52);
  Scene scene = sb.build();
  scene.surfaces[1].role = glazed ? Role::Window : Role::Opening;  // the ceiling
  if (glazed) scene.surfaces[1].material = pane;
  scene.surfaces[1].shade_group = 0;
  scene.shade_groups.push_back({"roof", kTau, shade_rho, operable, "test"});
  return scene;
}

struct FacePoint {
  Sensor sensor;
  double area;
};

// Sensors at the centres of a `step` grid on every inside face of the box, just off it and
// facing in, with the area each stands for: their weighted mean is the faces' mean irradiance.
std::vector<FacePoint> faceGrid(double step) {
  struct Face {
    glm::dvec3 origin, u, v, normal;
  };
  const Face faces[] = {{{0, 0, 0}, {4, 0, 0}, {0, 0, 5}, {0, 1, 0}},  {{0, 3, 0}, {4, 0, 0}, {0, 0, 5}, {0, -1, 0}},
                        {{0, 0, 0}, {0, 3, 0}, {0, 0, 5}, {1, 0, 0}},  {{4, 0, 0}, {0, 3, 0}, {0, 0, 5}, {-1, 0, 0}},
                        {{0, 0, 0}, {4, 0, 0}, {0, 3, 0}, {0, 0, 1}},  {{0, 0, 5}, {4, 0, 0}, {0, 3, 0}, {0, 0, -1}}};
  std::vector<FacePoint> out;
  for (const Face& f : faces) {
    const int nu = int(std::lround(glm::length(f.u) / step)), nv = int(std::lround(glm::length(f.v) / step));
    const double cell = glm::length(f.u) * glm::length(f.v) / (nu * nv);
    for (int i = 0; i < nu; ++i) {
      for (int j = 0; j < nv; ++j) {
        const glm::dvec3 p = f.origin + (i + 0.5) / nu * f.u + (j + 0.5) / nv * f.v + 1e-3 * f.normal;
        out.push_back({{p, f.normal}, cell});
      }
    }
  }
  return out;
}

std::vector<Sensor> sensorsOf(const std::vector<FacePoint>& points) {
  std::vector<Sensor> s;
  for (const auto& p : points) s.push_back(p.sensor);
  return s;
}

// Illuminance at every sensor under a uniform sky of luminance 1 cd/m2 (the ground below is not
// seen through a roof opening).
std::vector<double> uniformSky(const annual::Coefficients& c) {
  std::vector<double> e(c.sensors, 0.0);
  const size_t K = c.patches.size();
  for (size_t s = 0; s < c.sensors; ++s) {
    for (size_t k = 0; k < K; ++k) e[s] += c.sky[s * K + k];
  }
  return e;
}

double areaMean(const std::vector<FacePoint>& points, const std::vector<double>& e) {
  double sum = 0, area = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    sum += points[i].area * e[i];
    area += points[i].area;
  }
  return sum / area;
}

// The glazing of shadedBox(..., glazed): its transmittance at cos_theta, and under a uniform sky
// (2 int T cos sin dtheta). GlazingTransmittance has its own checks against the closed forms
// (tests/test_glazing.cpp); here it only says how much the pane passes.
double paneAt(double cos_theta) {
  Glazing g;
  g.normal_transmittance = 0.8;
  g.ior = 1.52;
  return GlazingTransmittance(g)(cos_theta);
}
double paneUnderUniformSky() {
  double sum = 0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    const double theta = (i + 0.5) / n * kPiValue / 2;
    sum += paneAt(std::cos(theta)) * std::cos(theta) * std::sin(theta) * (kPiValue / 2 / n);
  }
  return 2 * sum;
}

annual::CoefficientSet onlySet(const std::vector<annual::CoefficientSet>& sets, bool closed) {
  for (const auto& s : sets) {
    if (s.closed == closed) return s;
  }
  FAIL("no set");
  return {};
}

}  // namespace

TEST_CASE("shades: a closed shade in a black room is a Lambertian panel of luminance tau L (Lambert's formula)") {
  // Floor points under the shaded ceiling of a black box: the shade is a uniform emitter of
  // exitance tau pi L, so E = tau pi L F(point -> ceiling), F by Lambert's contour integral.
  const std::vector<Sensor> sensors{{{2.0, 0.8, 2.5}, {0, 1, 0}}, {{0.7, 0.8, 1.1}, {0, 1, 0}},
                                    {{3.3, 1.9, 4.2}, {0, 1, 0}}, {{2.0, 1.0, 2.5}, {1, 0, 0}}};
  const std::vector<glm::dvec3> ceiling{{0, 3, 0}, {4, 3, 0}, {4, 3, 5}, {0, 3, 5}};
  const std::vector<glm::dvec3> ceiling_east{{2, 3, 0}, {4, 3, 0}, {4, 3, 5}, {2, 3, 5}};  // what faces +x sees
  for (bool exact : {true, false}) {
    CAPTURE(exact);
    annual::CoefficientRequest q;
    q.solve = settings(0.25);
    q.solve.sensor_exact = exact;
    Progress quiet(true);
    const auto sets = annual::computeCoefficientSets(shadedBox(0, 0), sensors, q, quiet);
    REQUIRE(sets.size() == 2);  // the operable group's open and closed sets; no unshaded windows
    const auto open = uniformSky(onlySet(sets, false).coefficients);
    const auto closed = uniformSky(onlySet(sets, true).coefficients);
    for (size_t s = 0; s < sensors.size(); ++s) {
      CAPTURE(s);
      const double f = test::pointToPolygon(sensors[s].position, sensors[s].direction, s == 3 ? ceiling_east : ceiling);
      const std::string label = std::string(exact ? "coefficients, " : "coefficients, hemicube only, ") + "point " +
                                std::to_string(s);
      CHECK_VALIDATION(kLambertPanel, label + " open", open[s], kPiValue * f, 0.01);
      CHECK_VALIDATION(kLambertPanel, label + " closed", closed[s], kTau * kPiValue * f, 0.01);
    }
  }
}

TEST_CASE("shades: a closed shade in a reflective box: mean irradiance tau phi / (A (1 - rho)), its room side included") {
  // The integrating-box balance with the shade as one of the faces: every face, the shade's room
  // side too, reflects rho, and the light put in is the shade's tau pi L A_ceiling. Leaving out
  // the shade's reflectance reads about 20 % low here.
  const auto points = faceGrid(0.5);
  const std::vector<Sensor> sensors = sensorsOf(points);
  const double area = 2 * (4 * 3 + 3 * 5 + 4 * 5), ceiling = 4 * 5;
  // A roof opening (rho 0.3), and a glazed roof light (rho 0.6), whose pane's angular
  // transmittance applies before the shade.
  for (const bool glazed : {false, true}) {
    const double rho = glazed ? 0.6 : 0.3;
    CAPTURE(rho);
    annual::CoefficientRequest q;
    q.solve = settings(0.5);
    q.solve.sensor_hemicube = 64;
    const double to_sun_altitude = 55 * sky::kDeg;
    q.sun_directions = {sky::enuFromAltAz(to_sun_altitude, 30 * sky::kDeg)};
    Progress quiet(true);
    const auto sets = annual::computeCoefficientSets(shadedBox(rho, rho, false, glazed), sensors, q, quiet);
    REQUIRE(sets.size() == 1);  // a fixed shade: its closed set alone
    const annual::Coefficients& c = sets[0].coefficients;
    const double pane_sky = glazed ? paneUnderUniformSky() : 1.0;
    const double pane_sun = glazed ? paneAt(std::sin(to_sun_altitude)) : 1.0;
    const double sky_flux = kTau * kPiValue * ceiling * pane_sky;  // uniform sky, L = 1
    const std::string label = glazed ? "coefficients, glazed roof light rho 0.6" : "coefficients, roof opening rho 0.3";
    CHECK_VALIDATION(kShadedBox, label + ", uniform sky", areaMean(points, uniformSky(c)),
                     sky_flux / (area * (1 - rho)), 0.005);
    // The sun: through the shade its beam is diffuse light, tau E_dn sin(a) A_ceiling of it, and
    // no point gets the beam itself.
    std::vector<float> total, beam;
    const std::vector<double> dark(c.patches.size(), 0.0);
    annual::evaluateHour(c, dark, 0, 1000, q.sun_directions[0], 0, total, beam);
    const std::vector<double> e(total.begin(), total.end());
    const double sun_flux = kTau * 1000 * std::sin(to_sun_altitude) * ceiling * pane_sun;
    CHECK_VALIDATION(kShadedBox, label + ", sun", areaMean(points, e), sun_flux / (area * (1 - rho)), 0.005);
    double most_beam = 0;
    for (float b : beam) most_beam = std::max(most_beam, double(b));
    CHECK(most_beam == 0);
  }
}

TEST_CASE("shades: the unshaded set and a group's open set add up to the room solved at once") {
  // Two roof openings over a grey room, one under an operable shade: with it open, the sum of the
  // two sets is the room without shades, patch by patch and sun bin by sun bin.
  test::SceneBuilder sb;
  const int grey = sb.material(glm::dvec3(0.5));
  sb.boxInside({0, 0, 0}, {4, 3, 5}, grey);
  // The ceiling (facing down) again, with the two lights x 0.8..1.8 and 2.6..3.4, z 1..4, in it.
  sb.scene().surfaces.erase(sb.scene().surfaces.begin() + 1);
  sb.rectangleWithHole({0, 3, 0}, {4, 0, 0}, {0, 0, 5}, 0.2, 0.85, 0.2, 0.8, grey);
  sb.rectangle({1.8, 3, 1}, {0.8, 0, 0}, {0, 0, 3}, grey);
  sb.rectangle({0.8, 3, 1}, {1.0, 0, 0}, {0, 0, 3}, grey, Role::Opening, "west light");
  sb.rectangle({2.6, 3, 1}, {0.8, 0, 0}, {0, 0, 3}, grey, Role::Opening, "east light");
  const Scene plain = sb.build();
  Scene shaded = plain;
  shaded.surfaces.back().shade_group = 0;  // the east light
  shaded.shade_groups.push_back({"east", kTau, 0.5, true, "test"});

  // The last sensor is outdoors, above the roof: its own view of the sky must be in one set only.
  const std::vector<Sensor> sensors{{{2.0, 0.8, 2.5}, {0, 1, 0}}, {{1.0, 0.8, 4.0}, {0, 1, 0}},
                                    {{3.5, 1.5, 2.0}, {-1, 0, 0}}, {{2.0, 3.5, 2.5}, {0, 1, 0}}};
  annual::CoefficientRequest q;
  q.solve = settings(0.25);
  q.sun_directions = {sky::enuFromAltAz(50 * sky::kDeg, 200 * sky::kDeg)};
  Progress quiet(true);
  const auto whole = annual::computeCoefficientSets(plain, sensors, q, quiet);
  const auto split = annual::computeCoefficientSets(shaded, sensors, q, quiet);
  REQUIRE(whole.size() == 1);
  REQUIRE(split.size() == 3);  // unshaded, east open, east closed
  CHECK(split[0].group == -1);
  CHECK(split[1].group == 0);
  CHECK(!split[1].closed);
  const annual::Coefficients& w = whole[0].coefficients;
  const annual::Coefficients& a = split[0].coefficients;
  const annual::Coefficients& b = split[1].coefficients;
  const auto e_whole = uniformSky(w), e_a = uniformSky(a), e_b = uniformSky(b);
  for (size_t s = 0; s < sensors.size(); ++s) {
    CAPTURE(s);
    if (s < 3) {
      CHECK(e_a[s] > 0.2 * e_whole[s]);  // both openings light every point inside
      CHECK(e_b[s] > 0.2 * e_whole[s]);
    } else {
      CHECK(e_whole[s] > 2.5);  // outdoors: most of the sky's pi
    }
    CHECK(e_a[s] + e_b[s] == doctest::Approx(e_whole[s]).epsilon(0.005));
    for (size_t bin = 0; bin < w.sun_bins.size(); ++bin) {
      const size_t i = s * w.sun_bins.size() + bin;
      CHECK(a.sun[i] + b.sun[i] == doctest::Approx(w.sun[i]).epsilon(0.005).scale(1e-3));
    }
    CHECK(a.direct[s] + b.direct[s] == doctest::Approx(w.direct[s]).epsilon(1e-6));
  }
}

namespace {

// The point-in-time solve of the shaded box under a uniform sky of 10 000 lux (L = 10 000 / pi),
// the shade closed.
// With `sun`: and a sun of 50 000 lux 55 degrees up.
SolveResult solveClosed(const Scene& scene, const std::vector<Sensor>& sensors, bool exact = true,
                        bool sun = false) {
  SolveRequest r = settings(0.25);
  r.sensor_exact = exact;
  r.daylight.sky = "uniform";
  r.daylight.sky_given = true;
  r.daylight.diffuse_horizontal_lux = 10000;
  if (sun) {
    r.daylight.sun_altitude = 55;
    r.daylight.sun_azimuth = 30;
    r.daylight.direct_normal_lux = 50000;
  }
  r.shade_states = {{"roof", true}};
  Progress quiet(true);
  return solveScene(scene, r, quiet, sensors);
}

}  // namespace

TEST_CASE("shades: a solve with the shade closed: Lambert's formula in a black room, the box balance in a grey one") {
  const std::vector<Sensor> floor_points{{{2.0, 0.8, 2.5}, {0, 1, 0}}, {{0.7, 0.8, 1.1}, {0, 1, 0}}};
  const std::vector<glm::dvec3> ceiling{{0, 3, 0}, {4, 3, 0}, {4, 3, 5}, {0, 3, 5}};
  for (bool exact : {true, false}) {
    CAPTURE(exact);
    const SolveResult black = solveClosed(shadedBox(0, 0), floor_points, exact);
    REQUIRE(black.closed_shades == std::vector<bool>{true});
    for (size_t s = 0; s < floor_points.size(); ++s) {
      CAPTURE(s);
      const double f = test::pointToPolygon(floor_points[s].position, floor_points[s].direction, ceiling);
      CHECK_VALIDATION(kLambertPanel,
                       std::string(exact ? "solve, " : "solve, hemicube only, ") + "point " + std::to_string(s),
                       black.readings[s].illuminance, kTau * 10000 * f, 0.01);
    }
  }
  // The integrating box under a glazed roof light, sky and sun, the shade reflecting the room's
  // light as every face does: the sun's beam enters only diffused, tau E_dn sin(a) T(a) A.
  const auto points = faceGrid(0.5);
  const double area = 2 * (4 * 3 + 3 * 5 + 4 * 5), ceiling_area = 4 * 5;
  const double rho = 0.6;
  const SolveResult grey = solveClosed(shadedBox(rho, rho, true, true), sensorsOf(points), true, true);
  std::vector<double> e;
  double most_beam = 0;
  for (const auto& reading : grey.readings) {
    e.push_back(reading.illuminance);
    most_beam = std::max(most_beam, reading.sun);
  }
  const double a = 55 * sky::kDeg;
  const double through = 10000 * paneUnderUniformSky() + 50000 * std::sin(a) * paneAt(std::sin(a));
  CHECK_VALIDATION(kShadedBox, "solve, glazed roof light rho 0.6, sky and sun", areaMean(points, e),
                   kTau * through * ceiling_area / (area * (1 - rho)), 0.01);
  CHECK(most_beam == 0);
}

TEST_CASE("shades: --shade names a group the model has, and a fixed shade stays closed") {
  Scene scene = shadedBox(0.5, 0.5);
  SolveRequest r;
  CHECK(closedShadeGroups(scene, r) == std::vector<bool>{false});  // operable: open unless asked
  r.shade_states = {{"*", true}};
  CHECK(closedShadeGroups(scene, r) == std::vector<bool>{true});
  r.shade_states = {{"south", true}};
  CHECK_THROWS_WITH_AS(closedShadeGroups(scene, r), doctest::Contains("no shade group 'south' (it has: roof)"), InputError);
  scene.shade_groups[0].operable = false;
  r.shade_states = {};
  CHECK(closedShadeGroups(scene, r) == std::vector<bool>{true});
  r.shade_states = {{"roof", false}};
  CHECK_THROWS_WITH_AS(closedShadeGroups(scene, r), doctest::Contains("fixed shade"), InputError);
}

namespace {

const test::ValidationCase kSwitchedGlazing{
    "Shades", "switched glazing (an aperture group's tinted state)",
    "floor points of a black box whose ceiling is a window of glass 0.8, switched to glass 0.3 when its group is closed, "
    "uniform sky",
    "a fine quadrature of L T(theta) cos^2(theta) / r^2 over the ceiling, T each state's pane"};

double glassAt(double normal_transmittance, double cos_theta) {
  Glazing g;
  g.normal_transmittance = normal_transmittance;
  g.ior = 1.52;
  return GlazingTransmittance(g)(cos_theta);
}

// Illuminance at an upward point of the floor from the whole 4 x 5 ceiling (3 m above the floor)
// glazed with `normal_transmittance`, under a uniform sky of luminance L.
double underGlassCeiling(const glm::dvec3& p, double normal_transmittance, double L) {
  const int n = 400;
  double e = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const glm::dvec3 q(4.0 * (i + 0.5) / n, 3, 5.0 * (j + 0.5) / n);
      const glm::dvec3 d = q - p;
      const double r2 = glm::dot(d, d), c = d.y / std::sqrt(r2);
      e += L * glassAt(normal_transmittance, c) * c * c / r2 * (4.0 / n) * (5.0 / n);
    }
  }
  return e;
}

}  // namespace

TEST_CASE("shades: switched glazing passes its closed pane's light along each direction, in the sets and the solve") {
  test::SceneBuilder sb;
  sb.boxInside({0, 0, 0}, {4, 3, 5}, sb.material(glm::dvec3(0)));
  const int clear = sb.glass(0.8, 1.52), tinted = sb.glass(0.3, 1.52);
  Scene scene = sb.build();
  scene.surfaces[1].role = Role::Window;  // the ceiling
  scene.surfaces[1].material = clear;
  scene.surfaces[1].shade_group = 0;
  ShadeGroup group{"tint", 0, 0, true, "test"};
  group.closed_glazing = tinted;
  scene.shade_groups.push_back(group);
  const std::vector<Sensor> sensors{{{2.0, 0.8, 2.5}, {0, 1, 0}}, {{0.7, 0.8, 1.1}, {0, 1, 0}}, {{3.3, 1.9, 4.2}, {0, 1, 0}}};
  annual::CoefficientRequest q;
  q.solve = settings(0.25);
  // A view up at the ceiling with the sun 70 degrees up in it: the beam reaches the eye through
  // either pane, at each pane's transmittance.
  const sky::Enu sun = sky::enuFromAltAz(70 * sky::kDeg, 160 * sky::kDeg);
  q.sun_directions = {sun};
  ViewCamera up;
  up.position = {2, 1.2, 2.5};
  up.direction = {0, 1, 0};
  up.up = {0, 0, -1};
  q.views = {up};
  Progress quiet(true);
  const auto sets = annual::computeCoefficientSets(scene, sensors, q, quiet);
  REQUIRE(sets.size() == 2);
  const auto open = uniformSky(onlySet(sets, false).coefficients);
  const auto closed = uniformSky(onlySet(sets, true).coefficients);
  const double cos_sun = std::sin(70 * sky::kDeg);  // to the ceiling's normal
  CHECK(onlySet(sets, false).coefficients.views[0].sun_through[0] == doctest::Approx(glassAt(0.8, cos_sun)).epsilon(1e-4));
  CHECK(onlySet(sets, true).coefficients.views[0].sun_through[0] == doctest::Approx(glassAt(0.3, cos_sun)).epsilon(1e-4));
  SolveRequest r = settings(0.25);
  r.daylight.sky = "uniform";
  r.daylight.sky_given = true;
  r.daylight.diffuse_horizontal_lux = 10000;
  r.shade_states = {{"tint", true}};
  const SolveResult solved = solveScene(scene, r, quiet, sensors);
  for (size_t s = 0; s < sensors.size(); ++s) {
    CAPTURE(s);
    const glm::dvec3 p = sensors[s].position;
    const std::string point = "point " + std::to_string(s);
    CHECK_VALIDATION(kSwitchedGlazing, "coefficients, " + point + " open", open[s], underGlassCeiling(p, 0.8, 1), 0.01);
    CHECK_VALIDATION(kSwitchedGlazing, "coefficients, " + point + " closed", closed[s], underGlassCeiling(p, 0.3, 1),
                     0.01);
    CHECK_VALIDATION(kSwitchedGlazing, "solve, " + point + " closed", solved.readings[s].illuminance,
                     underGlassCeiling(p, 0.3, 10000 / kPiValue), 0.01);
  }
}
