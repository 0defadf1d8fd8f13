#pragma once
// Angular transmittance of a glazing (docs/method.md, section 7.1; docs/validation.md, Glazing):
// the exact single pane (Fresnel at both faces, incoherent multiple reflections, absorption along
// the oblique path, per polarisation), Radiance's `glass` model; or the same pane with Schlick's
// reflectance.
//
// Preconditions (checked, InternalError on violation; the material loader is expected to turn bad
// user values into InputError first): ior finite and >= 1; normal_transmittance in
// [0, maxNormalTransmittance(ior)], because even a perfectly clear pane loses the two surface
// reflections.
#include <glm/glm.hpp>

namespace dayflux {

enum class FresnelModel { Exact, Schlick };

struct Glazing {
  double normal_transmittance = 0.88;  // visible (photopic) transmittance at normal incidence
  double ior = 1.5;
  glm::dvec3 tint{1, 1, 1};  // RGB transmittance relative to the photopic value (see tintFrom)
  FresnelModel model = FresnelModel::Exact;
};

// Internal transmittance tau_n along the normal path that gives a pane of index `ior` the normal
// transmittance `normal_transmittance` (positive root of R0^2 T tau^2 + (1 - R0)^2 tau - T = 0).
// The result is clamped to <= 1 so that T = maxNormalTransmittance(ior), up to rounding, gives
// the non-absorbing pane rather than a slightly amplifying one.
double internalTransmittance(double normal_transmittance, double ior);

// Photopic transmittance at incidence angle theta (cos_theta in [0, 1]); equals
// normal_transmittance at cos_theta = 1 and falls to 0 at grazing incidence.
// cos_theta is clamped into [0, 1] (NaN counts as grazing). Schlick is monotone in theta for
// every ior; the exact model is for glass-like indices (checked up to ior 2), but physically
// rises slightly towards Brewster's angle before falling for ior above about 2.4.
// Each call re-derives the pane constants; loops over many directions of one glazing should
// use GlazingTransmittance.
double transmittance(const Glazing& g, double cos_theta);

// RGB transmittance: transmittance(g, cos_theta) * g.tint.
glm::dvec3 transmittanceRgb(const Glazing& g, double cos_theta);

// Hemispherical (cosine-weighted) transmittance: integral of T(theta) 2 sin cos dtheta.
double diffuseTransmittance(const Glazing& g);

// Tint from a glass base colour: the colour scaled to photopic value 1 (0.2126 R + 0.7152 G +
// 0.0722 B), so the photopic transmittance stays the material's transmissionFactor; channels
// are limited so no channel's normal transmittance exceeds 1.
// The limit scales all three channels by one factor, keeping the hue; a strongly saturated
// colour then ends with photopic tint below 1 (such a glass cannot reach the requested
// transmittance). Negative components count as 0; a colour with no photopic content (black)
// carries no hue information and gives the neutral tint (1, 1, 1).
glm::dvec3 tintFrom(const glm::dvec3& base_colour, double normal_transmittance);

// --- Building blocks, exposed for tests and for callers that need them -------------------------

// Normal-incidence reflectance of one interface, R0 = ((n - 1)/(n + 1))^2.
double normalReflectance(double ior);

// Normal transmittance of a non-absorbing pane, 2n/(n^2 + 1): the largest a pane of that index
// can have.
double maxNormalTransmittance(double ior);

// Single-interface Fresnel reflectances for light arriving from air at cos_theta.
struct FresnelReflectance {
  double s = 0;  // perpendicular (TE)
  double p = 0;  // parallel (TM)
  double unpolarised() const { return 0.5 * (s + p); }
};
FresnelReflectance fresnelReflectance(double cos_theta, double ior);

// Schlick's approximation R0 + (1 - R0)(1 - cos_theta)^5 of the unpolarised reflectance.
double schlickReflectance(double cos_theta, double ior);

// Pane constants derived once from a Glazing, for evaluating T(theta) per hemicube cell.
// Gives exactly the same values as transmittance(g, cos_theta).
class GlazingTransmittance {
 public:
  explicit GlazingTransmittance(const Glazing& g);
  double operator()(double cos_theta) const;
  glm::dvec3 rgb(double cos_theta) const { return (*this)(cos_theta) * tint_; }

 private:
  double ior_;
  double inv_ior_sq_;
  double r0_;
  double one_minus_r0_;
  double log_tau_n_;  // ln of the normal-path internal transmittance; -inf for an opaque pane
  glm::dvec3 tint_;
  FresnelModel model_;
};

}  // namespace dayflux
