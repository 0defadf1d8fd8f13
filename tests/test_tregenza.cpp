// Tregenza and Reinhart sky patches against Tregenza (1987) and Radiance's reinhart.cal.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "core/error.h"
#include "sky/tregenza.h"

using namespace dayflux::sky;

namespace {

double deg(double rad) { return rad / kDeg; }

// Azimuth of a patch centre in degrees, in (-180, 180].
double centreAzimuthDeg(const SkyPatch& p) { return deg(std::atan2(p.centre.x, p.centre.y)); }

// Uniform on the upper hemisphere from raw mt19937_64 output (its sequence is fixed by the
// standard; the library's distributions are not).
struct HemisphereSampler {
  std::mt19937_64 rng{20240611};
  double unit() { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
  Enu next() {
    const double z = unit(), az = 2 * kPi * unit();
    const double r = std::sqrt(1 - z * z);
    return {r * std::sin(az), r * std::cos(az), z};
  }
};

std::shared_ptr<const SkyModel> model(const char* name, double alt = 0.4, double az = 3.0) {
  return std::shared_ptr<const SkyModel>(makeSkyModel(name, alt, az));
}

}  // namespace

TEST_CASE("Tregenza: 145 patches cover the hemisphere exactly (Tregenza 1987)") {
  const std::vector<SkyPatch>& p = tregenzaPatches();
  REQUIRE(p.size() == 145);
  double omega = 0, omega_cos = 0;
  for (const SkyPatch& q : p) {
    omega += q.solid_angle;
    omega_cos += q.solid_angle_cos;
  }
  CHECK(std::abs(omega - 2 * kPi) < 1e-12);
  CHECK(std::abs(omega_cos - kPi) < 1e-12);

  // Row table: first patch index, count, band, centre altitude, omega, cos-weighted omega.
  struct Row {
    int first, count;
    double lo, hi, centre, omega, omega_cos;
  };
  const Row rows[8] = {
      {1, 30, 0, 12, 6, 0.043545, 0.004527},     {31, 30, 12, 24, 18, 0.041642, 0.012798},
      {61, 24, 24, 36, 30, 0.047398, 0.023569},  {85, 24, 36, 48, 42, 0.040673, 0.027066},
      {109, 18, 48, 60, 54, 0.042893, 0.034511}, {127, 12, 60, 72, 66, 0.044522, 0.040450},
      {139, 6, 72, 84, 78, 0.045517, 0.044278},  {145, 1, 84, 90, 90, 0.034420, 0.034326},
  };
  for (const Row& r : rows) {
    CAPTURE(r.first);
    for (int k = 0; k < r.count; ++k) {
      const SkyPatch& q = p[r.first - 1 + k];
      CHECK(deg(q.altitude_lo) == doctest::Approx(r.lo).epsilon(1e-12));
      CHECK(deg(q.altitude_hi) == doctest::Approx(r.hi).epsilon(1e-12).scale(0));
      CHECK(deg(std::asin(q.centre.z)) == doctest::Approx(r.centre).epsilon(1e-9).scale(0));
      CHECK(std::abs(q.solid_angle - r.omega) <= 5e-7);
      CHECK(std::abs(q.solid_angle_cos - r.omega_cos) <= 5e-7);
      CHECK(glm::length(q.centre) == doctest::Approx(1.0).epsilon(1e-15).scale(0));
      if (r.count > 1) {
        const double width = 360.0 / r.count;
        double az = centreAzimuthDeg(q);
        if (az < 0) az += 360;
        CHECK(az == doctest::Approx(k * width).epsilon(1e-12));
        CHECK(deg(q.azimuth_hi - q.azimuth_lo) == doctest::Approx(width).epsilon(1e-12).scale(0));
      }
    }
  }
  // Patch 1 due north spanning -6..6 deg, patch 2 at 12 deg (east), 145 the zenith cap.
  CHECK(p[0].centre.x == doctest::Approx(0).epsilon(1e-15));
  CHECK(p[0].centre.y > 0.99);
  CHECK(deg(p[0].azimuth_lo) == doctest::Approx(-6).epsilon(1e-12).scale(0));
  CHECK(deg(p[0].azimuth_hi) == doctest::Approx(6).epsilon(1e-12).scale(0));
  CHECK(centreAzimuthDeg(p[1]) == doctest::Approx(12).epsilon(1e-12).scale(0));
  CHECK(p[1].centre.x > 0);
  CHECK(centreAzimuthDeg(p[7]) == doctest::Approx(84).epsilon(1e-12).scale(0));
  CHECK(p[144].centre == Enu(0, 0, 1));
  CHECK(deg(p[144].altitude_lo) == doctest::Approx(84).epsilon(1e-12).scale(0));
  CHECK(p[144].altitude_hi == kPi / 2);
  CHECK(p[144].azimuth_lo == 0);
  CHECK(p[144].azimuth_hi == 2 * kPi);
  CHECK(p[144].solid_angle == doctest::Approx(2 * kPi * (1 - std::cos(6 * kDeg))).epsilon(1e-13).scale(0));
  CHECK(p[144].solid_angle_cos ==
        doctest::Approx(kPi * std::cos(84 * kDeg) * std::cos(84 * kDeg)).epsilon(1e-13).scale(0));

  // Centre-sampled sums: sum omega sin(alt_centre) = 3.15880 and gendaylit's
  // sum (2 pi / 145) cos(zeta_centre) = 3.15716, both above pi.
  double centre_sum = 0, equal_area = 0;
  for (const SkyPatch& q : p) {
    centre_sum += q.solid_angle * q.centre.z;
    equal_area += 2 * kPi / 145 * q.centre.z;
  }
  CHECK(std::abs(centre_sum - 3.15880) <= 5e-6);
  CHECK(std::abs(equal_area - 3.15716) <= 5e-6);
}

TEST_CASE("Reinhart MF:n subdivisions (reinhart.cal)") {
  struct Case {
    int mf;
    size_t count;
    double row_deg, cap_half_deg, cap_omega;
  };
  const Case cases[5] = {{1, 145, 12.000000, 6.000000, 3.441995e-2},
                         {2, 577, 6.206897, 3.103448, 9.214833e-3},
                         {4, 2305, 3.157895, 1.578947, 2.385681e-3},
                         {6, 5185, 2.117647, 1.058824, 1.072851e-3},
                         {8, 9217, 1.592920, 0.796460, 6.070518e-4}};
  for (const Case& c : cases) {
    CAPTURE(c.mf);
    const std::vector<SkyPatch> p = reinhartPatches(c.mf);
    REQUIRE(p.size() == c.count);
    double omega = 0, omega_cos = 0;
    for (const SkyPatch& q : p) {
      omega += q.solid_angle;
      omega_cos += q.solid_angle_cos;
    }
    CHECK(std::abs(omega - 2 * kPi) < 1e-12);
    CHECK(std::abs(omega_cos - kPi) < 1e-12);
    CHECK(std::abs(deg(p[0].altitude_hi) - c.row_deg) <= 5e-7);
    CHECK(std::abs(90 - deg(p.back().altitude_lo) - c.cap_half_deg) <= 5e-7);
    CHECK(p.back().solid_angle == doctest::Approx(c.cap_omega).epsilon(1e-6).scale(0));
    // Regular patches: (2 pi / (MF n_r)) (sin alt_hi - sin alt_lo).
    const SkyPatch& q = p[p.size() / 2];
    const double n = std::round(2 * kPi / (q.azimuth_hi - q.azimuth_lo));
    CHECK(q.solid_angle ==
          doctest::Approx(2 * kPi / n * (std::sin(q.altitude_hi) - std::sin(q.altitude_lo)))
              .epsilon(1e-13).scale(0));
  }
  // MF:1 is the Tregenza set.
  const std::vector<SkyPatch> one = reinhartPatches(1);
  for (size_t i = 0; i < one.size(); ++i) {
    CHECK(one[i].altitude_lo == tregenzaPatches()[i].altitude_lo);
    CHECK(one[i].azimuth_lo == tregenzaPatches()[i].azimuth_lo);
    CHECK(one[i].solid_angle == tregenzaPatches()[i].solid_angle);
  }
  // MF:2 ordering: 60 patches in each of the two lowest rows, north first, going east.
  const std::vector<SkyPatch> two = reinhartPatches(2);
  CHECK(centreAzimuthDeg(two[0]) == doctest::Approx(0).epsilon(1e-12));
  CHECK(centreAzimuthDeg(two[1]) == doctest::Approx(6).epsilon(1e-12).scale(0));
  CHECK(two[59].altitude_lo == 0);
  CHECK(two[60].altitude_lo == two[59].altitude_hi);
  CHECK(centreAzimuthDeg(two[60]) == doctest::Approx(0).epsilon(1e-12));
  CHECK(deg(std::asin(two[0].centre.z)) == doctest::Approx(6.206897 / 2).epsilon(1e-6).scale(0));
  CHECK_THROWS_AS(reinhartPatches(0), dayflux::InternalError);
}

TEST_CASE("patchContaining: centres, random directions and boundaries") {
  for (int mf : {1, 2, 4}) {
    CAPTURE(mf);
    const std::vector<SkyPatch> p = reinhartPatches(mf);
    for (size_t i = 0; i < p.size(); ++i) {
      CHECK(patchContaining(p, p[i].centre) == static_cast<int>(i));
      CHECK(patchContains(p[i], p[i].centre));
    }
    HemisphereSampler sampler;
    const int n = mf == 1 ? 4000 : 1000;
    for (int s = 0; s < n; ++s) {
      const Enu d = sampler.next();
      const int i = patchContaining(p, d);
      REQUIRE(i >= 0);
      REQUIRE(i < static_cast<int>(p.size()));
      CHECK(patchContains(p[i], d));
      if (mf == 1 && s < 1000) {
        // Covered exactly once.
        int owners = 0;
        for (const SkyPatch& q : p) owners += patchContains(q, d) ? 1 : 0;
        CHECK(owners == 1);
      }
    }
  }
  const std::vector<SkyPatch>& t = tregenzaPatches();
  // Around north on the lowest band: 354..360 and 0..6 deg belong to patch 1.
  CHECK(patchContaining(t, enuFromAltAz(3 * kDeg, 355 * kDeg)) == 0);
  CHECK(patchContaining(t, enuFromAltAz(3 * kDeg, 359.9999 * kDeg)) == 0);
  CHECK(patchContaining(t, enuFromAltAz(3 * kDeg, 5.9 * kDeg)) == 0);
  CHECK(patchContaining(t, enuFromAltAz(3 * kDeg, 6.1 * kDeg)) == 1);
  CHECK(patchContaining(t, enuFromAltAz(3 * kDeg, 353.9 * kDeg)) == 29);
  // Bands are [lo, hi): exactly on a boundary is the upper band.
  CHECK(patchContaining(t, enuFromAltAz(t[30].altitude_lo, 0)) == 30);
  CHECK(patchContaining(t, enuFromAltAz(t[30].altitude_lo - 1e-9, 0)) == 0);
  CHECK(patchContaining(t, {0, 0, 1}) == 144);
  CHECK(patchContaining(t, enuFromAltAz(84.5 * kDeg, 1.0)) == 144);
  CHECK(patchContaining(t, enuFromAltAz(83.9 * kDeg, 0)) == 138);
  CHECK(patchContaining(t, enuFromAltAz(83.9 * kDeg, 61 * kDeg)) == 139);
  // Horizon and slightly below count as the lowest band.
  CHECK(patchContaining(t, enuFromAltAz(0, 85 * kDeg)) == 7);
  CHECK(patchContaining(t, {1, 0, 0}) == 8);  // due east is the lower edge of patch 9
  CHECK(patchContaining(t, glm::normalize(Enu(0, 1, -1e-9))) == 0);
  // Exact azimuth boundaries, from the stored bounds.
  for (size_t i = 0; i < 144; ++i) {
    const SkyPatch& q = t[i];
    const double alt = 0.5 * (q.altitude_lo + q.altitude_hi);
    const int at_lo = patchContaining(t, enuFromAltAz(alt, q.azimuth_lo));
    CHECK(patchContains(t[at_lo], enuFromAltAz(alt, q.azimuth_lo)));
  }
  CHECK_THROWS_AS(patchContaining(std::vector<SkyPatch>(100), {0, 0, 1}), dayflux::InternalError);
}

TEST_CASE("integratePatches: uniform and overcast skies") {
  // Uniform sky of 1 cd/m2: each patch gives its exact solid angles, the sum pi horizontally.
  const Sky uniform(model("uniform"), kPi);
  REQUIRE(uniform.luminance({0, 0, 1}) == doctest::Approx(1.0).epsilon(1e-15));
  for (int mf : {1, 2}) {
    const std::vector<SkyPatch> p = reinhartPatches(mf);
    const std::vector<PatchLuminance> u = integratePatches(uniform, p);
    REQUIRE(u.size() == p.size());
    double h = 0, n = 0;
    for (size_t i = 0; i < p.size(); ++i) {
      CHECK(u[i].integral == doctest::Approx(p[i].solid_angle).epsilon(1e-12).scale(0));
      CHECK(u[i].horizontal == doctest::Approx(p[i].solid_angle_cos).epsilon(1e-12).scale(0));
      h += u[i].horizontal;
      n += u[i].integral;
    }
    CHECK(std::abs(h - kPi) < 1e-9);
    CHECK(std::abs(n - 2 * kPi) < 1e-9);
  }
  // Moon-Spencer: E_h = 7 pi / 9 Lz.
  const Sky overcast(model("cie-overcast"), 12345);
  const std::vector<PatchLuminance> o = integratePatches(overcast, tregenzaPatches());
  double h = 0;
  for (const PatchLuminance& q : o) h += q.horizontal;
  CHECK(h == doctest::Approx(7 * kPi / 9 * overcast.zenithLuminance()).epsilon(1e-4).scale(0));
  CHECK(h == doctest::Approx(12345).epsilon(1e-4).scale(0));
  // A clear sky, patch-integrated, recovers its diffuse horizontal illuminance (to the
  // quadrature of the circumsolar patch), closer with more samples.
  const Sky clear(model("cie:12", 40 * kDeg, 135 * kDeg), 20000);
  double h8 = 0, h32 = 0;
  for (const PatchLuminance& q : integratePatches(clear, tregenzaPatches(), 8)) h8 += q.horizontal;
  for (const PatchLuminance& q : integratePatches(clear, tregenzaPatches(), 32))
    h32 += q.horizontal;
  CHECK(h8 == doctest::Approx(20000).epsilon(2e-3).scale(0));
  CHECK(h32 == doctest::Approx(20000).epsilon(2e-4).scale(0));
  CHECK(std::abs(h32 - 20000) < std::abs(h8 - 20000));
  CHECK_THROWS_AS(integratePatches(clear, tregenzaPatches(), 0), dayflux::InternalError);
}
