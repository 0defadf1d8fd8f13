// Perez skies checked apart from the code: a black room lit through a facade or a roof opening
// under skies built from direct normal / diffuse horizontal irradiance, every sensor's diffuse
// illuminance against the continuous 1993 luminance model integrated over the opening
// (tests/perez_reference.h, written from Perez et al. 1990 and 1993 without src/sky), and the
// direct sun against the efficacy model's direct normal illuminance where the sun is seen. The sky
// is normalised by the reference's own integral of the whole dome.
//
// Frames: scene +Y up, -Z north (the default --north 0); the facade opening looks north, so a
// sun at azimuth 15 deg is in front of it and one at 200 deg behind it.
//
// Every receiver sees the whole opening above its own horizon. Where the horizon crosses the
// opening as a receiver sees it (a vertical sensor above the sill), the sensor's hybrid step
// credits each window element too small for its cells with the luminance along the ray
// through the element's centre, sky or ground, all or nothing: with the black ground used here
// that is -15 %..+7 % at the default 256-cell sensor hemicube and under 0.2 % at 1024, whatever
// the sky. That is the sensor's sampling of what it sees through a window, not the sky's, and
// is left to its own test.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "daylight/pipeline.h"
#include "gl_fixture.h"
#include "perez_reference.h"
#include "scene_builder.h"
#include "validation_log.h"

using namespace dayflux;

namespace {
const test::ValidationCase kPerez{
    "Perez skies", "Perez skies through openings",
    "the diffuse illuminance at sensors behind a facade opening, a glazed window and a roof opening, clearness bins 1 to 8, the sun in front (seen and beside the opening) and behind",
    "the continuous Perez 1993 model, implemented in the test from its coefficient table and normalised by its own integral of the dome, integrated over the cone seen through the opening (sun-centred Gauss-Legendre)"};
}  // namespace
namespace ref = dayflux::test::perez_ref;

