#pragma once
// The Perez all-weather sky (docs/method.md, section 4.2): sky parameters and luminous efficacy
// from irradiance (Perez, Ineichen, Seals, Michalsky & Stewart 1990, Solar Energy 44(5)), and the
// relative luminance distribution (Perez, Seals & Michalsky 1993, Solar Energy 50(3) with the
// erratum 51(5)). Constants and choices follow Radiance's gendaylit / gendaymtx, so that our
// skies can be compared with theirs; where the published ports disagree (a coefficient, the
// efficacy, the air mass, the normalisation) the choice is stated next to the constant in
// perez.cpp.
#include <optional>
#include <string>

#include "sky/sky_model.h"

namespace dayflux::sky {

// Solar constant used for the brightness Delta (W/m2), as Radiance (not ladybug's 1360).
inline constexpr double kPerezSolarConstant = 1367.0;

// Relative optical air mass, Kasten (1966), zenith in radians; finite up to Z = 90 deg.
double kastenAirMass(double zenith);
// Earth-orbit eccentricity correction (R0/R)^2, Spencer's series as Sen (2008) gives it,
// day of year 1..366.
double spencerEccentricity(int day_of_year);
// Precipitable water (cm) from the surface dew point (deg C): W = exp(0.07 Td - 0.075).
double precipitableWater(double dew_point);
// Sky clearness epsilon (Perez 1990 eq. 1); dhi > 0, zenith in radians.
double perezClearness(double dni, double dhi, double zenith);
// Sky brightness Delta = dhi m / (I_sc E0) (Perez 1990 eq. 2).
double perezBrightness(double dhi, double air_mass, double eccentricity);
// The clearness bin 1..8: [1, 1.065), [1.065, 1.23), [1.23, 1.5), [1.5, 1.95), [1.95, 2.8),
// [2.8, 4.5), [4.5, 6.2), [6.2, inf). Values below 1 (not physical, rounding) fall in bin 1.
int perezBin(double epsilon);

// The five parameters of the 1993 luminance model.
struct PerezCoefficients {
  double a = 0, b = 0, c = 0, d = 0, e = 0;
};
// The Delta actually used to evaluate the coefficient table (see perez.cpp): Radiance's
// conditioning (raised to 0.2 when 1.065 < epsilon < 2.8) and gendaylit's range [0.01, 0.6].
double perezModelBrightness(double epsilon, double delta);
// Coefficients for a bin, sun zenith (radians) and a brightness that is used as given (pass
// perezModelBrightness(...) for Radiance's behaviour).
PerezCoefficients perezCoefficients(int bin, double zenith, double delta);
// lv(zeta, gamma) = [1 + a exp(b / cos zeta)] [1 + c exp(d gamma) + e cos^2 gamma], with
// cos zeta no lower than 0.01 and negative values returned as 0 (see perez.cpp).
double perezRelativeLuminance(const PerezCoefficients& k, double cos_zeta, double gamma);

// Luminous efficacies of Perez 1990 Table 4 (lm/W) for the given bin.
struct PerezEfficacy {
  double global = 0;   // eq. 6, for dhi + dni cos Z
  double diffuse = 0;  // eq. 7
  double direct = 0;   // eq. 8, never negative
  double zenith_luminance_per_dhi = 0;  // eq. 9: zenith luminance (cd/m2) per W/m2 of dhi
};
PerezEfficacy perezEfficacy(int bin, double precipitable_water, double zenith, double delta);

// Every intermediate value from irradiance to the luminance distribution, for the tests and for
// summary.json.
struct PerezParameters {
  // inputs
  double dni = 0, dhi = 0;  // W/m2
  double zenith = 0;        // sun zenith, radians
  int day_of_year = 0;      // 0: none given, E0 = 1 (mean Sun-Earth distance)
  double dew_point = 0;     // deg C
  // sky parameters
  double air_mass = 0;            // m
  double eccentricity = 0;        // E0
  double delta = 0;               // brightness, as computed
  double epsilon = 0;             // clearness
  int bin = 0;                    // 1..8
  double delta_model = 0;         // Delta used for the coefficient table
  PerezCoefficients coefficients; // a..e
  // luminous efficacy
  double precipitable_water = 0;  // W, cm
  double k_global = 0, k_diffuse = 0, k_direct = 0;  // lm/W
  double global_illuminance = 0;   // E_vgh, lux
  double diffuse_illuminance = 0;  // E_vdh, lux
  double direct_illuminance = 0;   // E_vdn, lux
  double zenith_luminance_efficacy = 0;  // eq. 9 (cd/m2), an independent estimate; not used
  // luminance model normalised to E_vdh
  double lv_zenith = 0;       // lv towards the zenith
  double integral = 0;        // integral of lv cos zeta over the hemisphere (sr)
  double zenith_luminance = 0;  // Lz = lv_zenith E_vdh / integral (cd/m2)
};

// From direct normal and diffuse horizontal irradiance (W/m2; dhi > 0, dni >= 0) at a sun
// zenith below 90 deg (radians). day_of_year 0 means "not known": E0 = 1.
PerezParameters perezFromIrradiance(double dni, double dhi, double zenith, int day_of_year,
                                    double dew_point);

// The 1993 distribution as a SkyModel, for a sun above the horizon.
class PerezSky final : public SkyModel {
 public:
  PerezSky(const PerezCoefficients& coefficients, double sun_altitude, double sun_azimuth);
  double relativeLuminance(const Enu& d) const override;
  std::string name() const override { return "perez"; }
  std::optional<Enu> sunDirection() const override { return sun_; }
  const PerezCoefficients& coefficients() const { return k_; }

 private:
  PerezCoefficients k_;
  Enu sun_;
};

}  // namespace dayflux::sky
