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
#include "sunny_room.h"
#include "scene/orientation.h"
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

// The whole image's vertical illuminance for an hour of sky `model` scaled by `scale` and a
// ground of luminance `ground` (no sun).
double hourEv(const annual::ViewCoefficients& v, const sky::SkyModel& model, double scale, double ground) {
  std::vector<double> patches(v.columns.patches, 0.0);
  annual::HourOutside hour;
  hour.patch_luminance = &patches;
  hour.ground_luminance = ground;
  hour.sky = &model;
  hour.sky_scale = scale;
  glare::FisheyeImage image;
  image.size = v.size;
  image.luminance.assign(size_t(v.size) * size_t(v.size), 0.0f);
  annual::addViewImage(v, hour, image.luminance);
  return glare::verticalIlluminance(image);
}

// The same for a uniform sky of luminance L.
double uniformHourEv(const annual::ViewCoefficients& v, double L, double ground) {
  const auto model = sky::makeSkyModel("uniform", 0, 0);
  return hourEv(v, *model, L / model->relativeLuminance({0, 0, 1}), ground);
}

// Ev = integral of L(d) T(theta_w) cos(theta_view) cos(theta_w) / r^2 dA over the part of the
// z = 5 rectangle x 1..3, y y0..y1 seen from `eye`, by a fine midpoint sum: the sky `luminance`
// (scene direction -> cd/m2) seen through a pane `t` (cos -> transmittance).
template <class Luminance, class Pane>
double throughRectangle(const glm::dvec3& eye, const glm::dvec3& view, double y0, double y1, Luminance luminance,
                        Pane t) {
  const int n = 500;
  double ev = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const glm::dvec3 p(1 + 2.0 * (i + 0.5) / n, y0 + (y1 - y0) * (j + 0.5) / n, 5);
      const glm::dvec3 d = p - eye;
      const double r2 = glm::dot(d, d), r = std::sqrt(r2);
      const double cos_w = d.z / r, cos_v = glm::dot(d / r, view);
      if (cos_v <= 0) continue;
      ev += luminance(d / r) * t(cos_w) * cos_v * cos_w / r2 * (2.0 / n) * ((y1 - y0) / n);
    }
  }
  return ev;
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
  // A CIE clear sky, its sun (not drawn) to the south-east and 40 degrees up: the sky is brighter
  // on one side, so a picture mirrored or turned would read another Ev.
  const auto clear = sky::makeSkyModel("cie-clear", 40 * sky::kDeg, 135 * sky::kDeg);
  const Orientation north(0);
  auto sky_at = [&](const glm::dvec3& d) { return 1000 * clear->relativeLuminance(north.toEnu(d)); };
  for (size_t i = 0; i < c.views.size(); ++i) {
    const std::string label = i == 0 ? "level view" : "turned view";
    CHECK_VALIDATION(kOpeningView, label + ", CIE clear sky alone", hourEv(c.views[i], *clear, 1000, 0),
                     throughRectangle(eye, looks[i].dir, 1.5, 2.1, sky_at, [](double) { return 1.0; }), 0.01);
  }
}

TEST_CASE("annual glare: through glazing the sky is seen times the pane's transmittance at each angle") {
  // The level view of the black room through a window of glass 0.8 (n 1.52), the ground black:
  // Ev = L * integral of T(theta) cos^2(theta) / r^2 dA over the window's part above the eye,
  // by a fine midpoint sum (the view's axis is the window's normal).
  const Scene scene = blackRoom(true);
  // From the room's middle, and 0.3 m from the pane, where the glass is seen up to 73 degrees off
  // its normal and T(theta) falls well below T(0).
  const glm::dvec3 eyes[] = {{2, 1.5, 2.5}, {2, 1.5, 4.7}};
  annual::CoefficientRequest q = request(0.5);
  for (const glm::dvec3& eye : eyes) {
    ViewCamera v;
    v.position = eye;
    v.direction = {0, 0, 1};
    q.views.push_back(v);
  }
  Progress quiet(true);
  const annual::Coefficients c = annual::computeCoefficients(scene, {{{2, 0.8, 2.5}, {0, 1, 0}}}, q, quiet);
  Glazing pane;
  pane.normal_transmittance = 0.8;
  pane.ior = 1.52;
  const GlazingTransmittance t(pane);
  const double L = 1000;
  for (size_t i = 0; i < 2; ++i) {
    const double ev = throughRectangle(eyes[i], {0, 0, 1}, 1.5, 2.1, [&](const glm::dvec3&) { return L; }, t);
    CHECK_VALIDATION(kOpeningView, std::string("level view through glass 0.8, sky alone, ") + (i ? "0.3 m" : "2.5 m") +
                                       " from the pane",
                     uniformHourEv(c.views[i], L, 0), ev, 0.01);
  }
}