namespace {

// One sky: the inputs of `dayflux solve --sky perez` (the sun's altitude is 90 deg less the
// zenith; its azimuth is chosen per case).
struct SkyCase {
  const char* label;
  double dni, dhi, zenith_deg;
  int day;
  double dew_point;
  int bin;  // the clearness bin the inputs are meant to fall in (checked)
};

// Several bins and brightnesses: overcast at moderate and at high brightness, a dull
// intermediate sky where Radiance's Delta >= 0.2 conditioning acts, two intermediate skies and
// the two clear bins, whose circumsolar peak is the sharpest (c exp(d gamma), d down to -5.6).
const SkyCase kFacadeSkies[] = {
    {"overcast", 0, 180, 58, 30, 8, 1},
    {"overcast, bright", 0, 350, 62, 30, 8, 1},
    {"intermediate, low brightness", 100, 100, 60, 100, 10, 3},
    {"intermediate, bin 2", 40, 200, 60, 300, 6, 2},
    {"intermediate, bin 5", 350, 160, 55, 120, 12, 5},
    {"clear, bin 7", 800, 90, 60, 200, 14, 7},
    {"clear, bin 8", 850, 70, 55, 200, 14, 8},
};
// The worked examples of tests/test_perez.cpp, under a roof light (their suns are higher).
const SkyCase kRoofSkies[] = {
    {"example 1 (bin 7)", 600, 120, 40, 172, 11, 7},
    {"example 2 (bin 1)", 0, 100, 60, 355, 5, 1},
    {"example 3 (bin 4)", 300, 200, 50, 80, 10, 4},
    {"example 4 (bin 8)", 850, 80, 30, 172, 15, 8},
};

ref::Input refInput(const SkyCase& s) {
  return {s.dni, s.dhi, s.zenith_deg * ref::kDeg, s.day, s.dew_point};
}

// Scene direction towards a sun at compass azimuth `az`, altitude `alt` (degrees).
glm::dvec3 sunScene(double alt, double az) {
  alt *= ref::kDeg;
  az *= ref::kDeg;
  return {std::sin(az) * std::cos(alt), std::sin(alt), -std::cos(az) * std::cos(alt)};
}

// The reference sky in absolute terms: cd/m2 towards a scene direction.
struct RefSky {
  ref::Model model;
  glm::dvec3 sun;
  double scale = 0;  // cd/m2 per unit of relative luminance
  double luminance(const glm::dvec3& d) const {
    const double gamma = std::acos(std::clamp(glm::dot(d, sun), -1.0, 1.0));
    return scale * ref::relativeLuminance(model, d.y, gamma);
  }
};

RefSky refSky(const SkyCase& s, double sun_azimuth) {
  RefSky r;
  r.model = ref::model(refInput(s));
  r.sun = sunScene(90 - s.zenith_deg, sun_azimuth);
  r.scale = r.model.e_vdh / ref::horizontalIntegral(r.model, {0, 1, 0}, r.sun);
  return r;
}

// A rectangular opening: corners o, o + u, o + u + v, o + v.
struct Opening {
  glm::dvec3 o, u, v;
  std::array<glm::dvec3, 4> corners() const { return {o, o + u, o + u + v, o + v}; }
  glm::dvec3 centre() const { return o + 0.5 * (u + v); }
};

// Whether the ray from p along d passes through the opening.
bool through(const Opening& w, const glm::dvec3& p, const glm::dvec3& d) {
  for (const glm::dvec3& n : ref::coneThrough(p, w.corners())) {
    if (glm::dot(n, d) <= 0) return false;
  }
  return true;
}

// The reference diffuse illuminance at a sensor: the sky through the opening, above the horizon
// (the ground is black here), on the sensor's side of its plane, weighted by the cosine and by
// `transmit(cos on the opening)`.
template <class T>
double refDiffuse(const RefSky& sky, const Opening& w, const Sensor& s, T&& transmit,
                  const ref::QuadratureOptions& opt = {}) {
  std::vector<glm::dvec3> cone = ref::coneThrough(s.position, w.corners());
  cone.push_back({0, 1, 0});
  cone.push_back(s.direction);
  const glm::dvec3 nw = glm::normalize(glm::cross(w.u, w.v));
  return ref::integrateCone(
      sky.sun, cone,
      [&](const glm::dvec3& d) {
        return sky.luminance(d) * glm::dot(d, s.direction) * transmit(std::abs(glm::dot(d, nw)));
      },
      opt);
}
double refDiffuse(const RefSky& sky, const Opening& w, const Sensor& s) {
  return refDiffuse(sky, w, s, [](double) { return 1.0; });
}

// The Fresnel pane of docs/validation.md, Glazing (n = 1.52, normal transmittance 0.88: internal
// transmissivity 0.958415), incoherent multiple reflections per polarisation, written here again so
// that the glazed case does not lean on src/daylight/glazing.
double paneTransmittance(double cos_i) {
  const double n = 1.52, tau_n = 0.958415;
  const double sin_t = std::sqrt(std::max(0.0, 1 - cos_i * cos_i)) / n;
  const double cos_t = std::sqrt(1 - sin_t * sin_t);
  const double rs = std::pow((cos_i - n * cos_t) / (cos_i + n * cos_t), 2);
  const double rp = std::pow((cos_t - n * cos_i) / (cos_t + n * cos_i), 2);
  const double tau = std::pow(tau_n, 1 / cos_t);
  auto slab = [&](double r) { return (1 - r) * (1 - r) * tau / (1 - r * r * tau * tau); };
  return 0.5 * (slab(rs) + slab(rp));
}

// y-m-d of a day of 2023 (not a leap year): --date only gives the day of the year here.
void setDate(sky::DaylightSpec& spec, int day_of_year) {
  static constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  int m = 0, d = day_of_year;
  while (d > kDays[m]) d -= kDays[m++];
  spec.year = 2023;
  spec.month = m + 1;
  spec.day = d;
}

SolveRequest perezRequest(const SkyCase& s, double sun_azimuth, bool exact_view) {
  SolveRequest r;
  r.scene_path = "<perez test>";
  r.daylight.sky = "perez";
  r.daylight.sky_given = true;
  r.daylight.dni = s.dni;
  r.daylight.dhi = s.dhi;
  r.daylight.dew_point = s.dew_point;
  r.daylight.sun_altitude = 90 - s.zenith_deg;
  r.daylight.sun_azimuth = sun_azimuth;
  setDate(r.daylight, s.day);
  // A black ground: what is seen below the horizon is then nothing, as in the reference.
  r.daylight.ground_reflectance = 0;
  r.mesh.element_size = 0.25;
  // Without the exact credit the reading is the hemicube's own, whose outline quantisation (half
  // a cell at each edge of the opening, up to 1.5 % here at the default 256) is above this
  // comparison's 1 % bound: those runs use 512 cells. Sensors centred on an opening's axis stand
  // a few millimetres off it, so its opposite edges do not quantise alike.
  r.sensor_exact = exact_view;
  if (!exact_view) r.sensor_hemicube = 512;
  r.backend = test::testBackend();
  return r;
}

void dropSurface(Scene& scene, const std::string& name) {
  const auto it = std::find_if(scene.surfaces.begin(), scene.surfaces.end(),
                               [&](const Surface& s) { return s.name == name; });
  REQUIRE(it != scene.surfaces.end());
  scene.surfaces.erase(it);
}

// A black room 6 m wide (x in [-3, 3]), 6 m deep (z in [0, 6]), 3 m high, with an opening
// (or a pane) 2.4 m x 1.4 m in the north wall z = 0, its sill at 0.9 m.
const Opening kFacadeOpening{{-1.2, 0.9, 0}, {2.4, 0, 0}, {0, 1.4, 0}};

Scene facadeRoom(bool glazed) {
  test::SceneBuilder b;
  const int black = b.material(glm::dvec3(0));
  const int pane = b.glass(0.88, 1.52);
  const double W = 6, D = 6, H = 3;
  b.boxInside({-3, 0, 0}, {3, H, D}, black);
  // The box is closed; its window wall comes back with the hole in it.
  dropSurface(b.scene(), "wall z-");
  const Opening& w = kFacadeOpening;
  b.rectangleWithHole({-3, 0, 0}, {W, 0, 0}, {0, H, 0}, (w.o.x + 3) / W, (w.o.x + w.u.x + 3) / W,
                      w.o.y / H, (w.o.y + w.v.y) / H, black);
  b.rectangle(w.o, w.u, w.v, glazed ? pane : black, glazed ? Role::Window : Role::Opening,
              "facade opening");
  return b.build();
}

// A black room 6 x 6 m, 3 m high, with a 1.6 m x 1.6 m opening at the centre of its ceiling.
const Opening kRoofOpening{{-0.8, 3, -0.8}, {1.6, 0, 0}, {0, 0, 1.6}};

Scene roofRoom() {
  test::SceneBuilder b;
  const int black = b.material(glm::dvec3(0));
  b.boxInside({-3, 0, -3}, {3, 3, 3}, black);
  dropSurface(b.scene(), "ceiling");
  // Front facing down, into the room.
  b.rectangleWithHole({-3, 3, -3}, {6, 0, 0}, {0, 0, 6}, 2.2 / 6, 3.8 / 6, 2.2 / 6, 3.8 / 6, black);
  const Opening& w = kRoofOpening;
  b.rectangle(w.o, w.u, w.v, black, Role::Opening, "roof opening");
  return b.build();
}

bool insideRoom(const glm::dvec3& p, const glm::dvec3& lo, const glm::dvec3& hi) {
  const double m = 0.05;
  return p.x > lo.x + m && p.x < hi.x - m && p.y > lo.y + m && p.y < hi.y - m && p.z > lo.z + m &&
         p.z < hi.z - m;
}

// The point at height y on the ray that leaves `target` towards the sun, walked back into the
// room: a sensor there sees the sun in the direction of `target`.
glm::dvec3 onSunRay(const glm::dvec3& target, const glm::dvec3& sun, double y) {
  return target - sun * ((target.y - y) / sun.y);
}

struct Row {
  std::string sky;
  int bin = 0;
  double epsilon = 0, delta = 0;
  std::string sun;
  int sensor = 0;
  double dayflux = 0, reference = 0;
  bool sun_seen = false;
};

// Solves the scene and compares every sensor, with the sensors' exact credit for elements in
// full view and without it (the hemicube's cells and rays alone); returns the rows of the
// former for the report.
std::vector<Row> compareOnce(const Scene& scene, const Opening& w, const SkyCase& s,
                             double sun_azimuth, const std::string& sun_label,
                             const std::vector<Sensor>& sensors, bool glazed, bool exact_view);

std::vector<Row> compare(const Scene& scene, const Opening& w, const SkyCase& s, double sun_azimuth,
                         const std::string& sun_label, const std::vector<Sensor>& sensors,
                         bool glazed = false) {
  compareOnce(scene, w, s, sun_azimuth, sun_label, sensors, glazed, false);
  return compareOnce(scene, w, s, sun_azimuth, sun_label, sensors, glazed, true);
}

std::vector<Row> compareOnce(const Scene& scene, const Opening& w, const SkyCase& s,
                             double sun_azimuth, const std::string& sun_label,
                             const std::vector<Sensor>& sensors, bool glazed, bool exact_view) {
  CAPTURE(exact_view);
  const RefSky sky = refSky(s, sun_azimuth);
  REQUIRE(sky.model.bin == s.bin);
  Progress quiet(true);
  const SolveResult r = solveScene(scene, perezRequest(s, sun_azimuth, exact_view), quiet, sensors);
  REQUIRE(r.readings.size() == sensors.size());
  // The level of the sky and of the sun: the efficacy model, independently implemented.
  CHECK(r.daylight.diffuse_horizontal == doctest::Approx(sky.model.e_vdh).epsilon(1e-9).scale(0));
  CHECK(r.daylight.sun.direct_normal == doctest::Approx(sky.model.e_vdn).epsilon(1e-9));
  // The shape's normalisation: the zenith luminance follows from the integral of the dome.
  CHECK(r.daylight.sky->zenithLuminance() ==
        doctest::Approx(sky.luminance({0, 1, 0})).epsilon(1e-5).scale(0));
  const glm::dvec3 nw = glm::normalize(glm::cross(w.u, w.v));
  std::vector<Row> rows;
  for (size_t i = 0; i < sensors.size(); ++i) {
    const std::string sky_label = s.label;
    CAPTURE(sky_label);
    CAPTURE(sun_label);
    CAPTURE(i);
    const Sensor& sn = sensors[i];
    const double diffuse =
        glazed ? refDiffuse(sky, w, sn, paneTransmittance) : refDiffuse(sky, w, sn);
    const bool seen =
        s.dni > 0 && glm::dot(sky.sun, sn.direction) > 0 && through(w, sn.position, sky.sun);
    const double sun_ref =
        seen ? sky.model.e_vdn * glm::dot(sky.sun, sn.direction) *
                   (glazed ? paneTransmittance(std::abs(glm::dot(sky.sun, nw))) : 1.0)
             : 0.0;
    const SensorReading& got = r.readings[i];
    const double got_diffuse = got.illuminance - got.sun;
    REQUIRE(diffuse > 0);
    CHECK_VALIDATION(kPerez,
                     std::string(exact_view ? "" : "hemicube only (512), ") + sky_label + ", sun " + sun_label +
                         ", sensor " + std::to_string(i),
                     got_diffuse, diffuse, 0.01);
    if (seen) {
      CHECK(got.sun == doctest::Approx(sun_ref).epsilon(0.01).scale(0));
    } else {
      CHECK(got.sun == 0);
    }
    rows.push_back({s.label, sky.model.bin, sky.model.epsilon, sky.model.delta, sun_label, int(i),
                    got_diffuse, diffuse, seen});
  }
  return rows;
}

void print(const std::vector<Row>& rows) {
  // With DAYFLUX_PEREZ_TABLE set, the comparison as a markdown table (docs/validation.md).
  if (!std::getenv("DAYFLUX_PEREZ_TABLE")) return;
  for (const Row& r : rows) {
    std::printf("| %s | %d | %.3f | %.3f | %s | %d%s | %.1f | %.1f | %+.2f %% |\n", r.sky.c_str(),
                r.bin, r.epsilon, r.delta, r.sun.c_str(), r.sensor, r.sun_seen ? " (sun)" : "",
                r.dayflux, r.reference, 100 * (r.dayflux / r.reference - 1));
  }
}

std::vector<Sensor> facadeSensors(const glm::dvec3& sun, bool front) {
  std::vector<Sensor> s = {
      {{0, 0.85, 1.0}, {0, 1, 0}},
      {{0.6, 0.85, 2.0}, {0, 1, 0}},
      {{-1.5, 0.85, 3.5}, {0, 1, 0}},
      {{1.8, 0.85, 5.0}, {0, 1, 0}},
      // Vertical and oblique receivers below the sill: the horizon does not cross the opening
      // as they see it (see the note at the top).
      {{0.0073, 0.85, 2.5}, {0, 0, -1}},  // off the opening's axis: see perezRequest
      {{-2.0, 0.85, 1.5}, glm::normalize(glm::dvec3(1, 0, -1))},
      {{2.0, 0.6, 3.0}, glm::normalize(glm::dvec3(-0.5, 0.5, -1))},
  };
  if (front) {
    // On the sun's ray through the opening's centre (the sun and its whole circumsolar region
    // in view), and on the ray passing 0.15 m above the head (the sun hidden by the wall just
    // above the opening's edge, the peak's flank in view).
    const Opening& w = kFacadeOpening;
    const glm::dvec3 head(0, w.o.y + w.v.y + 0.15, 0);
    for (const glm::dvec3& target : {w.centre(), head}) {
      const glm::dvec3 p = onSunRay(target, sun, 0.85);
      REQUIRE(insideRoom(p, {-3, 0, 0}, {3, 3, 6}));
      s.push_back({p, {0, 1, 0}});
    }
  }
  return s;
}

}  // namespace

