#include "daylight/glazing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/error.h"

namespace dayflux {

namespace {

// A Tn computed as maxNormalTransmittance(n) elsewhere may differ from ours in the last bits.
constexpr double kMaxTransmittanceSlack = 1e-12;

void checkIor(double ior) { DAYFLUX_CHECK(std::isfinite(ior) && ior >= 1.0); }

// Transmittance of one pane for one polarisation (or for Schlick's unpolarised R), with the
// complements passed in separately: 1 - r and 1 - tau both go to 0 for a clear pane at grazing
// incidence, and forming them by subtraction there turns (1 - r)^2 / (1 - r^2 tau^2) into 0/0.
// The denominator is 0 only when the numerator is too (a clear pane at a cos_theta so small that
// 1 - r rounds to 0), where the limit of T is 0.
double paneTransmittance(double r, double one_minus_r, double tau, double one_minus_tau) {
  const double one_minus_r_tau = one_minus_r + r * one_minus_tau;
  if (!(one_minus_r_tau > 0.0)) return 0.0;
  return one_minus_r * one_minus_r * tau / (one_minus_r_tau * (1.0 + r * tau));
}

// cos theta_t from Snell's law, as sqrt((1 - 1/n^2) + c^2/n^2): unlike 1 - sin^2/n^2 this does
// not collapse to 0 for n = 1 and small c. The bound cos theta_t >= cos theta holds exactly in
// theory and is enforced so that underflow of c^2 cannot make the path length infinite.
double refractedCos(double c, double inv_ior_sq) {
  return std::max(std::sqrt((1.0 - inv_ior_sq) + c * c * inv_ior_sq), c);
}

}  // namespace

double normalReflectance(double ior) {
  checkIor(ior);
  const double q = (ior - 1.0) / (ior + 1.0);
  return q * q;
}

double maxNormalTransmittance(double ior) {
  checkIor(ior);
  return 2.0 * ior / (ior * ior + 1.0);
}

double internalTransmittance(double normal_transmittance, double ior) {
  const double t = normal_transmittance;
  const double t_max = maxNormalTransmittance(ior);
  DAYFLUX_CHECK(t >= 0.0 && t <= t_max * (1.0 + kMaxTransmittanceSlack));
  const double r0 = normalReflectance(ior);
  const double b = (1.0 - r0) * (1.0 - r0);
  const double a = r0 * r0 * t;
  // Root in the form 2c / (b + sqrt(b^2 + 4ac)): no cancellation, and it stays valid when a = 0
  // (ior 1 or an opaque pane), where the textbook form divides by zero.
  const double tau = 2.0 * t / (b + std::sqrt(b * b + 4.0 * a * t));
  return std::min(tau, 1.0);
}

FresnelReflectance fresnelReflectance(double cos_theta, double ior) {
  checkIor(ior);
  if (ior == 1.0) return {0.0, 0.0};  // no interface; avoids 0/0 at grazing incidence
  const double c = std::clamp(cos_theta, 0.0, 1.0);
  const double ct = refractedCos(c, 1.0 / (ior * ior));
  const double s = (c - ior * ct) / (c + ior * ct);
  const double p = (ct - ior * c) / (ct + ior * c);
  return {s * s, p * p};
}

double schlickReflectance(double cos_theta, double ior) {
  const double r0 = normalReflectance(ior);
  const double m = 1.0 - std::clamp(cos_theta, 0.0, 1.0);
  const double m2 = m * m;
  return r0 + (1.0 - r0) * m2 * m2 * m;
}

GlazingTransmittance::GlazingTransmittance(const Glazing& g)
    : ior_(g.ior),
      inv_ior_sq_(1.0 / (g.ior * g.ior)),
      r0_(normalReflectance(g.ior)),
      one_minus_r0_(1.0 - r0_),
      log_tau_n_(0.0),
      tint_(g.tint),
      model_(g.model) {
  const double tau_n = internalTransmittance(g.normal_transmittance, g.ior);
  log_tau_n_ = tau_n > 0.0 ? std::log(tau_n) : -std::numeric_limits<double>::infinity();
}

double GlazingTransmittance::operator()(double cos_theta) const {
  // Written as a negated test so NaN falls into the grazing case.
  if (!(cos_theta > 0.0)) return 0.0;
  const double c = std::min(cos_theta, 1.0);
  const double ct = refractedCos(c, inv_ior_sq_);

  // tau = tau_n^(1/cos theta_t) through one expm1 of the precomputed log rather than pow; expm1
  // also yields 1 - tau without cancellation. For an opaque pane, -inf / ct gives tau = 0; a
  // clear pane skips the division so that it cannot form 0/0.
  const double path_log = log_tau_n_ < 0.0 ? log_tau_n_ / ct : 0.0;
  const double one_minus_tau = -std::expm1(path_log);
  const double tau = 1.0 - one_minus_tau;

  if (model_ == FresnelModel::Schlick) {
    const double m = 1.0 - c;
    const double m2 = m * m;
    const double m5 = m2 * m2 * m;
    const double r = r0_ + one_minus_r0_ * m5;
    return paneTransmittance(r, one_minus_r0_ * (1.0 - m5), tau, one_minus_tau);
  }

  // 1 - ((x - y)/(x + y))^2 = 4xy/(x + y)^2, accurate as r -> 1 at grazing incidence; the
  // factors are divided before multiplying so tiny c cannot underflow to 0/0.
  const double n_ct = ior_ * ct;
  const double n_c = ior_ * c;
  const double ds = c + n_ct;
  const double dp = ct + n_c;
  const double qs = (c - n_ct) / ds;
  const double qp = (ct - n_c) / dp;
  const double rs = qs * qs;
  const double rp = qp * qp;
  const double one_minus_rs = 4.0 * (c / ds) * (n_ct / ds);
  const double one_minus_rp = 4.0 * (ct / dp) * (n_c / dp);
  return 0.5 * (paneTransmittance(rs, one_minus_rs, tau, one_minus_tau) +
                paneTransmittance(rp, one_minus_rp, tau, one_minus_tau));
}

double transmittance(const Glazing& g, double cos_theta) {
  return GlazingTransmittance(g)(cos_theta);
}

glm::dvec3 transmittanceRgb(const Glazing& g, double cos_theta) {
  return GlazingTransmittance(g).rgb(cos_theta);
}

double diffuseTransmittance(const Glazing& g) {
  // Composite Simpson in theta. The integrand T sin 2theta is smooth on [0, pi/2] and vanishes
  // at both ends; with this many intervals the quadrature error is far below 1e-9.
  constexpr int kIntervals = 2048;  // even
  const GlazingTransmittance t(g);
  const double h = 0.5 * std::numbers::pi / kIntervals;
  double sum = 0.0;
  for (int i = 1; i < kIntervals; ++i) {
    const double theta = i * h;
    const double weight = (i % 2 == 1) ? 4.0 : 2.0;
    sum += weight * t(std::cos(theta)) * std::sin(2.0 * theta);
  }
  return sum * h / 3.0;
}

glm::dvec3 tintFrom(const glm::dvec3& base_colour, double normal_transmittance) {
  const glm::dvec3 c = glm::max(base_colour, glm::dvec3(0.0));
  const double photopic = 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z;
  if (!(photopic > 0.0)) return glm::dvec3(1.0);
  glm::dvec3 tint = c / photopic;
  const double peak = normal_transmittance * std::max({tint.x, tint.y, tint.z});
  if (peak > 1.0) tint /= peak;
  return tint;
}

}  // namespace dayflux