namespace {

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

// The hour of a solve's sky and sun, for the coefficients `c`.
struct SolvedHour {
  std::vector<double> patches;
  annual::HourOutside hour;
};
SolvedHour hourOf(const SolveResult& solved, const annual::Coefficients& c) {
  const sky::DaylightConditions& day = solved.daylight;
  SolvedHour h;
  h.patches = annual::patchLuminances(day.sky->model(), sky::horizontalIntegral(day.sky->model()),
                                      day.sky->diffuseHorizontal(), c.patches);
  h.hour.ground_luminance = day.ground_luminance;
  h.hour.direct_normal = day.sun.direct_normal;
  h.hour.sun_index = 0;
  h.hour.sun = day.sun.direction();
  h.hour.sun_bins = annual::sunBinWeights(c.sun_bins, h.hour.sun);
  h.hour.sky = &day.sky->model();
  h.hour.sky_scale = day.sky->scale();
  return h;
}


}  // namespace

TEST_CASE("annual glare: the hour's DGP agrees with the solve's fisheye; the sun in the glazing is intolerable, the blind drawn is not") {
  const Scene scene = test::sunnyRoom();
  ViewCamera v;
  v.name = "into the sun";
  v.position = {1.5, 0.6, 2.5};
  v.direction = glm::normalize(glm::dvec3(0, 0.3, 1));
  Progress quiet(true);
  // The point-in-time solves, open and closed: their sky and sun are the hour's.
  const SolveResult open = solveScene(scene, test::sunnySolve(false), quiet);
  const SolveResult closed = solveScene(scene, test::sunnySolve(true), quiet);
  // And a view away from the window, down at the sun's patch on the floor: no sun in it, the
  // patch its glare source, DGP well below the cap.
  ViewCamera floor = v;
  floor.name = "the sunlit floor";
  floor.direction = glm::normalize(glm::dvec3(0.3, -0.5, -1));  // turned: left and right differ
  GlareSettings solve_glare;
  const auto open_refs = evaluateViewGlare(test::sunnySolve(false), open, {v, floor}, solve_glare);
  const glare::GlareResult& open_ref = open_refs[0].result;
  const glare::GlareResult& floor_ref = open_refs[1].result;
  const glare::GlareResult closed_ref = evaluateViewGlare(test::sunnySolve(true), closed, {v}, solve_glare)[0].result;

  const sky::DaylightConditions& day = open.daylight;
  REQUIRE(day.sky != nullptr);
  const sky::Enu sun = day.sun.direction();
  annual::CoefficientRequest q = request(0.25);
  q.sun_directions = {sun};
  q.views = {v, floor};
  const auto sets = annual::computeCoefficientSets(scene, {{{1.5, 0.8, 2}, {0, 1, 0}}}, q, quiet);
  REQUIRE(sets.size() == 2);  // the blind open, closed
  const annual::Coefficients& c = sets[0].coefficients;
  SolvedHour solved_hour = hourOf(open, c);
  annual::HourOutside& hour = solved_hour.hour;
  hour.patch_luminance = &solved_hour.patches;
  annual::AnnualGlareOptions options;
  options.glare.low_light = false;  // as the solve's default
  annual::GlareYear year(scene, sets, options, 1);
  year.addHour(0, true, hour, 1u);  // the hour's LM-83 choice: the blind closed
  const auto result = year.result();
  REQUIRE(result.size() == 2);
  const annual::HourGlare& a_open = result[0].open[0];
  const annual::HourGlare& a_closed = result[0].lm83[0];
  CHECK(result[0].sun_in_view_hours == 1);

  CHECK_VALIDATION(kSolveAgreement, "Ev, blind open", a_open.ev, open_ref.ev, 0.01);
  CHECK_VALIDATION(kSolveAgreement, "Ev, blind closed", a_closed.ev, closed_ref.ev, 0.01);
  CHECK_VALIDATION_ABS(kSolveAgreement, "DGP, blind open", a_open.dgp, open_ref.dgp, 0.02);
  CHECK_VALIDATION_ABS(kSolveAgreement, "DGP, blind closed", a_closed.dgp, closed_ref.dgp, 0.02);
  const annual::HourGlare& a_floor = result[1].open[0];
  CHECK(result[1].sun_in_view_hours == 0);
  CHECK(floor_ref.dgp > 0.25);  // the patch is a source: the comparison is not at DGP's floor or cap
  CHECK(floor_ref.dgp < 0.9);
  CHECK_VALIDATION(kSolveAgreement, "Ev, the sunlit floor", a_floor.ev, floor_ref.ev, 0.01);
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

TEST_CASE("annual glare: the sun's disc through dim glass, off the line of sight above and below, as the solve's fisheye judges it") {
  // Glass 0.05: the sun seen through it gives DGP well short of the cap, so the disc's luminance,
  // solid angle and position index all show in DGP. One view, turned left, has the sun up and to
  // the right of its line of sight; the other, turned right, looks up past it (the sun below the
  // line, to the left).
  const Scene scene = test::sunnyRoom(0.05);
  ViewCamera above, below;
  above.name = "the sun above the line of sight";
  above.position = below.position = {1.5, 0.6, 2.5};
  above.direction = glm::normalize(glm::dvec3(0.5, 0.05, 1));
  below.name = "the sun below the line of sight";
  below.direction = glm::normalize(glm::dvec3(-0.3, 0.9, 1));
  Progress quiet(true);
  const SolveResult solved = solveScene(scene, test::sunnySolve(false), quiet);
  const auto refs = evaluateViewGlare(test::sunnySolve(false), solved, {above, below}, GlareSettings{});
  annual::CoefficientRequest q = request(0.25);
  q.sun_directions = {solved.daylight.sun.direction()};
  q.views = {above, below};
  const auto sets = annual::computeCoefficientSets(scene, {{{1.5, 0.8, 2}, {0, 1, 0}}}, q, quiet);
  SolvedHour h = hourOf(solved, sets[0].coefficients);
  h.hour.patch_luminance = &h.patches;
  annual::AnnualGlareOptions options;
  options.glare.low_light = false;
  annual::GlareYear year(scene, sets, options, 1);
  year.addHour(0, true, h.hour, 0u);
  const auto result = year.result();
  REQUIRE(result.size() == 2);
  for (size_t v = 0; v < 2; ++v) {
    CAPTURE(v);
    REQUIRE(refs[v].sun_in_view);
    CHECK(result[v].sun_in_view_hours == 1);
    const glare::GlareResult& ref = refs[v].result;
    CHECK(ref.dgp > 0.3);  // the comparison is away from DGP's cap and floor
    CHECK(ref.dgp < 0.95);
    const std::string label = v == 0 ? "dim glass, the sun above the line of sight" : "dim glass, the sun below it";
    CHECK_VALIDATION(kSolveAgreement, "Ev, " + label, result[v].open[0].ev, ref.ev, 0.01);
    CHECK_VALIDATION_ABS(kSolveAgreement, "DGP, " + label, result[v].open[0].dgp, ref.dgp, 0.02);
  }
  // Above the line Guth's index applies, below it Iwata's: the sun's source knows which it is.
  const glm::vec3 sun_above = sets[0].coefficients.views[0].sun_in_view[0];
  const glm::vec3 sun_below = sets[0].coefficients.views[1].sun_in_view[0];
  CHECK(sun_above.y > 0);
  CHECK(sun_above.x > 0);  // to the right
  CHECK(sun_below.y < 0);
  CHECK(sun_below.x < 0);
}