TEST_CASE("perez sky: the reference reproduces the Perez worked examples (a check of the check)") {
  struct Printed {
    double epsilon, delta;
    int bin;
    double a, b, c, d, e, kd, kb, evdh, evdn, lv_zenith;
    double integral;  // tests/test_perez.cpp's independent tanh-sinh value
  };
  const Printed printed[] = {
      {4.69219, 0.11829, 7, -0.96810, -0.21749, 15.49879, -3.91514, 0.61336, 134.851, 102.755,
       16182, 61653, 0.52351, 2.42695306},
      {1.00000, 0.14097, 1, 0.83275, -0.60496, 0.50184, -0.41570, -0.02878, 120.091, -1, 12009, 0,
       1.91668, 5.407238447},
      {1.88662, 0.22537, 4, -1.04932, -0.58248, 13.58223, -3.21906, 0.15206, 124.578, 96.411, 24916,
       28923, 0.77872, 4.222403981},
      {10.24369, 0.06978, 8, -0.99202, -0.21008, 22.27558, -6.06475, 1.31368, 135.199, 104.641,
       10816, 88945, 0.57134, 2.160512401},
  };
  for (size_t i = 0; i < 4; ++i) {
    const SkyCase& s = kRoofSkies[i];
    const Printed& x = printed[i];
    const std::string sky_label = s.label;
    CAPTURE(sky_label);
    const ref::Model m = ref::model(refInput(s));
    CHECK(m.epsilon == doctest::Approx(x.epsilon).epsilon(1e-5));
    CHECK(m.delta == doctest::Approx(x.delta).epsilon(1e-4));
    CHECK(m.bin == x.bin);
    CHECK(m.a == doctest::Approx(x.a).epsilon(1e-5));
    CHECK(m.b == doctest::Approx(x.b).epsilon(1e-5));
    CHECK(m.c == doctest::Approx(x.c).epsilon(1e-5));
    CHECK(m.d == doctest::Approx(x.d).epsilon(1e-5));
    CHECK(m.e == doctest::Approx(x.e).epsilon(1e-4));
    CHECK(m.k_diffuse == doctest::Approx(x.kd).epsilon(1e-5));
    if (x.kb >= 0) CHECK(m.k_direct == doctest::Approx(x.kb).epsilon(1e-5));
    CHECK(m.e_vdh == doctest::Approx(x.evdh).epsilon(1e-4));
    CHECK(m.e_vdn == doctest::Approx(x.evdn).epsilon(1e-4));
    CHECK(ref::relativeLuminance(m, 1.0, s.zenith_deg * ref::kDeg) ==
          doctest::Approx(x.lv_zenith).epsilon(1e-5));
    // The dome's integral does not depend on the sun's azimuth; about the sun, to 1e-9.
    const glm::dvec3 sun = sunScene(90 - s.zenith_deg, 123);
    CHECK(ref::horizontalIntegral(m, {0, 1, 0}, sun) == doctest::Approx(x.integral).epsilon(1e-9).scale(0));
  }
}

