#include "sky/sky_model.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <string_view>
#include <system_error>

#include "core/error.h"

namespace dayflux::sky {

namespace {

// ISO 15469:2004 / CIE S 011 table, rows in type order. Not the variant tables some
// codes carry (different types 6-15, e = 0.35 for type 7, an extra "type 16").
constexpr std::array<CieSkyParameters, 15> kCieTable = {{
    {4.0, -0.70, 0, -1.0, 0.00},    // 1  I/1
    {4.0, -0.70, 2, -1.5, 0.15},    // 2  I/2
    {1.1, -0.80, 0, -1.0, 0.00},    // 3  II/1
    {1.1, -0.80, 2, -1.5, 0.15},    // 4  II/2
    {0.0, -1.00, 0, -1.0, 0.00},    // 5  III/1
    {0.0, -1.00, 2, -1.5, 0.15},    // 6  III/2
    {0.0, -1.00, 5, -2.5, 0.30},    // 7  III/3
    {0.0, -1.00, 10, -3.0, 0.45},   // 8  III/4
    {-1.0, -0.55, 2, -1.5, 0.15},   // 9  IV/2
    {-1.0, -0.55, 5, -2.5, 0.30},   // 10 IV/3
    {-1.0, -0.55, 10, -3.0, 0.45},  // 11 IV/4
    {-1.0, -0.32, 10, -3.0, 0.45},  // 12 V/4
    {-1.0, -0.32, 16, -3.0, 0.30},  // 13 V/5
    {-1.0, -0.15, 16, -3.0, 0.30},  // 14 VI/5
    {-1.0, -0.15, 24, -2.8, 0.15},  // 15 VI/6
}};

// b < 0 throughout the tables, so exp(b / cos Z) -> 0 at the horizon: the guard gives the limit
// (ISO's phi(90 deg) = 1) instead of evaluating b / 0.
inline double gradation(double a, double b, double cos_zenith) {
  return cos_zenith > 0 ? 1 + a * std::exp(b / cos_zenith) : 1.0;
}

class UniformSky final : public SkyModel {
 public:
  double relativeLuminance(const Enu&) const override { return 1.0; }
  std::string name() const override { return "uniform"; }
};

// Moon & Spencer (1942), normalised to 1 at the zenith.
class MoonSpencerSky final : public SkyModel {
 public:
  explicit MoonSpencerSky(std::string name) : name_(std::move(name)) {}
  double relativeLuminance(const Enu& d) const override {
    return (1 + 2 * std::max(d.z, 0.0)) * (1.0 / 3.0);
  }
  std::string name() const override { return name_; }

 private:
  std::string name_;
};

// The family shared by the CIE general sky, Kittler's clear sky and the IESNA partly cloudy
// sky: L = (f0 + c exp(d chi) + e cos^2 chi) (1 + a exp(b / cos Z)), normalised to 1 at the
// zenith. For the CIE sky f0 = 1 - c exp(d pi/2); Kittler and RP-21 give f0 directly.
class GradationIndicatrixSky final : public SkyModel {
 public:
  GradationIndicatrixSky(std::string name, double a, double b, double f0, double c, double d,
                         double e, double sun_altitude, double sun_azimuth)
      : name_(std::move(name)), a_(a), b_(b), f0_(f0), c_(c), d_(d), e_(e) {
    DAYFLUX_CHECK(std::isfinite(sun_altitude) && std::isfinite(sun_azimuth));
    // A sun below the horizon (twilight, or a sky asked for at night) has no distribution of
    // its own in these models: use the sun on the horizon at the same azimuth, the limit of the
    // distribution as the sun sets. Above 90 deg is not a sun position.
    const double alt = std::clamp(sun_altitude, 0.0, kPi / 2);
    sun_ = enuFromAltAz(alt, sun_azimuth);
    if (alt == kPi / 2) sun_ = {0, 0, 1};
    sun_dependent_ = c_ != 0 || e_ != 0;
    const double zs = kPi / 2 - alt;
    const double cos_zs = sun_.z;
    const double f_zs = f0_ + c_ * std::exp(d_ * zs) + e_ * cos_zs * cos_zs;
    inv_norm_ = 1 / (f_zs * gradation(a_, b_, 1.0));
  }

  double relativeLuminance(const Enu& dir) const override {
    const double g = a_ != 0 ? gradation(a_, b_, dir.z) : 1.0;
    if (!sun_dependent_) return g * inv_norm_;
    const double cos_chi = std::clamp(glm::dot(dir, sun_), -1.0, 1.0);
    double f = f0_ + e_ * cos_chi * cos_chi;
    if (c_ != 0) f += c_ * std::exp(d_ * std::acos(cos_chi));
    return f * g * inv_norm_;
  }
  std::string name() const override { return name_; }
  std::optional<Enu> sunDirection() const override {
    if (!sun_dependent_) return std::nullopt;
    return sun_;
  }

