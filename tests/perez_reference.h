#pragma once
// A reference for Perez skies seen through openings, written for the tests from the published
// model alone (Perez et al. 1990 and 1993, with Radiance's constants), sharing no code with
// src/sky: the 1990 sky parameters and luminous efficacy, the 1993 luminance distribution as a
// continuous function of direction, its normalisation to the diffuse horizontal illuminance,
// and a quadrature of any luminance over a convex cone of directions (the view from a point
// through a rectangle, clipped by the horizon and by the receiver's plane), accurate to ~1e-9
// even with the circumsolar peak inside the cone.
//
// Why the quadrature is done in polar coordinates about the sun: the 1993 indicatrix
// c exp(d gamma) has a conical cusp at the sun (gamma = 0), which a grid in any other coordinates
// resolves only to first order however fine it is near the sun; in (gamma, phi) about the sun the
// cusp is a smooth function of gamma alone, every edge of the cone is a great circle whose
// crossing with each meridian is found exactly, and composite Gauss-Legendre converges
// geometrically. Directions are in any right-handed frame; the caller converts to the sky's.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <glm/glm.hpp>

namespace dayflux::test::perez_ref {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDeg = kPi / 180;

// ---------------------------------------------------------------------------------------------
// The model (Perez et al. 1990 and 1993). Where Radiance conditions the published model (Delta
// raised to 0.2 for 1.065 < epsilon < 2.8, Delta held to [0.01, 0.6] for the coefficient table,
// negative luminance taken as 0), so does this reference: those are part of the sky dayflux
// claims to build, and the tests here choose skies whose shape does not hinge on them.

struct Input {
  double dni = 0, dhi = 0;  // W/m2
  double zenith = 0;        // sun zenith, radians
  int day = 0;              // day of year, 0: E0 = 1
  double dew_point = 11;    // deg C
};

struct Model {
  double air_mass = 0, e0 = 1, delta = 0, epsilon = 1;
  int bin = 1;
  double delta_table = 0;       // the Delta the coefficient table is evaluated at
  double a = 0, b = 0, c = 0, d = 0, e = 0;
  double water = 0;             // precipitable water, cm
  double k_diffuse = 0, k_direct = 0;  // lm/W
  double e_vdh = 0, e_vdn = 0;  // lux
};

namespace detail {

// Perez, Seals and Michalsky 1993, Table 1 (as in gendaylit), one row per bin: a1..a4, b1..b4,
// c1..c4, d1..d4, e1..e4.
inline constexpr double kTable[8][20] = {
    {1.3525, -0.2576, -0.2690, -1.4366, -0.7670, 0.0007, 1.2734, -0.1233, 2.8000, 0.6004,
     1.2375, 1.0000, 1.8734, 0.6297, 0.9738, 0.2809, 0.0356, -0.1246, -0.5718, 0.9938},
    {-1.2219, -0.7730, 1.4148, 1.1016, -0.2054, 0.0367, -3.9128, 0.9156, 6.9750, 0.1774,
     6.4477, -0.1239, -1.5798, -0.5081, -1.7812, 0.1080, 0.2624, 0.0672, -0.2190, -0.4285},
    {-1.1000, -0.2515, 0.8952, 0.0156, 0.2782, -0.1812, -4.5000, 1.1766, 24.7219, -13.0812,
     -37.7000, 34.8438, -5.0000, 1.5218, 3.9229, -2.6204, -0.0156, 0.1597, 0.4199, -0.5562},
    {-0.5484, -0.6654, -0.2672, 0.7117, 0.7234, -0.6219, -5.6812, 2.6297, 33.3389, -18.3000,
     -62.2500, 52.0781, -3.5000, 0.0016, 1.1477, 0.1062, 0.4659, -0.3296, -0.0876, -0.0329},
    {-0.6000, -0.3566, -2.5000, 2.3250, 0.2937, 0.0496, -5.6812, 1.8415, 21.0000, -4.7656,
     -21.5906, 7.2492, -3.5000, -0.1554, 1.4062, 0.3988, 0.0032, 0.0766, -0.0656, -0.1294},
    {-1.0156, -0.3670, 1.0078, 1.4051, 0.2875, -0.5328, -3.8500, 3.3750, 14.0000, -0.9999,
     -7.1406, 7.5469, -3.4000, -0.1078, -1.0750, 1.5702, -0.0672, 0.4016, 0.3017, -0.4844},
    {-1.0000, 0.0211, 0.5025, -0.5119, -0.3000, 0.1922, 0.7023, -1.6317, 19.0000, -5.0000,
     1.2438, -1.9094, -4.0000, 0.0250, 0.3844, 0.2656, 1.0468, -0.3788, -2.4517, 1.4656},
    {-1.0500, 0.0289, 0.4260, 0.3590, -0.3250, 0.1156, 0.7781, 0.0025, 31.0625, -14.5000,
     -46.1148, 55.3750, -7.2312, 0.4050, 13.3500, 0.6234, 1.5000, -0.6426, 1.8564, 0.5636},
};
// Perez 1990 Table 4 (diffuse efficacy): a, b, c, d per bin.
inline constexpr double kDiffuse[8][4] = {
    {97.24, -0.46, 12.00, -8.91},   {107.22, 1.15, 0.59, -3.95},  {104.97, 2.96, -5.53, -8.77},
    {102.39, 5.59, -13.95, -13.90}, {100.71, 5.94, -22.75, -23.74}, {106.42, 3.83, -36.15, -28.83},
    {141.88, 1.90, -53.24, -14.03}, {152.23, 0.35, -45.27, -7.98}};
inline constexpr double kDirect[8][4] = {
    {57.20, -4.55, -2.98, 117.12}, {98.99, -3.46, -1.21, 12.38},  {109.83, -4.90, -1.71, -8.81},
    {110.34, -5.84, -1.99, -4.56}, {106.36, -3.97, -1.75, -6.16}, {107.19, -1.25, -1.51, -26.73},
    {105.75, 0.77, -1.26, -34.44}, {101.18, 1.58, -1.10, -8.29}};

}  // namespace detail

inline Model model(const Input& in) {
  Model m;
  const double z = in.zenith, zd = z / kDeg;
  m.air_mass = 1 / (std::cos(z) + 0.15 * std::pow(93.885 - zd, -1.253));
  if (in.day > 0) {
    const double g = 2 * kPi * (in.day - 1) / 365;
    m.e0 = 1.00011 + 0.034221 * std::cos(g) + 0.00128 * std::sin(g) + 0.000719 * std::cos(2 * g) +
           0.000077 * std::sin(2 * g);
  }
  m.delta = in.dhi * m.air_mass / (1367 * m.e0);
  const double kz3 = 1.041 * z * z * z;
  m.epsilon = ((in.dhi + in.dni) / in.dhi + kz3) / (1 + kz3);
  const double lower[8] = {-1e300, 1.065, 1.23, 1.5, 1.95, 2.8, 4.5, 6.2};
  m.bin = 1;
  for (int i = 1; i < 8; ++i)
    if (m.epsilon >= lower[i]) m.bin = i + 1;
  double dt = m.delta;
  if (m.epsilon > 1.065 && m.epsilon < 2.8 && dt < 0.2) dt = 0.2;
  m.delta_table = std::clamp(dt, 0.01, 0.6);
  const double* t = detail::kTable[m.bin - 1];
  auto p = [&](int k) { return t[k] + t[k + 1] * z + m.delta_table * (t[k + 2] + t[k + 3] * z); };
  m.a = p(0);
  m.b = p(4);
  m.e = p(16);
  if (m.bin == 1) {
    m.c = std::exp(std::pow(m.delta_table * (t[8] + t[9] * z), t[10])) - t[11];
    m.d = -std::exp(m.delta_table * (t[12] + t[13] * z)) + t[14] + m.delta_table * t[15];
  } else {
    m.c = p(8);
    m.d = p(12);
  }
  m.water = std::exp(0.07 * in.dew_point - 0.075);
  const double* kd = detail::kDiffuse[m.bin - 1];
  const double* kb = detail::kDirect[m.bin - 1];
  m.k_diffuse = kd[0] + kd[1] * m.water + kd[2] * std::cos(z) + kd[3] * std::log(m.delta);
  m.k_direct =
      std::max(0.0, kb[0] + kb[1] * m.water + kb[2] * std::exp(5.73 * z - 5) + kb[3] * m.delta);
  m.e_vdh = m.k_diffuse * in.dhi;
  m.e_vdn = m.k_direct * in.dni;
  return m;
}

// The 1993 relative luminance at zenith angle zeta (given by its cosine, > 0) and angle gamma
// to the sun; a negative fit is no light.
inline double relativeLuminance(const Model& m, double cos_zeta, double gamma) {
  if (cos_zeta <= 0) return 0;
  const double cg = std::cos(gamma);
  const double lv =
      (1 + m.a * std::exp(m.b / cos_zeta)) * (1 + m.c * std::exp(m.d * gamma) + m.e * cg * cg);
  return std::max(lv, 0.0);
}

// ---------------------------------------------------------------------------------------------
// Quadrature over a convex cone of directions {d : dot(d, n_i) >= 0 for every i}.

namespace detail {

struct Gauss {
  static constexpr int kOrder = 10;
  std::array<double, kOrder> x{}, w{};
};

// Nodes and weights on [-1, 1] by Newton's method on the Legendre polynomial.
inline const Gauss& gauss() {
  static const Gauss g = [] {
    Gauss r;
    const int n = Gauss::kOrder;
    for (int i = 0; i < n; ++i) {
      double x = std::cos(kPi * (i + 0.75) / (n + 0.5)), dp = 1;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1, p1 = x;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = n * (x * p1 - p0) / (x * x - 1);
        const double step = p1 / dp;
        x -= step;
        if (std::abs(step) < 1e-16) break;
      }
      r.x[size_t(i)] = x;
      r.w[size_t(i)] = 2 / ((1 - x * x) * dp * dp);
    }
    return r;
  }();
  return g;
}

// Composite Gauss over [lo, hi] in panels no wider than `width`.
template <class F>
double panels(double lo, double hi, double width, F&& f) {
  if (!(hi > lo)) return 0;
  const Gauss& g = gauss();
  const int n = std::max(1, int(std::ceil((hi - lo) / width)));
  const double h = (hi - lo) / n;
  double sum = 0;
  for (int p = 0; p < n; ++p) {
    const double mid = lo + (p + 0.5) * h;
    for (int k = 0; k < Gauss::kOrder; ++k)
      sum += g.w[size_t(k)] * f(mid + 0.5 * h * g.x[size_t(k)]);
  }
  return 0.5 * h * sum;
}

}  // namespace detail