TEST_CASE("perez sky: the cone quadrature against closed forms and against itself") {
  // A uniform sky of unit luminance through a facade opening gives pi times the view factor:
  // docs/validation.md, Daylight through openings (facade: 1 x 1 m, D = 1 m, point opposite the
  // sill's centre: 7.1093 %; roof opening: 1 x 1 m, h = 3 m: 3.4107 %), wherever the pole of the
  // polar coordinates is.
  const Opening facade{{-0.5, 0, -1}, {1, 0, 0}, {0, 1, 0}};
  const Opening roof{{-0.5, 3, -0.5}, {1, 0, 0}, {0, 0, 1}};
  const Sensor at_sill{{0, 0, 0}, {0, 1, 0}};
  for (const glm::dvec3& pole : {glm::dvec3(0, 1, 0), glm::normalize(glm::dvec3(0.1, 0.5, -1)),
                                 glm::normalize(glm::dvec3(1, 0.2, 0.3))}) {
    std::vector<glm::dvec3> cone = ref::coneThrough(at_sill.position, facade.corners());
    cone.push_back({0, 1, 0});
    const double e = ref::integrateCone(pole, cone, [](const glm::dvec3& d) { return d.y; });
    CHECK(100 * e / ref::kPi == doctest::Approx(7.1093).epsilon(1e-5).scale(0));
    const double r = ref::integrateCone(pole, ref::coneThrough(at_sill.position, roof.corners()),
                                        [](const glm::dvec3& d) { return d.y; });
    CHECK(100 * r / ref::kPi == doctest::Approx(3.4107).epsilon(1e-4).scale(0));
  }
  // The clear bin-8 sky with the sun inside the opening, and with the sun just outside its edge:
  // halving every panel changes nothing at 1e-8.
  const SkyCase& s = kFacadeSkies[6];
  const RefSky sky = refSky(s, 15);
  ref::QuadratureOptions fine;
  fine.phi_panels = 2 * fine.phi_panels;
  fine.gamma_panel = fine.gamma_panel / 2;
  const Opening& w = kFacadeOpening;
  for (const glm::dvec3& target : {w.centre(), glm::dvec3(0, w.o.y + w.v.y + 0.02, 0)}) {
    const Sensor sn{onSunRay(target, sky.sun, 0.85), {0, 1, 0}};
    const auto unit = [](double) { return 1.0; };
    const double coarse = refDiffuse(sky, w, sn, unit), finer = refDiffuse(sky, w, sn, unit, fine);
    CHECK(coarse == doctest::Approx(finer).epsilon(1e-8).scale(0));
  }
}

