// The annual run's hourly glare: a view's fisheye from its daylight coefficients, against
// Lambert's formula for the sky through an opening, and against the point-in-time solve's own
// fisheye (the renderer's path) for a view into the sun, with the blind open and closed.
#include <doctest/doctest.h>

#include <array>
#include <cmath>

#include "analytic.h"
#include "annual/annual_glare.h"
#include "annual/annual_run.h"
#include "annual/shade_sets.h"
#include "daylight/pipeline.h"
#include "gl_fixture.h"
#include "io/glare_outputs.h"
#include "scene_builder.h"
#include "sky/sky_model.h"
#include "validation_log.h"

using namespace dayflux;

namespace {

const test::ValidationCase kOpeningView{
    "Glare", "annual fisheye through an opening",
    "the vertical illuminance of a view's hourly fisheye (from its daylight coefficients) in a black room, looking "
    "through an opening at a uniform sky, with and without the ground, the view level and turned",
    "pi L F, F by Lambert's contour integral over the opening (or its part above the horizon)"};
const test::ValidationCase kSolveAgreement{
    "Glare", "annual fisheye against the solve's",
    "a south room with the sun 30 degrees up seen through its window (glass 0.8), blind open and closed: the annual "
    "run's Ev and DGP from the view coefficients, the sun's disc a source of its own",
    "the point-in-time solve's 800-pixel rendered fisheye of the same room and sky (the renderer's path)"};

annual::CoefficientRequest request(double element_size) {
  annual::CoefficientRequest q;
  q.solve.scene_path = "<annual glare test>";
  q.solve.mesh.element_size = element_size;
  q.solve.solver.hemicube = 128;
  q.solve.sensor_hemicube = 128;
  q.solve.backend = test::testBackend();
  return q;
}

// The whole image's vertical illuminance for an hour of a uniform sky (luminance L) and a ground
// of luminance `ground`.
double uniformHourEv(const annual::ViewCoefficients& v, double L, double ground) {
  const auto model = sky::makeSkyModel("uniform", 0, 0);
  const std::vector<double> patches(v.columns.patches, L);
  annual::HourOutside hour;
  hour.patch_luminance = &patches;
  hour.ground_luminance = ground;
  hour.sky = model.get();
  hour.sky_scale = L / model->relativeLuminance({0, 0, 1});
  glare::FisheyeImage image;
  image.size = v.size;
  image.luminance.assign(size_t(v.size) * size_t(v.size), 0.0f);
  annual::addViewImage(v, hour, image.luminance);
  return glare::verticalIlluminance(image);
}

}  // namespace

namespace {

// A black 4 x 3 x 5 m room (y up); an opening (or a window of `glass`) x 1..3, y 0.9..2.1 in its
// z = 5 wall.
Scene blackRoom(bool glazed) {
  test::SceneBuilder sb;
  const int black = sb.material(glm::dvec3(0));
  sb.boxInside({0, 0, 0}, {4, 3, 5}, black);
  sb.scene().surfaces.erase(sb.scene().surfaces.begin() + 5);  // the z = 5 wall, again with the opening
  sb.rectangleWithHole({0, 0, 5}, {0, 3, 0}, {4, 0, 0}, 0.3, 0.7, 0.25, 0.75, black);
  if (glazed) {
    sb.rectangle({1, 0.9, 5}, {0, 1.2, 0}, {2, 0, 0}, sb.glass(0.8, 1.52), Role::Window, "window");
  } else {
    sb.rectangle({1, 0.9, 5}, {0, 1.2, 0}, {2, 0, 0}, black, Role::Opening, "opening");
  }
  return sb.build();
}

}  // namespace