struct QuadratureOptions {
  int phi_panels = 96;         // around the pole, besides a break at every vertex of the cone
  double gamma_panel = 0.04;   // rad: the widest panel along a meridian
};

// Integral of f(d) d omega over the cone, in polar coordinates (gamma, phi) about the unit
// vector `pole` (put it where f has its cusp). Along the meridian of azimuth phi,
// d = pole cos gamma + t sin gamma, gamma in [0, pi], each half-space holds an interval of gamma
// found in closed form, and the integrand is smooth inside it; the interval's ends bend only
// where the meridian passes a vertex of the cone, so the phi panels break there.
template <class F>
double integrateCone(const glm::dvec3& pole_in, const std::vector<glm::dvec3>& normals, F&& f,
                     const QuadratureOptions& opt = {}) {
  const glm::dvec3 pole = glm::normalize(pole_in);
  const glm::dvec3 helper = std::abs(pole.x) < 0.6 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 t1 = glm::normalize(glm::cross(helper, pole));
  const glm::dvec3 t2 = glm::cross(pole, t1);
  std::vector<double> breaks = {0, 2 * kPi};
  for (int k = 1; k < opt.phi_panels; ++k) breaks.push_back(2 * kPi * k / opt.phi_panels);
  for (size_t i = 0; i < normals.size(); ++i) {
    for (size_t j = i + 1; j < normals.size(); ++j) {
      const glm::dvec3 c = glm::cross(normals[i], normals[j]);
      if (glm::length(c) < 1e-12) continue;
      for (const glm::dvec3& v : {glm::normalize(c), -glm::normalize(c)}) {
        bool inside = true;
        for (const glm::dvec3& n : normals)
          inside = inside && glm::dot(n, v) >= -1e-9 * glm::length(n);
        if (!inside) continue;
        double phi = std::atan2(glm::dot(v, t2), glm::dot(v, t1));
        if (phi < 0) phi += 2 * kPi;
        breaks.push_back(phi);
      }
    }
  }
  std::sort(breaks.begin(), breaks.end());
  // The interval of gamma in [0, pi] where dot(d, n) >= 0 for every n, on the meridian along t.
  auto interval = [&](const glm::dvec3& t, double& lo, double& hi) {
    lo = 0;
    hi = kPi;
    for (const glm::dvec3& n : normals) {
      const double a = glm::dot(n, pole), b = glm::dot(n, t);
      if (std::hypot(a, b) < 1e-15) continue;
      // a cos g + b sin g >= 0  <=>  |g - psi| <= pi/2 (mod 2 pi)
      const double psi = std::atan2(b, a);
      double l = psi - kPi / 2, h = psi + kPi / 2;
      if (h < 0) {
        l += 2 * kPi;
        h += 2 * kPi;
      }
      lo = std::max(lo, l);
      hi = std::min(hi, h);
    }
  };
  double total = 0;
  for (size_t i = 0; i + 1 < breaks.size(); ++i) {
    if (breaks[i + 1] - breaks[i] < 1e-13) continue;
    total += detail::panels(breaks[i], breaks[i + 1], 1e9, [&](double phi) {
      const glm::dvec3 t = std::cos(phi) * t1 + std::sin(phi) * t2;
      double lo, hi;
      interval(t, lo, hi);
      return detail::panels(lo, hi, opt.gamma_panel, [&](double g) {
        return f(pole * std::cos(g) + t * std::sin(g)) * std::sin(g);
      });
    });
  }
  return total;
}

