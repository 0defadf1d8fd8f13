#include "sky/tregenza.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.h"

namespace dayflux::sky {

namespace {

// Patches per Tregenza band, lowest first, and the number of patches below each band.
constexpr std::array<int, 7> kBandCount = {30, 30, 24, 24, 18, 12, 6};
constexpr std::array<int, 8> kBandStart = {0, 30, 60, 84, 108, 126, 138, 144};

// Reinhart's row height: 7 mf rows plus a cap of half a row's height fill the 90 degrees.
double rowHeight(int mf) { return (kPi / 2) / (7 * mf + 0.5); }

int patchesInRow(int mf, int row) { return mf * kBandCount[row / mf]; }

// Index of the first patch of `row` (0-based, 7 mf rows; row 7 mf is the cap).
int rowStart(int mf, int row) {
  const int band = row / mf;
  if (band >= 7) return 144 * mf * mf;
  return mf * mf * kBandStart[band] + (row % mf) * patchesInRow(mf, row);
}

std::vector<SkyPatch> buildPatches(int mf) {
  DAYFLUX_CHECK_GE(mf, 1);
  const int rows = 7 * mf;
  const double h = rowHeight(mf);
  std::vector<SkyPatch> out;
  out.reserve(144 * mf * mf + 1);
  for (int row = 0; row < rows; ++row) {
    const int n = patchesInRow(mf, row);
    const double lo = row * h, hi = (row + 1) * h;
    const double dz = std::sin(hi) - std::sin(lo);
    const double dz2 = std::sin(hi) * std::sin(hi) - std::sin(lo) * std::sin(lo);
    const double width = 2 * kPi / n;
    for (int k = 0; k < n; ++k) {
      SkyPatch p;
      p.altitude_lo = lo;
      p.altitude_hi = hi;
      // Centred on k * width, so patch 1 of each row straddles north. Its lower edge is the
      // last patch's upper edge less 2 pi, bit for bit, so no azimuth falls between the two.
      p.azimuth_lo = k == 0 ? (n - 0.5) * width - 2 * kPi : (k - 0.5) * width;
      p.azimuth_hi = (k + 0.5) * width;
      p.centre = enuFromAltAz(0.5 * (lo + hi), k * width);
      p.solid_angle = width * dz;
      p.solid_angle_cos = 0.5 * width * dz2;
      out.push_back(p);
    }
  }
  SkyPatch cap;
  cap.altitude_lo = rows * h;
  cap.altitude_hi = kPi / 2;
  cap.azimuth_lo = 0;
  cap.azimuth_hi = 2 * kPi;
  cap.centre = {0, 0, 1};
  const double s = std::sin(cap.altitude_lo);
  cap.solid_angle = 2 * kPi * (1 - s);
  cap.solid_angle_cos = kPi * (1 - s * s);
  out.push_back(cap);
  return out;
}

int multiplicationFactor(size_t patch_count) {
  DAYFLUX_CHECK_GE(patch_count, size_t{145});
  const int mf =
      static_cast<int>(std::lround(std::sqrt(static_cast<double>(patch_count - 1) / 144.0)));
  DAYFLUX_CHECK(mf >= 1 && static_cast<size_t>(144 * mf * mf + 1) == patch_count);
  return mf;
}

// Azimuth in [0, 2 pi) moved into the range of the patch that straddles north (the one whose
// lower edge is below 0); other patches take it as it is.
double azimuthFor(const SkyPatch& p, double az) {
  return p.azimuth_lo < 0 && az >= p.azimuth_hi ? az - 2 * kPi : az;
}

}  // namespace

const std::vector<SkyPatch>& tregenzaPatches() {
  static const std::vector<SkyPatch> patches = buildPatches(1);
  return patches;
}

std::vector<SkyPatch> reinhartPatches(int mf) { return buildPatches(mf); }

bool patchContains(const SkyPatch& p, const Enu& d) {
  const double alt = std::max(altitudeOf(d), 0.0);
  const bool cap = p.altitude_hi >= kPi / 2;
  if (alt < p.altitude_lo || (cap ? alt > p.altitude_hi : alt >= p.altitude_hi)) return false;
  if (cap) return true;
  const double az = azimuthFor(p, azimuthOf(d));
  return az >= p.azimuth_lo && az < p.azimuth_hi;
}

int patchContaining(const std::vector<SkyPatch>& patches, const Enu& d) {
  const int mf = multiplicationFactor(patches.size());
  const int rows = 7 * mf;
  const double alt = std::max(altitudeOf(d), 0.0);
  // The row from the altitude, then nudged so that the stored bounds (not this division)
  // decide directions that fall on a boundary.
  int row = std::min(static_cast<int>(alt / rowHeight(mf)), rows);
  while (row > 0 && alt < patches[rowStart(mf, row)].altitude_lo) --row;
  while (row < rows && alt >= patches[rowStart(mf, row)].altitude_hi) ++row;
  if (row == rows) return static_cast<int>(patches.size()) - 1;

  const int n = patchesInRow(mf, row);
  const int start = rowStart(mf, row);
  const double width = 2 * kPi / n;
  const double az = azimuthOf(d);
  int k = static_cast<int>(std::floor(az / width + 0.5)) % n;
  for (int step = 0; step < 2; ++step) {
    const SkyPatch& p = patches[start + k];
    const double a = azimuthFor(p, az);
    if (a < p.azimuth_lo)
      k = (k + n - 1) % n;
    else if (a >= p.azimuth_hi)
      k = (k + 1) % n;
    else
      break;
  }
  return start + k;
}

std::vector<PatchLuminance> integratePatches(const Sky& sky, const std::vector<SkyPatch>& patches,
                                             int samples) {
  DAYFLUX_CHECK_GE(samples, 1);
  std::vector<PatchLuminance> out(patches.size());
  std::vector<double> sin_az(samples), cos_az(samples);
  for (size_t i = 0; i < patches.size(); ++i) {
    const SkyPatch& p = patches[i];
    // Equal steps in sin(altitude) and azimuth cut the patch into equal solid angles, so the
    // weights are exact and a uniform sky sums to 2 pi L (and pi L horizontally: the midpoint
    // rule is exact for the linear cos z).
    const double z_lo = std::sin(p.altitude_lo);
    const double z_hi = p.altitude_hi >= kPi / 2 ? 1.0 : std::sin(p.altitude_hi);
    const double dz = (z_hi - z_lo) / samples;
    const double daz = (p.azimuth_hi - p.azimuth_lo) / samples;
    for (int j = 0; j < samples; ++j) {
      const double az = p.azimuth_lo + (j + 0.5) * daz;
      sin_az[j] = std::sin(az);
      cos_az[j] = std::cos(az);
    }
    double sum = 0, sum_cos = 0;
    Enu vec(0);
    for (int k = 0; k < samples; ++k) {
      const double z = z_lo + (k + 0.5) * dz;
      const double r = std::sqrt(std::max(0.0, 1 - z * z));
      double ring = 0;
      for (int j = 0; j < samples; ++j) {
        const Enu d{r * sin_az[j], r * cos_az[j], z};
        const double l = sky.luminance(d);
        ring += l;
        vec += l * d;
      }
      sum += ring;
      sum_cos += ring * z;
    }
    const double cell = dz * daz;
    out[i].integral = sum * cell;
    out[i].horizontal = sum_cos * cell;
    out[i].vector = vec * cell;
  }
  return out;
}

}  // namespace dayflux::sky