TEST_CASE("annual glare: a view through an opening of a black room sees pi L F of the sky and the ground") {
  // The eye at y 1.5 sees the sky above its horizon through the opening's upper part and the
  // ground below.
  const Scene scene = blackRoom(false);
  const glm::dvec3 eye(2, 1.5, 2.5);
  const std::vector<glm::dvec3> opening{{1, 0.9, 5}, {3, 0.9, 5}, {3, 2.1, 5}, {1, 2.1, 5}};
  const std::vector<glm::dvec3> upper{{1, 1.5, 5}, {3, 1.5, 5}, {3, 2.1, 5}, {1, 2.1, 5}};
  struct Look {
    glm::dvec3 dir, up;
  };
  const Look looks[] = {{{0, 0, 1}, {0, 1, 0}}, {glm::normalize(glm::dvec3(0.4, 0.25, 1)), {0, 1, 0}}};
  annual::CoefficientRequest q = request(0.5);
  for (const Look& l : looks) {
    ViewCamera v;
    v.name = "look";
    v.position = eye;
    v.direction = l.dir;
    v.up = l.up;
    q.views.push_back(v);
  }
  Progress quiet(true);
  const annual::Coefficients c = annual::computeCoefficients(scene, {{{2, 0.8, 2.5}, {0, 1, 0}}}, q, quiet);
  REQUIRE(c.views.size() == 2);
  const double L = 1000;
  for (size_t i = 0; i < c.views.size(); ++i) {
    CAPTURE(i);
    const glm::dvec3 n = looks[i].dir;
    const std::string label = i == 0 ? "level view" : "turned view";
    CHECK_VALIDATION(kOpeningView, label + ", sky and ground", uniformHourEv(c.views[i], L, L),
                     kPiValue * L * test::pointToPolygon(eye, n, opening), 0.01);
    CHECK_VALIDATION(kOpeningView, label + ", sky alone", uniformHourEv(c.views[i], L, 0),
                     kPiValue * L * test::pointToPolygon(eye, n, upper), 0.01);
  }
}

TEST_CASE("annual glare: through glazing the sky is seen times the pane's transmittance at each angle") {
  // The level view of the black room through a window of glass 0.8 (n 1.52), the ground black:
  // Ev = L * integral of T(theta) cos^2(theta) / r^2 dA over the window's part above the eye,
  // by a fine midpoint sum (the view's axis is the window's normal).
  const Scene scene = blackRoom(true);
  const glm::dvec3 eye(2, 1.5, 2.5);
  annual::CoefficientRequest q = request(0.5);
  ViewCamera v;
  v.position = eye;
  v.direction = {0, 0, 1};
  q.views = {v};
  Progress quiet(true);
  const annual::Coefficients c = annual::computeCoefficients(scene, {{{2, 0.8, 2.5}, {0, 1, 0}}}, q, quiet);
  Glazing pane;
  pane.normal_transmittance = 0.8;
  pane.ior = 1.52;
  const GlazingTransmittance t(pane);
  const double L = 1000;
  const int n = 600;
  double ev = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const glm::dvec3 p(1 + 2.0 * (i + 0.5) / n, 1.5 + 0.6 * (j + 0.5) / n, 5);
      const glm::dvec3 d = p - eye;
      const double r2 = glm::dot(d, d), cos_t = d.z / std::sqrt(r2);
      ev += L * t(cos_t) * cos_t * cos_t / r2 * (2.0 / n) * (0.6 / n);
    }
  }
  CHECK_VALIDATION(kOpeningView, "level view through glass 0.8, sky alone", uniformHourEv(c.views[0], L, 0), ev, 0.01);
}