TEST_CASE("perez sky: facade opening, sun in front (circumsolar region in view) and behind") {
  const Scene scene = facadeRoom(false);
  std::vector<Row> all;
  for (const SkyCase& s : kFacadeSkies) {
    const glm::dvec3 front = sunScene(90 - s.zenith_deg, 15);
    for (const auto& [az, label] :
         {std::pair{15.0, "front, 15 deg"}, std::pair{70.0, "front, 70 deg"},
          std::pair{200.0, "behind, 200 deg"}}) {
      const auto rows =
          compare(scene, kFacadeOpening, s, az, label, facadeSensors(front, az == 15.0));
      all.insert(all.end(), rows.begin(), rows.end());
    }
  }
  // Something of each kind was seen: the sun itself, and not.
  int seen = 0;
  for (const Row& r : all) seen += r.sun_seen;
  CHECK(seen >= 7);
  print(all);
}

TEST_CASE("perez sky: glazed facade window, clear sky, sun in front") {
  const Scene scene = facadeRoom(true);
  const SkyCase& s = kFacadeSkies[5];
  const glm::dvec3 front = sunScene(90 - s.zenith_deg, 15);
  print(compare(scene, kFacadeOpening, s, 15, "front, 15 deg, glazed", facadeSensors(front, true),
                true));
}

