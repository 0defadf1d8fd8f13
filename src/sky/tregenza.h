#pragma once
// The sky dome discretisations: Tregenza's 145 patches (Radiance ordering: patch 1 due north on
// the lowest band, numbering eastward, band by band, zenith last) and Reinhart's MF:n
// subdivisions (Tregenza 1987; Reinhart MF:n as in Radiance's reinhart.cal).
#include <vector>

#include "sky/sky_model.h"

namespace dayflux::sky {

struct SkyPatch {
  double altitude_lo = 0, altitude_hi = 0;  // radians
  double azimuth_lo = 0, azimuth_hi = 0;    // compass radians; the cap spans 0..2 pi; the
                                            // patch centred due north starts below 0
  Enu centre;                               // unit direction of the patch centre
  double solid_angle = 0;                   // sr, exact
  double solid_angle_cos = 0;               // integral of cos z over the patch, exact
};

// Patches 1..145 in Radiance order (index 0 of the vector is patch 1).
const std::vector<SkyPatch>& tregenzaPatches();
// Reinhart MF:mf sky patches (144 mf^2 + 1), mf = 1 gives the Tregenza set.
std::vector<SkyPatch> reinhartPatches(int mf);

// Index into `patches` (a tregenzaPatches() or reinhartPatches() set) of the patch containing
// direction d (d.z >= 0; lower directions count as on the horizon). Bands are [lo, hi) in
// altitude and azimuth, the cap includes the zenith.
int patchContaining(const std::vector<SkyPatch>& patches, const Enu& d);
// Whether d lies within the patch's altitude and azimuth bounds (azimuth taken modulo 2 pi).
bool patchContains(const SkyPatch& patch, const Enu& d);

struct PatchLuminance {
  double integral = 0;  // integral of L over the patch solid angle (cd/m2 * sr): the normal
                        // illuminance the patch gives a surface facing its centre
  double horizontal = 0;  // integral of L cos z over the patch: its horizontal illuminance
  // Integral of L times the direction over the patch: the patch as one parallel beam along this
  // vector's direction, of normal illuminance its length, lights any plane that sees the whole
  // patch exactly as the patch does (n . vector = integral of L cos), unlike a beam from the
  // centre (which overstates a uniform sky on a horizontal plane by 0.55 %).
  Enu vector{0, 0, 0};
};

// Each patch's luminance integrated over its solid angle by subdividing it `samples` x
// `samples` (midpoint rule in sin(altitude) and azimuth), not sampled at its centre.
std::vector<PatchLuminance> integratePatches(const Sky& sky, const std::vector<SkyPatch>& patches,
                                             int samples = 8);

}  // namespace dayflux::sky