namespace {

// The south room of the fisheye test (window glass 0.8 in the z = 4 wall, a blind of tau 0.05 and
// rho 0.6 over it) under a clear sky with the sun 30 degrees up in the south.
Scene sunnyRoom() {
  test::SceneBuilder sb;
  const int grey = sb.material(glm::dvec3(0.5));
  sb.boxInside({0, 0, 0}, {3, 2.5, 4}, grey);
  sb.scene().surfaces.erase(sb.scene().surfaces.begin() + 5);
  sb.rectangleWithHole({0, 0, 4}, {0, 2.5, 0}, {3, 0, 0}, 0.36, 0.84, 0.25, 0.75, grey);
  sb.rectangle({0.75, 0.9, 4}, {0, 1.2, 0}, {1.5, 0, 0}, sb.glass(0.8), Role::Window, "window");
  Scene scene = sb.build();
  scene.surfaces.back().shade_group = 0;
  scene.shade_groups.push_back({"blind", 0.05, 0.6, true, "test"});
  return scene;
}

// The light (sum of L omega) in the left, right, upper and lower halves of a fisheye.
std::array<double, 4> halfFluxes(const glare::FisheyeImage& image) {
  std::array<double, 4> out{};
  const int n = image.size;
  for (int row = 0; row < n; ++row) {
    for (int col = 0; col < n; ++col) {
      const double l = image.luminance[size_t(row) * size_t(n) + size_t(col)];
      if (l == 0) continue;
      const double flux = l * glare::fisheyePixelSolidAngle(n, row, col);
      out[2 * col < n ? 0 : 1] += 2 * col + 1 == n ? 0 : flux;
      out[2 * row < n ? 2 : 3] += 2 * row + 1 == n ? 0 : flux;
    }
  }
  return out;
}

SolveRequest sunnySolve(bool closed) {
  SolveRequest r;
  r.scene_path = "<sunny room>";
  r.mesh.element_size = 0.25;
  r.solver.hemicube = 128;
  r.backend = test::testBackend();
  r.daylight.sky = "cie-clear";
  r.daylight.sky_given = true;
  r.daylight.sun_altitude = 30;
  r.daylight.sun_azimuth = 180;
  if (closed) r.shade_states = {{"blind", true}};
  return r;
}

}  // namespace

