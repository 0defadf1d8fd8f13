// NREL Solar Position Algorithm, after Reda and Andreas (2004), NREL/TP-560-34302, its steps
// numbered in order below. The periodic terms are those of the report's appendix
// (an abridged VSOP87 for the Earth and the IAU 1980 nutation series).
#include "sky/solar_position.h"

#include <array>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <span>

namespace dayflux::sky {
namespace {

constexpr double kPiSpa = 3.14159265358979323846;
constexpr double kRad = kPiSpa / 180.0;

double toRad(double deg) { return deg * kRad; }
double toDeg(double rad) { return rad / kRad; }

// Into [0, 360). fmod keeps the sign of its argument, and a tiny negative remainder plus 360 can
// round to 360 itself, hence the second test.
double wrap360(double deg) {
  double r = std::fmod(deg, 360.0);
  if (r < 0) r += 360.0;
  if (r >= 360.0) r -= 360.0;
  return r;
}

// The report's INT(): truncation towards zero, not floor, which matters for years before 1 AD.
double truncInt(double v) { return std::trunc(v); }

// ---- Earth periodic terms: A cos(B + C * JME), A in 1e-8 rad (or AU), B rad, C rad/millennium.

struct Term {
  double a, b, c;
};

constexpr std::array<Term, 64> kL0{{
    {175347046.0, 0, 0},
    {3341656.0, 4.6692568, 6283.07585},
    {34894.0, 4.6261, 12566.1517},
    {3497.0, 2.7441, 5753.3849},
    {3418.0, 2.8289, 3.5231},
    {3136.0, 3.6277, 77713.7715},
    {2676.0, 4.4181, 7860.4194},
    {2343.0, 6.1352, 3930.2097},
    {1324.0, 0.7425, 11506.7698},
    {1273.0, 2.0371, 529.691},
    {1199.0, 1.1096, 1577.3435},
    {990, 5.233, 5884.927},
    {902, 2.045, 26.298},
    {857, 3.508, 398.149},
    {780, 1.179, 5223.694},
    {753, 2.533, 5507.553},
    {505, 4.583, 18849.228},
    {492, 4.205, 775.523},
    {357, 2.92, 0.067},
    {317, 5.849, 11790.629},
    {284, 1.899, 796.298},
    {271, 0.315, 10977.079},
    {243, 0.345, 5486.778},
    {206, 4.806, 2544.314},
    {205, 1.869, 5573.143},
    {202, 2.458, 6069.777},
    {156, 0.833, 213.299},
    {132, 3.411, 2942.463},
    {126, 1.083, 20.775},
    {115, 0.645, 0.98},
    {103, 0.636, 4694.003},
    {102, 0.976, 15720.839},
    {102, 4.267, 7.114},
    {99, 6.21, 2146.17},
    {98, 0.68, 155.42},
    {86, 5.98, 161000.69},
    {85, 1.3, 6275.96},
    {85, 3.67, 71430.7},
    {80, 1.81, 17260.15},
    {79, 3.04, 12036.46},
    {75, 1.76, 5088.63},
    {74, 3.5, 3154.69},
    {74, 4.68, 801.82},
    {70, 0.83, 9437.76},
    {62, 3.98, 8827.39},
    {61, 1.82, 7084.9},
    {57, 2.78, 6286.6},
    {56, 4.39, 14143.5},
    {56, 3.47, 6279.55},
    {52, 0.19, 12139.55},
    {52, 1.33, 1748.02},
    {51, 0.28, 5856.48},
    {49, 0.49, 1194.45},
    {41, 5.37, 8429.24},
    {41, 2.4, 19651.05},
    {39, 6.17, 10447.39},
    {37, 6.04, 10213.29},
    {37, 2.57, 1059.38},
    {36, 1.71, 2352.87},
    {36, 1.78, 6812.77},
    {33, 0.59, 17789.85},
    {30, 0.44, 83996.85},
    {30, 2.74, 1349.87},
    {25, 3.16, 4690.48},
}};

constexpr std::array<Term, 34> kL1{{
    {628331966747.0, 0, 0},
    {206059.0, 2.678235, 6283.07585},
    {4303.0, 2.6351, 12566.1517},
    {425.0, 1.59, 3.523},
    {119.0, 5.796, 26.298},
    {109.0, 2.966, 1577.344},
    {93, 2.59, 18849.23},
    {72, 1.14, 529.69},
    {68, 1.87, 398.15},
    {67, 4.41, 5507.55},
    {59, 2.89, 5223.69},
    {56, 2.17, 155.42},
    {45, 0.4, 796.3},
    {36, 0.47, 775.52},
    {29, 2.65, 7.11},
    {21, 5.34, 0.98},
    {19, 1.85, 5486.78},
    {19, 4.97, 213.3},
    {17, 2.99, 6275.96},
    {16, 0.03, 2544.31},
    {16, 1.43, 2146.17},
    {15, 1.21, 10977.08},
    {12, 2.83, 1748.02},
    {12, 3.26, 5088.63},
    {12, 5.27, 1194.45},
    {12, 2.08, 4694},
    {11, 0.77, 553.57},
    {10, 1.3, 6286.6},
    {10, 4.24, 1349.87},
    {9, 2.7, 242.73},
    {9, 5.64, 951.72},
    {8, 5.3, 2352.87},
    {6, 2.65, 9437.76},
    {6, 4.67, 4690.48},
}};

constexpr std::array<Term, 20> kL2{{
    {52919.0, 0, 0},
    {8720.0, 1.0721, 6283.0758},
    {309.0, 0.867, 12566.152},
    {27, 0.05, 3.52},
    {16, 5.19, 26.3},
    {16, 3.68, 155.42},
    {10, 0.76, 18849.23},
    {9, 2.06, 77713.77},
    {7, 0.83, 775.52},
    {5, 4.66, 1577.34},
    {4, 1.03, 7.11},
    {4, 3.44, 5573.14},
    {3, 5.14, 796.3},
    {3, 6.05, 5507.55},
    {3, 1.19, 242.73},
    {3, 6.12, 529.69},
    {3, 0.31, 398.15},
    {3, 2.28, 553.57},
    {2, 4.38, 5223.69},
    {2, 3.75, 0.98},
}};

constexpr std::array<Term, 7> kL3{{
    {289.0, 5.844, 6283.076},
    {35, 0, 0},
    {17, 5.49, 12566.15},
    {3, 5.2, 155.42},
    {1, 4.72, 3.52},
    {1, 5.3, 18849.23},
    {1, 5.97, 242.73},
}};

constexpr std::array<Term, 3> kL4{{
    {114.0, 3.142, 0},
    {8, 4.13, 6283.08},
    {1, 3.84, 12566.15},
}};

constexpr std::array<Term, 1> kL5{{
    {1, 3.14, 0},
}};

constexpr std::array<Term, 5> kB0{{
    {280.0, 3.199, 84334.662},
    {102.0, 5.422, 5507.553},
    {80, 3.88, 5223.69},
    {44, 3.7, 2352.87},
    {32, 4, 1577.34},
}};

constexpr std::array<Term, 2> kB1{{
    {9, 3.9, 5507.55},
    {6, 1.73, 5223.69},
}};

constexpr std::array<Term, 40> kR0{{
    {100013989.0, 0, 0},
    {1670700.0, 3.0984635, 6283.07585},
    {13956.0, 3.05525, 12566.1517},
    {3084.0, 5.1985, 77713.7715},
    {1628.0, 1.1739, 5753.3849},
    {1576.0, 2.8469, 7860.4194},
    {925.0, 5.453, 11506.77},
    {542.0, 4.564, 3930.21},
    {472.0, 3.661, 5884.927},
    {346.0, 0.964, 5507.553},
    {329.0, 5.9, 5223.694},
    {307.0, 0.299, 5573.143},
    {243.0, 4.273, 11790.629},
    {212.0, 5.847, 1577.344},
    {186.0, 5.022, 10977.079},
    {175.0, 3.012, 18849.228},
    {110.0, 5.055, 5486.778},
    {98, 0.89, 6069.78},
    {86, 5.69, 15720.84},
    {86, 1.27, 161000.69},
    {65, 0.27, 17260.15},
    {63, 0.92, 529.69},
    {57, 2.01, 83996.85},
    {56, 5.24, 71430.7},
    {49, 3.25, 2544.31},
    {47, 2.58, 775.52},
    {45, 5.54, 9437.76},
    {43, 6.01, 6275.96},
    {39, 5.36, 4694},
    {38, 2.39, 8827.39},
    {37, 0.83, 19651.05},
    {37, 4.9, 12139.55},
    {36, 1.67, 12036.46},
    {35, 1.84, 2942.46},
    {33, 0.24, 7084.9},
    {32, 0.18, 5088.63},
    {32, 1.78, 398.15},
    {28, 1.21, 6286.6},
    {28, 1.9, 6279.55},
    {26, 4.59, 10447.39},
}};

constexpr std::array<Term, 10> kR1{{
    {103019.0, 1.10749, 6283.07585},
    {1721.0, 1.0644, 12566.1517},
    {702.0, 3.142, 0},
    {32, 1.02, 18849.23},
    {31, 2.84, 5507.55},
    {25, 1.32, 5223.69},
    {18, 1.42, 1577.34},
    {10, 5.91, 10977.08},
    {9, 1.42, 6275.96},
    {9, 0.27, 5486.78},
}};

constexpr std::array<Term, 6> kR2{{
    {4359.0, 5.7846, 6283.0758},
    {124.0, 5.579, 12566.152},
    {12, 3.14, 0},
    {9, 3.63, 77713.77},
    {6, 1.87, 5573.14},
    {3, 5.47, 18849.23},
}};

constexpr std::array<Term, 2> kR3{{
    {145.0, 4.273, 6283.076},
    {7, 3.92, 12566.15},
}};

constexpr std::array<Term, 1> kR4{{
    {4, 2.56, 6283.08},
}};

// ---- Nutation: multipliers of X0..X4, then (a + b JCE) sin(arg) and (c + d JCE) cos(arg), in
// units of 0.0001 arc second.

struct NutationRow {
  std::array<int, 5> y;
  double a, b, c, d;
};

constexpr std::array<NutationRow, 63> kNutation{{
    {{0, 0, 0, 0, 1}, -171996, -174.2, 92025, 8.9},
    {{-2, 0, 0, 2, 2}, -13187, -1.6, 5736, -3.1},
    {{0, 0, 0, 2, 2}, -2274, -0.2, 977, -0.5},
    {{0, 0, 0, 0, 2}, 2062, 0.2, -895, 0.5},
    {{0, 1, 0, 0, 0}, 1426, -3.4, 54, -0.1},
    {{0, 0, 1, 0, 0}, 712, 0.1, -7, 0},
    {{-2, 1, 0, 2, 2}, -517, 1.2, 224, -0.6},
    {{0, 0, 0, 2, 1}, -386, -0.4, 200, 0},
    {{0, 0, 1, 2, 2}, -301, 0, 129, -0.1},
    {{-2, -1, 0, 2, 2}, 217, -0.5, -95, 0.3},
    {{-2, 0, 1, 0, 0}, -158, 0, 0, 0},
    {{-2, 0, 0, 2, 1}, 129, 0.1, -70, 0},
    {{0, 0, -1, 2, 2}, 123, 0, -53, 0},
    {{2, 0, 0, 0, 0}, 63, 0, 0, 0},
    {{0, 0, 1, 0, 1}, 63, 0.1, -33, 0},
    {{2, 0, -1, 2, 2}, -59, 0, 26, 0},
    {{0, 0, -1, 0, 1}, -58, -0.1, 32, 0},
    {{0, 0, 1, 2, 1}, -51, 0, 27, 0},
    {{-2, 0, 2, 0, 0}, 48, 0, 0, 0},
    {{0, 0, -2, 2, 1}, 46, 0, -24, 0},
    {{2, 0, 0, 2, 2}, -38, 0, 16, 0},
    {{0, 0, 2, 2, 2}, -31, 0, 13, 0},
    {{0, 0, 2, 0, 0}, 29, 0, 0, 0},
    {{-2, 0, 1, 2, 2}, 29, 0, -12, 0},
    {{0, 0, 0, 2, 0}, 26, 0, 0, 0},
    {{-2, 0, 0, 2, 0}, -22, 0, 0, 0},
    {{0, 0, -1, 2, 1}, 21, 0, -10, 0},
    {{0, 2, 0, 0, 0}, 17, -0.1, 0, 0},
    {{2, 0, -1, 0, 1}, 16, 0, -8, 0},
    {{-2, 2, 0, 2, 2}, -16, 0.1, 7, 0},
    {{0, 1, 0, 0, 1}, -15, 0, 9, 0},
    {{-2, 0, 1, 0, 1}, -13, 0, 7, 0},
    {{0, -1, 0, 0, 1}, -12, 0, 6, 0},
    {{0, 0, 2, -2, 0}, 11, 0, 0, 0},
    {{2, 0, -1, 2, 1}, -10, 0, 5, 0},
    {{2, 0, 1, 2, 2}, -8, 0, 3, 0},
    {{0, 1, 0, 2, 2}, 7, 0, -3, 0},
    {{-2, 1, 1, 0, 0}, -7, 0, 0, 0},
    {{0, -1, 0, 2, 2}, -7, 0, 3, 0},
    {{2, 0, 0, 2, 1}, -7, 0, 3, 0},
    {{2, 0, 1, 0, 0}, 6, 0, 0, 0},
    {{-2, 0, 2, 2, 2}, 6, 0, -3, 0},
    {{-2, 0, 1, 2, 1}, 6, 0, -3, 0},
    {{2, 0, -2, 0, 1}, -6, 0, 3, 0},
    {{2, 0, 0, 0, 1}, -6, 0, 3, 0},
    {{0, -1, 1, 0, 0}, 5, 0, 0, 0},
    {{-2, -1, 0, 2, 1}, -5, 0, 3, 0},
    {{-2, 0, 0, 0, 1}, -5, 0, 3, 0},
    {{0, 0, 2, 2, 1}, -5, 0, 3, 0},
    {{-2, 0, 2, 0, 1}, 4, 0, 0, 0},
    {{-2, 1, 0, 2, 1}, 4, 0, 0, 0},
    {{0, 0, 1, -2, 0}, 4, 0, 0, 0},
    {{-1, 0, 1, 0, 0}, -4, 0, 0, 0},
    {{-2, 1, 0, 0, 0}, -4, 0, 0, 0},
    {{1, 0, 0, 0, 0}, -4, 0, 0, 0},
    {{0, 0, 1, 2, 0}, 3, 0, 0, 0},
    {{0, 0, -2, 2, 2}, -3, 0, 0, 0},
    {{-1, -1, 1, 0, 0}, -3, 0, 0, 0},
    {{0, 1, 1, 0, 0}, -3, 0, 0, 0},
    {{0, -1, 1, 2, 2}, -3, 0, 0, 0},
    {{2, -1, -1, 2, 2}, -3, 0, 0, 0},
    {{0, 0, 3, 2, 2}, -3, 0, 0, 0},
    {{2, -1, 0, 2, 2}, -3, 0, 0, 0},
}};

double termSum(std::span<const Term> terms, double jme) {
  double s = 0;
  for (const Term& t : terms) s += t.a * std::cos(t.b + t.c * jme);
  return s;
}

// Sum of series_i(JME) * JME^i, scaled from the tables' 1e-8 units.
double earthValue(std::initializer_list<std::span<const Term>> series, double jme) {
  double s = 0, p = 1;
  for (std::span<const Term> terms : series) {
    s += termSum(terms, jme) * p;
    p *= jme;
  }
  return s / 1e8;
}

double cubic(double c0, double c1, double c2, double c3, double x) {
  return ((c3 * x + c2) * x + c1) * x + c0;
}

// Julian day of a UT instant given as local standard time; the Gregorian correction only from
// 1582-10-15 on, so that Julian-calendar dates before it keep their meaning.
double julianDay(const SpaInput& in) {
  int y = in.year, m = in.month;
  const double dayFrac =
      in.day + (in.hour - in.timezone + (in.minute + in.second / 60.0) / 60.0) / 24.0;
  if (m < 3) {
    m += 12;
    --y;
  }
  double jd = truncInt(365.25 * (y + 4716.0)) + truncInt(30.6001 * (m + 1)) + dayFrac - 1524.5;
  if (jd > 2299160.0) {
    const double a = truncInt(y / 100.0);
    jd += 2 - a + truncInt(a / 4);
  }
  return jd;
}

// Minutes wrapped into +-20: the equation of time never exceeds about 17 min, so a value past 20
// is the same angle seen across the 0/360 seam of M - alpha.
double wrapMinutes(double minutes) {
  if (minutes < -20.0) return minutes + 1440.0;
  if (minutes > 20.0) return minutes - 1440.0;
  return minutes;
}

}  // namespace

SpaResult computeSpa(const SpaInput& in) {
  SpaResult r;

  // 1. Time scales.
  r.jd = julianDay(in);
  r.jde = r.jd + in.delta_t / 86400.0;
  r.jc = (r.jd - 2451545.0) / 36525.0;
  r.jce = (r.jde - 2451545.0) / 36525.0;
  r.jme = r.jce / 10.0;
  const double jme = r.jme, jce = r.jce, jc = r.jc;

  // 2. Heliocentric position of the Earth.
  r.l = wrap360(toDeg(earthValue({kL0, kL1, kL2, kL3, kL4, kL5}, jme)));
  r.b = toDeg(earthValue({kB0, kB1}, jme));
  r.r = earthValue({kR0, kR1, kR2, kR3, kR4}, jme);

  // 3. Geocentric: the Sun seen from the Earth is opposite the Earth seen from the Sun.
  r.theta = wrap360(r.l + 180.0);
  r.beta = -r.b;

  // 4. Nutation.
  r.x0 = cubic(297.85036, 445267.111480, -0.0019142, 1.0 / 189474.0, jce);
  r.x1 = cubic(357.52772, 35999.050340, -0.0001603, -1.0 / 300000.0, jce);
  r.x2 = cubic(134.96298, 477198.867398, 0.0086972, 1.0 / 56250.0, jce);
  r.x3 = cubic(93.27191, 483202.017538, -0.0036825, 1.0 / 327270.0, jce);
  r.x4 = cubic(125.04452, -1934.136261, 0.0020708, 1.0 / 450000.0, jce);
  const std::array<double, 5> x{r.x0, r.x1, r.x2, r.x3, r.x4};
  double sumPsi = 0, sumEps = 0;
  for (const NutationRow& row : kNutation) {
    double arg = 0;
    for (std::size_t j = 0; j < x.size(); ++j) arg += row.y[j] * x[j];
    arg = toRad(arg);
    sumPsi += (row.a + row.b * jce) * std::sin(arg);
    sumEps += (row.c + row.d * jce) * std::cos(arg);
  }
  r.del_psi = sumPsi / 36000000.0;
  r.del_epsilon = sumEps / 36000000.0;

  // 5. Obliquity of the ecliptic (Laskar's polynomial in U = JME / 10, arc seconds).
  {
    const double u = jme / 10.0;
    constexpr std::array<double, 11> c{84381.448, -4680.93, -1.55, 1999.25, -51.38, -249.67,
                                       -39.05,    7.12,     27.87, 5.79,    2.45};
    double e0 = 0;
    for (auto it = c.rbegin(); it != c.rend(); ++it) e0 = e0 * u + *it;
    r.epsilon0 = e0;
  }
  r.epsilon = r.epsilon0 / 3600.0 + r.del_epsilon;
  const double eps = toRad(r.epsilon);

  // 6. Aberration and apparent longitude.
  r.del_tau = -20.4898 / (3600.0 * r.r);
  r.lambda = r.theta + r.del_psi + r.del_tau;

  // 7. Apparent sidereal time at Greenwich (mean time plus the equation of the equinoxes).
  r.nu0 = wrap360(280.46061837 + 360.98564736629 * (r.jd - 2451545.0) + 0.000387933 * jc * jc -
                  jc * jc * jc / 38710000.0);
  r.nu = r.nu0 + r.del_psi * std::cos(eps);

  // 8. Geocentric equatorial coordinates.
  const double lam = toRad(r.lambda), bet = toRad(r.beta);
  r.alpha = wrap360(toDeg(std::atan2(std::sin(lam) * std::cos(eps) - std::tan(bet) * std::sin(eps),
                                     std::cos(lam))));
  r.delta = toDeg(std::asin(std::sin(bet) * std::cos(eps) +
                            std::cos(bet) * std::sin(eps) * std::sin(lam)));

  // 9. Local hour angle, westward from south.
  r.h = wrap360(r.nu + in.longitude - r.alpha);

  // 10. Parallax: the observer sits up to one Earth radius off the geocentre, which moves the
  // Sun by up to 8.8 arc seconds.
  r.xi = 8.794 / (3600.0 * r.r);
  const double phi = toRad(in.latitude);
  const double u = std::atan(0.99664719 * std::tan(phi));
  const double xt = std::cos(u) + in.elevation / 6378140.0 * std::cos(phi);
  const double yt = 0.99664719 * std::sin(u) + in.elevation / 6378140.0 * std::sin(phi);
  const double sinXi = std::sin(toRad(r.xi));
  const double hRad = toRad(r.h), dRad = toRad(r.delta);
  const double denom = std::cos(dRad) - xt * sinXi * std::cos(hRad);
  const double dAlpha = std::atan2(-xt * sinXi * std::sin(hRad), denom);
  r.del_alpha = toDeg(dAlpha);
  r.alpha_prime = r.alpha + r.del_alpha;
  r.delta_prime = toDeg(std::atan2((std::sin(dRad) - yt * sinXi) * std::cos(dAlpha), denom));
  r.h_prime = r.h - r.del_alpha;

  // 11. Topocentric elevation without refraction.
  const double dp = toRad(r.delta_prime), hp = toRad(r.h_prime);
  r.e0 = toDeg(
      std::asin(std::sin(phi) * std::sin(dp) + std::cos(phi) * std::cos(dp) * std::cos(hp)));

  // 12. Refraction (Saemundsson's formula for a true altitude, scaled for pressure and
  // temperature). Below the sunrise limit the formula diverges and the Sun is not seen anyway,
  // so it is left out there.
  r.del_e = 0;
  if (r.e0 >= -(0.26667 + in.atmos_refract)) {
    r.del_e = (in.pressure / 1010.0) * (283.0 / (273.0 + in.temperature)) * 1.02 /
              (60.0 * std::tan(toRad(r.e0 + 10.3 / (r.e0 + 5.11))));
  }
  r.e = r.e0 + r.del_e;
  r.zenith = 90.0 - r.e;
  r.zenith0 = 90.0 - r.e0;

  // 13. Azimuths.
  r.azimuth_astro = wrap360(toDeg(
      std::atan2(std::sin(hp), std::cos(hp) * std::sin(phi) - std::tan(dp) * std::cos(phi))));
  r.azimuth = wrap360(r.azimuth_astro + 180.0);

  // 14. Incidence on the tilted surface.
  {
    const double z = toRad(r.zenith), w = toRad(in.slope);
    double c = std::cos(z) * std::cos(w) +
               std::sin(w) * std::sin(z) * std::cos(toRad(r.azimuth_astro - in.azm_rotation));
    // Rounding may push the cosine a hair past +-1 for a Sun exactly on the normal.
    c = c > 1.0 ? 1.0 : (c < -1.0 ? -1.0 : c);
    r.incidence = toDeg(std::acos(c));
  }

  // 15. Equation of time.
  {
    const double m = wrap360(280.4664567 + 360007.6982779 * jme + 0.03032028 * jme * jme +
                             std::pow(jme, 3) / 49931.0 - std::pow(jme, 4) / 15300.0 -
                             std::pow(jme, 5) / 2000000.0);
    r.eot = wrapMinutes(4.0 * (m - 0.0057183 - r.alpha + r.del_psi * std::cos(eps)));
  }

  return r;
}

double estimateDeltaT(int year, int month) {
  // Espenak and Meeus (NASA eclipse web site, "Polynomial expressions for Delta T"), evaluated
  // at mid-month. Each branch is chosen by the integer year, as pvlib does.
  const double y = year + (month - 0.5) / 12.0;
  auto longTerm = [](double yy) {
    const double u = (yy - 1820.0) / 100.0;
    return -20.0 + 32.0 * u * u;
  };
  if (year < -500) return longTerm(y);
  if (year < 500) {
    const double u = y / 100.0;
    return 10583.6 - 1014.41 * u + 33.78311 * std::pow(u, 2) - 5.952053 * std::pow(u, 3) -
           0.1798452 * std::pow(u, 4) + 0.022174192 * std::pow(u, 5) +
           0.0090316521 * std::pow(u, 6);
  }
  if (year < 1600) {
    const double u = (y - 1000.0) / 100.0;
    return 1574.2 - 556.01 * u + 71.23472 * std::pow(u, 2) + 0.319781 * std::pow(u, 3) -
           0.8503463 * std::pow(u, 4) - 0.005050998 * std::pow(u, 5) +
           0.0083572073 * std::pow(u, 6);
  }
  if (year < 1700) {
    const double t = y - 1600.0;
    return 120.0 - 0.9808 * t - 0.01532 * t * t + std::pow(t, 3) / 7129.0;
  }
  if (year < 1800) {
    const double t = y - 1700.0;
    return 8.83 + 0.1603 * t - 0.0059285 * t * t + 0.00013336 * std::pow(t, 3) -
           std::pow(t, 4) / 1174000.0;
  }
  if (year < 1860) {
    const double t = y - 1800.0;
    return 13.72 - 0.332447 * t + 0.0068612 * t * t + 0.0041116 * std::pow(t, 3) -
           0.00037436 * std::pow(t, 4) + 0.0000121272 * std::pow(t, 5) -
           0.0000001699 * std::pow(t, 6) + 0.000000000875 * std::pow(t, 7);
  }
  if (year < 1900) {
    const double t = y - 1860.0;
    return 7.62 + 0.5737 * t - 0.251754 * t * t + 0.01680668 * std::pow(t, 3) -
           0.0004473624 * std::pow(t, 4) + std::pow(t, 5) / 233174.0;
  }
  if (year < 1920) {
    const double t = y - 1900.0;
    return -2.79 + 1.494119 * t - 0.0598939 * t * t + 0.0061966 * std::pow(t, 3) -
           0.000197 * std::pow(t, 4);
  }
  if (year < 1941) {
    const double t = y - 1920.0;
    return 21.20 + 0.84493 * t - 0.076100 * t * t + 0.0020936 * std::pow(t, 3);
  }
  if (year < 1961) {
    const double t = y - 1950.0;
    return 29.07 + 0.407 * t - t * t / 233.0 + std::pow(t, 3) / 2547.0;
  }
  if (year < 1986) {
    const double t = y - 1975.0;
    return 45.45 + 1.067 * t - t * t / 260.0 - std::pow(t, 3) / 718.0;
  }
  if (year < 2005) {
    const double t = y - 2000.0;
    return 63.86 + 0.3345 * t - 0.060374 * t * t + 0.0017275 * std::pow(t, 3) +
           0.000651814 * std::pow(t, 4) + 0.00002373599 * std::pow(t, 5);
  }
  if (year < 2050) {
    const double t = y - 2000.0;
    return 62.92 + 0.32217 * t + 0.005589 * t * t;
  }
  // The 2050..2150 term blends the 2005..2050 fit into the long-term parabola, reaching it
  // exactly at 2150, so the year 2150 itself belongs to the parabola (some older pvlib releases
  // left it out of every branch and returned 0).
  if (year < 2150) return longTerm(y) - 0.5628 * (2150.0 - y);
  return longTerm(y);
}

int dayOfYear(int year, int month, int day) {
  static constexpr std::array<int, 12> kBefore{0,   31,  59,  90,  120, 151,
                                               181, 212, 243, 273, 304, 334};
  // A month outside 1..12 is clamped rather than read past the table.
  month = month < 1 ? 1 : (month > 12 ? 12 : month);
  const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
  int n = kBefore[static_cast<std::size_t>(month - 1)] + day;
  if (leap && month > 2) ++n;
  return n;
}

}  // namespace dayflux::sky
