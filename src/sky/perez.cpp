#include "sky/perez.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.h"

namespace dayflux::sky {

namespace {

// Perez, Seals & Michalsky (1993) Table 1, one row per clearness bin: for each of a, b, c, d, e
// the four numbers p1..p4 of p = p1 + p2 Z + Delta (p3 + p4 Z) (bin 1's c and d use other forms,
// see perezCoefficients). The values are those of Radiance's gendaylit and gendaymtx, which agree
// with each other and with at least six further ports; one port (astk) has a2 = -0.2215 for bin 3,
// a transcription slip against everyone else's -0.2515.
constexpr std::array<std::array<std::array<double, 4>, 5>, 8> kLuminance = {{
    {{{1.3525, -0.2576, -0.2690, -1.4366},
      {-0.7670, 0.0007, 1.2734, -0.1233},
      {2.8000, 0.6004, 1.2375, 1.0000},
      {1.8734, 0.6297, 0.9738, 0.2809},
      {0.0356, -0.1246, -0.5718, 0.9938}}},
    {{{-1.2219, -0.7730, 1.4148, 1.1016},
      {-0.2054, 0.0367, -3.9128, 0.9156},
      {6.9750, 0.1774, 6.4477, -0.1239},
      {-1.5798, -0.5081, -1.7812, 0.1080},
      {0.2624, 0.0672, -0.2190, -0.4285}}},
    {{{-1.1000, -0.2515, 0.8952, 0.0156},
      {0.2782, -0.1812, -4.5000, 1.1766},
      {24.7219, -13.0812, -37.7000, 34.8438},
      {-5.0000, 1.5218, 3.9229, -2.6204},
      {-0.0156, 0.1597, 0.4199, -0.5562}}},
    {{{-0.5484, -0.6654, -0.2672, 0.7117},
      {0.7234, -0.6219, -5.6812, 2.6297},
      {33.3389, -18.3000, -62.2500, 52.0781},
      {-3.5000, 0.0016, 1.1477, 0.1062},
      {0.4659, -0.3296, -0.0876, -0.0329}}},
    {{{-0.6000, -0.3566, -2.5000, 2.3250},
      {0.2937, 0.0496, -5.6812, 1.8415},
      {21.0000, -4.7656, -21.5906, 7.2492},
      {-3.5000, -0.1554, 1.4062, 0.3988},
      {0.0032, 0.0766, -0.0656, -0.1294}}},
    {{{-1.0156, -0.3670, 1.0078, 1.4051},
      {0.2875, -0.5328, -3.8500, 3.3750},
      {14.0000, -0.9999, -7.1406, 7.5469},
      {-3.4000, -0.1078, -1.0750, 1.5702},
      {-0.0672, 0.4016, 0.3017, -0.4844}}},
    {{{-1.0000, 0.0211, 0.5025, -0.5119},
      {-0.3000, 0.1922, 0.7023, -1.6317},
      {19.0000, -5.0000, 1.2438, -1.9094},
      {-4.0000, 0.0250, 0.3844, 0.2656},
      {1.0468, -0.3788, -2.4517, 1.4656}}},
    {{{-1.0500, 0.0289, 0.4260, 0.3590},
      {-0.3250, 0.1156, 0.7781, 0.0025},
      {31.0625, -14.5000, -46.1148, 55.3750},
      {-7.2312, 0.4050, 13.3500, 0.6234},
      {1.5000, -0.6426, 1.8564, 0.5636}}},
}};

// Perez et al. (1990) Table 4: a, b, c, d per bin for each efficacy model.
using EfficacyTable = std::array<std::array<double, 4>, 8>;
constexpr EfficacyTable kGlobal = {{{96.63, -0.47, 11.50, -9.16},
                                    {107.54, 0.79, 1.79, -1.19},
                                    {98.73, 0.70, 4.40, -6.95},
                                    {92.72, 0.56, 8.36, -8.31},
                                    {86.73, 0.98, 7.10, -10.94},
                                    {88.34, 1.39, 6.06, -7.60},
                                    {78.63, 1.47, 4.93, -11.37},
                                    {99.65, 1.86, -4.46, -3.15}}};
// Bin 3's c is -5.53 as in gendaylit and gendaymtx; ladybug has -5.52.
// We side with Radiance so that our skies compare with gendaylit's digit for digit; the
// difference is 0.01 lm/W times cos Z, far below the model's own scatter.
constexpr EfficacyTable kDiffuse = {{{97.24, -0.46, 12.00, -8.91},
                                     {107.22, 1.15, 0.59, -3.95},
                                     {104.97, 2.96, -5.53, -8.77},
                                     {102.39, 5.59, -13.95, -13.90},
                                     {100.71, 5.94, -22.75, -23.74},
                                     {106.42, 3.83, -36.15, -28.83},
                                     {141.88, 1.90, -53.24, -14.03},
                                     {152.23, 0.35, -45.27, -7.98}}};
constexpr EfficacyTable kDirect = {{{57.20, -4.55, -2.98, 117.12},
                                    {98.99, -3.46, -1.21, 12.38},
                                    {109.83, -4.90, -1.71, -8.81},
                                    {110.34, -5.84, -1.99, -4.56},
                                    {106.36, -3.97, -1.75, -6.16},
                                    {107.19, -1.25, -1.51, -26.73},
                                    {105.75, 0.77, -1.26, -34.44},
                                    {101.18, 1.58, -1.10, -8.29}}};
// Zenith luminance (eq. 9). Radiance does not carry this table; these values are ladybug's
// (the only source read for it), so the result is reported for information, never used to scale
// the sky: the sky is scaled by E_vdh, which is what gendaylit and gendaymtx do.
constexpr EfficacyTable kZenith = {{{40.86, 26.77, -29.59, -45.75},
                                    {26.58, 14.73, 58.46, -21.25},
                                    {19.34, 2.28, 100.00, 0.25},
                                    {13.25, -1.39, 124.79, 15.66},
                                    {14.47, -5.09, 160.09, 9.13},
                                    {19.76, -3.88, 154.61, -19.21},
                                    {28.39, -9.67, 151.58, -69.39},
                                    {42.91, -19.62, 130.80, -164.08}}};

// Lower edges of bins 2..8. Bin 7 is [4.5, 6.2) and bin 8 everything from 6.2 up: EnergyPlus once
// mis-coded the upper bound of bin 7 (issue #2619), which the tests check explicitly.
constexpr std::array<double, 7> kBinEdges = {1.065, 1.23, 1.5, 1.95, 2.8, 4.5, 6.2};

// gendaylit's validity range of the brightness (check_parametrization); gendaymtx only keeps the
// lower bound. See perezModelBrightness.
constexpr double kDeltaMin = 0.01;
constexpr double kDeltaMax = 0.6;

// perezlum.cal evaluates cos(zeta) no lower than this, so exp(b / cos zeta) stays finite at and
// below the horizon; we do the same (it changes lv only within 0.57 deg of the horizon, where
// b < 0 has already driven exp(b / cos zeta) to ~exp(-20) or less for every realistic b).
constexpr double kMinCosZeta = 0.01;

}  // namespace

double kastenAirMass(double zenith) {
  // Kasten (1966), as Radiance; ladybug uses Kasten & Young (1989). The two differ by < 0.1 %
  // below Z = 80 deg and by ~1 % at 88 deg: we keep Radiance's for comparability with
  // gendaylit. 93.885 - Z stays positive for Z <= 90 deg.
  const double z_deg = zenith / kDeg;
  return 1.0 / (std::cos(zenith) + 0.15 * std::pow(93.885 - z_deg, -1.253));
}

double spencerEccentricity(int day_of_year) {
  const double g = 2 * kPi * (day_of_year - 1) / 365.0;  // day angle
  return 1.00011 + 0.034221 * std::cos(g) + 0.00128 * std::sin(g) + 0.000719 * std::cos(2 * g) +
         0.000077 * std::sin(2 * g);
}

double precipitableWater(double dew_point) {
  // Perez 1990 eq. 3 (after Wright et al.), as gendaylit and gendaymtx; ladybug's 0.08 would give
  // 2.37 cm instead of 2.00 cm at Td = 11 deg C.
  return std::exp(0.07 * dew_point - 0.075);
}

double perezClearness(double dni, double dhi, double zenith) {
  // kappa Z^3 with Z in radians (kappa = 1.041 is fitted for radians).
  const double kz3 = 1.041 * zenith * zenith * zenith;
  return ((dhi + dni) / dhi + kz3) / (1 + kz3);
}

double perezBrightness(double dhi, double air_mass, double eccentricity) {
  // Normalised by the extraterrestrial irradiance of the day, I_sc E0, as Perez defines it and
  // Radiance computes it; ladybug divides by a bare 1360.
  return dhi * air_mass / (kPerezSolarConstant * eccentricity);
}

int perezBin(double epsilon) {
  int bin = 1;
  for (const double edge : kBinEdges)
    if (epsilon >= edge) ++bin;
  return bin;
}

double perezModelBrightness(double epsilon, double delta) {
  // Radiance's conditioning (gendaylit coeff_lum_perez, gendaymtx CalcPerezParam): in the
  // intermediate bins the 1993 fit is poorly constrained at low brightness, and its polynomials
  // then give a sky that is negative over most of the dome; e.g. bin 2 at Z = 1 rad with
  // Delta = 0.05 has a = -1.87, b = -0.32, so the gradation 1 + a exp(b) is -0.36 at the zenith.
  // Raising Delta to 0.2 there keeps every bin-2..5 sky positive over 0 <= Z < 90 deg (checked on
  // a grid of Z and Delta). We keep it so that our skies are gendaylit's, and because the
  // alternative is clamping most of the dome to zero. The strict inequalities are Radiance's.
  double d = delta;
  if (epsilon > 1.065 && epsilon < 2.8 && d < 0.2) d = 0.2;
  // Outside gendaylit's [0.01, 0.6] the polynomials extrapolate beyond the data they were fitted
  // to: at Delta = 0.8, bin 1 with a high sun has a > 0 and b > 0, so the luminance grows as
  // exp(100 b) towards the horizon. gendaylit refuses such input; we evaluate the coefficients at
  // the nearest valid Delta instead (Delta > 0.6 is met in practice only with the sun within a
  // few degrees of the horizon). The efficacies keep the computed Delta (bounded below only, for
  // the logarithm).
  return std::clamp(d, kDeltaMin, kDeltaMax);
}

PerezCoefficients perezCoefficients(int bin, double zenith, double delta) {
  DAYFLUX_CHECK(bin >= 1 && bin <= 8);
  const auto& t = kLuminance[static_cast<std::size_t>(bin - 1)];
  auto linear = [&](int i) {
    const auto& p = t[static_cast<std::size_t>(i)];
    return p[0] + p[1] * zenith + delta * (p[2] + p[3] * zenith);
  };
  PerezCoefficients k;
  k.a = linear(0);
  k.b = linear(1);
  k.e = linear(4);
  if (bin == 1) {
    // Overcast skies: the circumsolar terms of the 1993 paper's eqs. 7 and 8 (c1 + c2 Z > 0, so
    // the power is of a positive number).
    const auto& c = t[2];
    const auto& d = t[3];
    k.c = std::exp(std::pow(delta * (c[0] + c[1] * zenith), c[2])) - c[3];
    k.d = -std::exp(delta * (d[0] + d[1] * zenith)) + d[2] + delta * d[3];
  } else {
    k.c = linear(2);
    k.d = linear(3);
  }
  return k;
}

double perezRelativeLuminance(const PerezCoefficients& k, double cos_zeta, double gamma) {
  const double cz = std::max(cos_zeta, kMinCosZeta);
  const double cg = std::cos(gamma);
  const double lv =
      (1 + k.a * std::exp(k.b / cz)) * (1 + k.c * std::exp(k.d * gamma) + k.e * cg * cg);
  // The fit can dip below zero (e.g. the gradation of bin 6 at Delta ~ 0.05 near the zenith).
  // A negative luminance is not light; gendaymtx sets such patches to 0 and so do we.
  return lv > 0 ? lv : 0.0;
}

PerezEfficacy perezEfficacy(int bin, double precipitable_water, double zenith, double delta) {
  DAYFLUX_CHECK(bin >= 1 && bin <= 8);
  const std::size_t i = static_cast<std::size_t>(bin - 1);
  const double w = precipitable_water;
  const double cz = std::cos(zenith);
  // ln(Delta) needs Delta > 0: a vanishing diffuse irradiance would otherwise give an infinite
  // efficacy. 0.01 is gendaymtx's floor; it only matters for dhi of a few W/m2.
  const double log_delta = std::log(std::max(delta, kDeltaMin));
  PerezEfficacy k;
  const auto& g = kGlobal[i];
  k.global = g[0] + g[1] * w + g[2] * cz + g[3] * log_delta;
  const auto& f = kDiffuse[i];
  k.diffuse = f[0] + f[1] * w + f[2] * cz + f[3] * log_delta;
  const auto& b = kDirect[i];
  // Eq. 8 turns negative for a very low sun in the overcast bins; efficacy cannot be.
  k.direct = std::max(0.0, b[0] + b[1] * w + b[2] * std::exp(5.73 * zenith - 5) + b[3] * delta);
  const auto& z = kZenith[i];
  k.zenith_luminance_per_dhi = z[0] + z[1] * cz + z[2] * std::exp(-3 * zenith) + z[3] * delta;
  return k;
}

PerezParameters perezFromIrradiance(double dni, double dhi, double zenith, int day_of_year,
                                    double dew_point) {
  DAYFLUX_CHECK(std::isfinite(dni) && dni >= 0);
  DAYFLUX_CHECK(std::isfinite(dhi) && dhi > 0);
  DAYFLUX_CHECK(zenith >= 0 && zenith < kPi / 2);
  PerezParameters p;
  p.dni = dni;
  p.dhi = dhi;
  p.zenith = zenith;
  p.day_of_year = day_of_year;
  p.dew_point = dew_point;

  p.air_mass = kastenAirMass(zenith);
  // Without a date, the mean Sun-Earth distance: E0 is within 3.4 % of 1 all year.
  p.eccentricity = day_of_year > 0 ? spencerEccentricity(day_of_year) : 1.0;
  p.delta = perezBrightness(dhi, p.air_mass, p.eccentricity);
  p.epsilon = perezClearness(dni, dhi, zenith);
  p.bin = perezBin(p.epsilon);
  p.delta_model = perezModelBrightness(p.epsilon, p.delta);
  p.coefficients = perezCoefficients(p.bin, zenith, p.delta_model);

  p.precipitable_water = precipitableWater(dew_point);
  const PerezEfficacy k = perezEfficacy(p.bin, p.precipitable_water, zenith, p.delta);
  p.k_global = k.global;
  p.k_diffuse = k.diffuse;
  p.k_direct = k.direct;
  p.global_illuminance = k.global * (dhi + dni * std::cos(zenith));
  p.diffuse_illuminance = k.diffuse * dhi;
  p.direct_illuminance = k.direct * dni;
  p.zenith_luminance_efficacy = k.zenith_luminance_per_dhi * dhi;

  // Normalise with the exact hemispherical integral, not gendaylit's sum over the 145 patch
  // centres times 2 pi / 145, which biases Lz by +0.5..1 % (docs/validation.md, Perez
  // skies).
  // The integral does not depend on the sun's azimuth.
  const PerezSky model(p.coefficients, kPi / 2 - zenith, 0.0);
  p.lv_zenith = model.relativeLuminance({0, 0, 1});
  p.integral = horizontalIntegral(model);
  p.zenith_luminance = p.integral > 0 ? p.lv_zenith * p.diffuse_illuminance / p.integral : 0.0;
  return p;
}

PerezSky::PerezSky(const PerezCoefficients& coefficients, double sun_altitude,
                   double sun_azimuth)
    : k_(coefficients) {
  DAYFLUX_CHECK(std::isfinite(sun_altitude) && std::isfinite(sun_azimuth));
  // The model is defined for a sun above the horizon only (its parameters come from the air
  // mass and the sun's zenith angle); makeDaylight refuses a Perez sky at night.
  DAYFLUX_CHECK(sun_altitude > 0);
  // 90 deg given in degrees may round a hair past pi / 2; the zenith is the zenith.
  const double alt = std::min(sun_altitude, kPi / 2);
  sun_ = alt == kPi / 2 ? Enu{0, 0, 1} : enuFromAltAz(alt, sun_azimuth);
}

double PerezSky::relativeLuminance(const Enu& d) const {
  const double gamma = std::acos(std::clamp(glm::dot(d, sun_), -1.0, 1.0));
  return perezRelativeLuminance(k_, d.z, gamma);
}

}  // namespace dayflux::sky