 private:
  std::string name_;
  double a_, b_, f0_, c_, d_, e_;
  Enu sun_{0, 0, 1};
  bool sun_dependent_ = true;
  double inv_norm_ = 1;
};

std::unique_ptr<SkyModel> makeCie(int type, double sun_altitude, double sun_azimuth) {
  const CieSkyParameters& p = cieSkyParameters(type);
  return std::make_unique<GradationIndicatrixSky>("cie:" + std::to_string(type), p.a, p.b,
                                                  1 - p.c * std::exp(p.d * kPi / 2), p.c, p.d, p.e,
                                                  sun_altitude, sun_azimuth);
}

// Kittler (1967) / CIE (1973) clear sky, also the RP-21 clear sky. Its 0.91 is as published
// (skybright.cal too); general type 12 has 1 - 10 exp(-3 pi/2) = 0.91017 there, 4 digits alike.
std::unique_ptr<SkyModel> makeKittler(std::string name, double sun_altitude, double sun_azimuth) {
  return std::make_unique<GradationIndicatrixSky>(std::move(name), -1.0, -0.32, 0.91, 10.0, -3.0,
                                                  0.45, sun_altitude, sun_azimuth);
}

// "cie:N" with N written canonically (1..15, no sign, no leading zero), else 0.
int cieType(const std::string& name) {
  constexpr std::string_view prefix = "cie:";
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return 0;
  const char* first = name.data() + prefix.size();
  const char* last = name.data() + name.size();
  if (*first == '0') return 0;
  int n = 0;
  const auto [ptr, ec] = std::from_chars(first, last, n);
  if (ec != std::errc() || ptr != last || n < 1 || n > 15) return 0;
  return n;
}

// ---- quadrature ----

constexpr int kGaussOrder = 8;

struct GaussRule {
  std::array<double, kGaussOrder> x{}, w{};  // on [-1, 1]
};

const GaussRule& gaussRule() {
  static const GaussRule rule = [] {
    GaussRule r;
    const int n = kGaussOrder;
    for (int i = 0; i < n; ++i) {
      double x = std::cos(kPi * (i + 0.75) / (n + 0.5));
      double dp = 1;
      for (int iter = 0; iter < 100; ++iter) {
        double p0 = 1, p1 = x;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = n * (x * p1 - p0) / (x * x - 1);
        const double dx = p1 / dp;
        x -= dx;
        if (std::abs(dx) < 1e-16) break;
      }
      r.x[i] = x;
      r.w[i] = 2 / ((1 - x * x) * dp * dp);
    }
    return r;
  }();
  return rule;
}

// Breakpoints on [lo, hi] graded geometrically towards each of `singular` (points inside or at
// the ends), so that near one every panel is a fixed multiple of its distance from it:
// composite Gauss then converges geometrically next to a cusp or an essential singularity, and
// the panel touching it is too small to matter.
std::vector<double> gradedBreaks(double lo, double hi, std::initializer_list<double> singular) {
  constexpr double kRatio = 0.15;
  constexpr double kSmallest = 1e-3;  // rad: grading stops below this
  std::vector<double> b = {lo, hi};
  for (const double s : singular) {
    b.push_back(s);
    for (double h = 0.5; h > kSmallest; h *= kRatio) {
      b.push_back(s - h);
      b.push_back(s + h);
    }
  }
  // Fill: panels away from the singular points no longer than a quarter of the range.
  const int fill = 4;
  for (int i = 1; i < fill; ++i) b.push_back(lo + (hi - lo) * i / fill);
  std::vector<double> out;
  for (const double x : b)
    if (x >= lo && x <= hi) out.push_back(x);
  std::sort(out.begin(), out.end());
  std::vector<double> merged;
  for (const double x : out)
    if (merged.empty() || x - merged.back() > 1e-13) merged.push_back(x);
  if (merged.back() != hi) merged.back() = hi;
  return merged;
}

struct Rule1D {
  std::vector<double> x, w;
};

Rule1D compositeGauss(const std::vector<double>& breaks) {
  const GaussRule& g = gaussRule();
  Rule1D r;
  for (size_t i = 0; i + 1 < breaks.size(); ++i) {
    const double mid = 0.5 * (breaks[i] + breaks[i + 1]);
    const double half = 0.5 * (breaks[i + 1] - breaks[i]);
    for (int k = 0; k < kGaussOrder; ++k) {
      r.x.push_back(mid + half * g.x[k]);
      r.w.push_back(half * g.w[k]);
    }
  }
  return r;
}

}  // namespace

const CieSkyParameters& cieSkyParameters(int type) {
  DAYFLUX_CHECK(type >= 1 && type <= 15);
  return kCieTable[type - 1];
}

double cieGradation(const CieSkyParameters& p, double cos_zenith) {
  return gradation(p.a, p.b, cos_zenith);
}

double cieIndicatrix(const CieSkyParameters& p, double chi) {
  const double cos_chi = std::cos(chi);
  return 1 + p.c * (std::exp(p.d * chi) - std::exp(p.d * kPi / 2)) + p.e * cos_chi * cos_chi;
}

std::unique_ptr<SkyModel> makeSkyModel(const std::string& name, double sun_altitude,
                                       double sun_azimuth) {
  if (name == "uniform") return std::make_unique<UniformSky>();
  if (name == "cie-overcast" || name == "iesna-overcast")
    return std::make_unique<MoonSpencerSky>(name);
  if (name == "cie-clear" || name == "iesna-clear")
    return makeKittler(name, sun_altitude, sun_azimuth);
  if (name == "iesna-partly-cloudy") {
    // RP-21: (0.526 + 5 exp(-1.5 gamma)) (1 - exp(-0.8 / cos Z)), no cos^2 term.
    return std::make_unique<GradationIndicatrixSky>(name, -1.0, -0.8, 0.526, 5.0, -1.5, 0.0,
                                                    sun_altitude, sun_azimuth);
  }
  if (const int type = cieType(name)) return makeCie(type, sun_altitude, sun_azimuth);
  if (name == "perez")
    throw InputError("option --sky", "", "perez is built from --dni/--dhi, not by name");
  throw InputError("option --sky", "",
                   "unknown sky '" + name +
                       "' (expected uniform, cie-overcast, cie-clear, cie:1 .. cie:15, "
                       "iesna-clear, iesna-partly-cloudy, iesna-overcast, perez or none)");
}

// The integrand is smooth except at the sun, where exp(d chi) has a conical cusp, at the
// antisolar point (on the horizon for a setting sun), and at the horizon, where
// exp(b / cos Z) has an essential singularity (flat, but not analytic). Altitude and azimuth
// measured from the sun's vertical put all of them on panel edges; composite Gauss-Legendre
// graded towards each of them converges geometrically. Models that name a sun depend on
// direction only through Z and chi, so the half-dome on one side of the sun's vertical is
// integrated and doubled. A model's own kinks elsewhere (a clamp, say) are not located: they
// cost accuracy in proportion to their strength. At most about 12 000 evaluations.
double horizontalIntegral(const SkyModel& model) {
  const std::optional<Enu> sun = model.sunDirection();
  double sun_az = 0, factor = 1;
  std::vector<double> alt_breaks, az_breaks;
  if (sun) {
    sun_az = sun->z >= 1 ? 0.0 : azimuthOf(*sun);
    factor = 2;
    alt_breaks = gradedBreaks(0, kPi / 2, {0.0, altitudeOf(*sun)});
    az_breaks = gradedBreaks(0, kPi, {0.0, kPi});
  } else {
    alt_breaks = gradedBreaks(0, kPi / 2, {0.0});
    az_breaks = gradedBreaks(0, 2 * kPi, {});
  }
  const Rule1D alt = compositeGauss(alt_breaks);
  const Rule1D az = compositeGauss(az_breaks);
  std::vector<double> sin_az(az.x.size()), cos_az(az.x.size());
  for (size_t j = 0; j < az.x.size(); ++j) {
    sin_az[j] = std::sin(sun_az + az.x[j]);
    cos_az[j] = std::cos(sun_az + az.x[j]);
  }
  double total = 0;
  for (size_t i = 0; i < alt.x.size(); ++i) {
    const double s = std::sin(alt.x[i]), c = std::cos(alt.x[i]);
    double ring = 0;
    for (size_t j = 0; j < az.x.size(); ++j)
      ring += az.w[j] * model.relativeLuminance({c * sin_az[j], c * cos_az[j], s});
    // d omega = cos(alt) d alt d az, weighted by cos Z = sin(alt).
    total += alt.w[i] * s * c * ring;
  }
  return factor * total;
}

Sky::Sky(std::shared_ptr<const SkyModel> model, double diffuse_horizontal_lux)
    : model_(std::move(model)), diffuse_horizontal_(diffuse_horizontal_lux), scale_(0) {
  DAYFLUX_CHECK(model_ != nullptr);
  DAYFLUX_CHECK(std::isfinite(diffuse_horizontal_lux) && diffuse_horizontal_lux >= 0);
  const double integral = horizontalIntegral(*model_);
  DAYFLUX_CHECK(std::isfinite(integral) && integral > 0);
  scale_ = diffuse_horizontal_lux / integral;
}

double Sky::luminance(const Enu& d) const {
  return d.z < 0 ? 0.0 : scale_ * model_->relativeLuminance(d);
}

double Sky::zenithLuminance() const { return scale_ * model_->relativeLuminance({0, 0, 1}); }

}  // namespace dayflux::sky