// The half-spaces of the directions from `p` through the convex quadrilateral q[0..3] (in
// order), towards it.
inline std::vector<glm::dvec3> coneThrough(const glm::dvec3& p,
                                           const std::array<glm::dvec3, 4>& q) {
  const glm::dvec3 centre = 0.25 * (q[0] + q[1] + q[2] + q[3]) - p;
  std::vector<glm::dvec3> normals;
  for (int i = 0; i < 4; ++i) {
    glm::dvec3 n = glm::cross(q[size_t(i)] - p, q[size_t((i + 1) % 4)] - p);
    if (glm::dot(n, centre) < 0) n = -n;
    normals.push_back(glm::normalize(n));
  }
  return normals;
}

// Integral of lv cos(zeta) over the upper hemisphere (up = the zenith, sun a unit vector in
// the same frame): the sky's horizontal illuminance per unit of relative luminance.
inline double horizontalIntegral(const Model& m, const glm::dvec3& up, const glm::dvec3& sun,
                                 const QuadratureOptions& opt = {}) {
  return integrateCone(sun, {up}, [&](const glm::dvec3& d) {
    const double cz = glm::dot(d, up);
    return relativeLuminance(m, cz, std::acos(std::clamp(glm::dot(d, sun), -1.0, 1.0))) * cz;
  }, opt);
}

}  // namespace dayflux::test::perez_ref