TEST_CASE("perez sky: roof opening, the worked examples' skies, sun in view and beside it") {
  const Scene scene = roofRoom();
  const Opening& w = kRoofOpening;
  std::vector<Row> all;
  for (const SkyCase& s : kRoofSkies) {
    const double az = 150;
    const glm::dvec3 sun = sunScene(90 - s.zenith_deg, az);
    std::vector<Sensor> sensors = {
        {{0.0073, 0.85, -0.0041}, {0, 1, 0}},
        {{1.0, 0.85, 0.5}, {0, 1, 0}},
        {{-2.0, 0.85, -1.5}, {0, 1, 0}},
        {{2.5, 0.85, 2.5}, {0, 1, 0}},
        {{0, 1.5, 1.5}, glm::normalize(glm::dvec3(0, 0.6, -0.8))},
    };
    // Sun through the centre, and just beyond one edge (hidden, its flank in view).
    for (const glm::dvec3& target : {w.centre(), glm::dvec3(w.o.x + w.u.x + 0.1, 3, 0)}) {
      // On the work plane, or higher where a low sun would put it outside the room.
      const double y = std::max(0.85, 3 - 2.5 * sun.y / std::hypot(sun.x, sun.z));
      const glm::dvec3 p = onSunRay(target, sun, y);
      REQUIRE(insideRoom(p, {-3, 0, -3}, {3, 3, 3}));
      sensors.push_back({p, {0, 1, 0}});
    }
    const auto rows = compare(scene, w, s, az, "150 deg", sensors);
    all.insert(all.end(), rows.begin(), rows.end());
  }
  print(all);
}