TEST_CASE("annual glare: the hour's DGP agrees with the solve's fisheye; the sun in the glazing is intolerable, the blind drawn is not") {
  const Scene scene = sunnyRoom();
  ViewCamera v;
  v.name = "into the sun";
  v.position = {1.5, 0.6, 2.5};
  v.direction = glm::normalize(glm::dvec3(0, 0.3, 1));
  Progress quiet(true);
  // The point-in-time solves, open and closed: their sky and sun are the hour's.
  const SolveResult open = solveScene(scene, sunnySolve(false), quiet);
  const SolveResult closed = solveScene(scene, sunnySolve(true), quiet);
  // And a view away from the window, down at the sun's patch on the floor: no sun in it, the
  // patch its glare source, DGP well below the cap.
  ViewCamera floor = v;
  floor.name = "the sunlit floor";
  floor.direction = glm::normalize(glm::dvec3(0.3, -0.5, -1));  // turned: left and right differ
  GlareSettings solve_glare;
  const auto open_refs = evaluateViewGlare(sunnySolve(false), open, {v, floor}, solve_glare);
  const glare::GlareResult& open_ref = open_refs[0].result;
  const glare::GlareResult& floor_ref = open_refs[1].result;
  const glare::GlareResult closed_ref = evaluateViewGlare(sunnySolve(true), closed, {v}, solve_glare)[0].result;

  const sky::DaylightConditions& day = open.daylight;
  REQUIRE(day.sky != nullptr);
  const sky::Enu sun = day.sun.direction();
  annual::CoefficientRequest q = request(0.25);
  q.sun_directions = {sun};
  q.views = {v, floor};
  const auto sets = annual::computeCoefficientSets(scene, {{{1.5, 0.8, 2}, {0, 1, 0}}}, q, quiet);
  REQUIRE(sets.size() == 2);  // the blind open, closed
  const annual::Coefficients& c = sets[0].coefficients;
  const std::vector<double> patches = annual::patchLuminances(day.sky->model(), sky::horizontalIntegral(day.sky->model()),
                                                              day.sky->diffuseHorizontal(), c.patches);
  annual::HourOutside hour;
  hour.patch_luminance = &patches;
  hour.ground_luminance = day.ground_luminance;
  hour.direct_normal = day.sun.direct_normal;
  hour.sun_index = 0;
  hour.sun = sun;
  hour.sun_bins = annual::sunBinWeights(c.sun_bins, sun);
  hour.sky = &day.sky->model();
  hour.sky_scale = day.sky->scale();
  annual::AnnualGlareOptions options;
  options.glare.low_light = false;  // as the solve's default
  annual::GlareYear year(scene, sets, options, 1);
  year.addHour(0, true, hour, 1u);  // the hour's LM-83 choice: the blind closed
  const auto result = year.result();
  REQUIRE(result.size() == 2);
  const annual::HourGlare& a_open = result[0].open[0];
  const annual::HourGlare& a_closed = result[0].lm83[0];
  CHECK(result[0].sun_in_view_hours == 1);

  CHECK_VALIDATION(kSolveAgreement, "Ev, blind open", a_open.ev, open_ref.ev, 0.03);
  CHECK_VALIDATION(kSolveAgreement, "Ev, blind closed", a_closed.ev, closed_ref.ev, 0.03);
  CHECK_VALIDATION_ABS(kSolveAgreement, "DGP, blind open", a_open.dgp, open_ref.dgp, 0.02);
  CHECK_VALIDATION_ABS(kSolveAgreement, "DGP, blind closed", a_closed.dgp, closed_ref.dgp, 0.02);
  const annual::HourGlare& a_floor = result[1].open[0];
  CHECK(result[1].sun_in_view_hours == 0);
  CHECK(floor_ref.dgp > 0.25);  // the patch is a source: the comparison is not at DGP's floor or cap
  CHECK(floor_ref.dgp < 0.9);
  CHECK_VALIDATION(kSolveAgreement, "Ev, the sunlit floor", a_floor.ev, floor_ref.ev, 0.03);
  CHECK_VALIDATION_ABS(kSolveAgreement, "DGP, the sunlit floor", a_floor.dgp, floor_ref.dgp, 0.02);
  // The picture the right way round: the light in each half (left, right, upper, lower) of the
  // annual fisheye against the solve's, which the renderer drew.
  glare::FisheyeImage floor_image;
  floor_image.size = c.views[1].size;
  floor_image.luminance.assign(size_t(floor_image.size) * size_t(floor_image.size), 0.0f);
  annual::addViewImage(sets[0].coefficients.views[1], hour, floor_image.luminance);
  const auto annual_halves = halfFluxes(floor_image), solve_halves = halfFluxes(open_refs[1].fisheye);
  const char* names[] = {"left", "right", "upper", "lower"};
  for (size_t k = 0; k < 4; ++k) {
    CAPTURE(names[k]);
    CHECK(annual_halves[k] == doctest::Approx(solve_halves[k]).epsilon(0.05));
  }
  CHECK(solve_halves[0] > 1.2 * solve_halves[1]);  // the halves differ enough to tell a mirror image
  CHECK(solve_halves[3] > 1.2 * solve_halves[2]);
  CHECK(glare::classify(a_open.dgp) == glare::GlareClass::Intolerable);
  CHECK(glare::classify(a_closed.dgp) != glare::GlareClass::Intolerable);
  CHECK(a_closed.dgp < 0.35);
  // The year's tallies over its one occupied hour.
  CHECK(result[0].open_summary.hours_per_class[size_t(glare::GlareClass::Intolerable)] == 1);
  CHECK(result[0].lm83_summary.hours_per_class[size_t(glare::GlareClass::Intolerable)] == 0);
  CHECK(result[0].open_summary.en17037.level == annual::en17037::Recommendation::NotMet);
  CHECK(result[0].lm83_summary.en17037.level == annual::en17037::Recommendation::High);

  // The sun's disc carries the beam the pane lets through, E_dn T(30 deg), wherever the eye sees
  // it: the open set's share of the beam.
  Glazing pane;
  pane.normal_transmittance = 0.8;
  pane.ior = 1.5;
  const double through = GlazingTransmittance(pane)(std::cos(30 * sky::kDeg));
  CHECK(sets[0].coefficients.views[0].sun_through[0] == doctest::Approx(through).epsilon(1e-4));
  CHECK(sets[1].coefficients.views[0].sun_through[0] == 0);  // behind the closed blind
}
