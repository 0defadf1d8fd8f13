#pragma once
// Sky luminance distributions (docs/method.md, section 4.2). A SkyModel gives relative
// luminance over the upper hemisphere; a Sky scales it to an absolute diffuse horizontal
// illuminance. Both are pure functions of direction: evaluated per hemicube cell and integrated
// over Tregenza patches, never sampled only at patch centres.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sky/direction.h"

namespace dayflux::sky {

class SkyModel {
 public:
  virtual ~SkyModel() = default;
  // Relative luminance towards d (unit, ENU, d.z >= 0), any positive scale; finite everywhere
  // including the horizon.
  virtual double relativeLuminance(const Enu& d) const = 0;
  // Short name, e.g. "cie:12", "cie-overcast", "perez".
  virtual std::string name() const = 0;
  // The sun as the distribution sees it (unit, ENU, z >= 0), for models whose luminance depends
  // on direction only through its zenith angle and its angle to the sun (CIE general, Kittler,
  // IESNA, Perez); nullopt for models that do not depend on the sun. horizontalIntegral()
  // refines its quadrature around this direction, where exp(d chi) has a cusp: a sun-dependent
  // model that does not override this is integrated far less accurately.
  virtual std::optional<Enu> sunDirection() const { return std::nullopt; }
};

// ISO 15469 / CIE S 011 general sky parameters (the ISO 15469:2004 table).
struct CieSkyParameters {
  double a, b;     // gradation
  double c, d, e;  // indicatrix
};
const CieSkyParameters& cieSkyParameters(int type);  // type 1..15
// Gradation phi(Z) = 1 + a exp(b / cos Z), with phi = 1 at and below the horizon (its limit).
double cieGradation(const CieSkyParameters& p, double cos_zenith);
// Indicatrix f(chi) = 1 + c (exp(d chi) - exp(d pi/2)) + e cos^2 chi, chi in radians.
double cieIndicatrix(const CieSkyParameters& p, double chi);

// One of the sky models by its --sky name, for a sun at (altitude, azimuth) in radians
// (altitude may be <= 0: azimuthally symmetric models ignore the sun). Perez needs its
// parameters from the irradiance (see daylight.h), so it is made there, not here.
// Throws InputError("option --sky", ...) for an unknown name.
std::unique_ptr<SkyModel> makeSkyModel(const std::string& name, double sun_altitude,
                                       double sun_azimuth);

// A sky model scaled to absolute luminance (cd/m2).
class Sky {
 public:
  // Scales `model` so that its unobstructed horizontal illuminance (integral of L cos z over
  // the hemisphere) equals diffuse_horizontal_lux.
  Sky(std::shared_ptr<const SkyModel> model, double diffuse_horizontal_lux);

  double luminance(const Enu& d) const;  // cd/m2; 0 for d.z < 0
  double diffuseHorizontal() const { return diffuse_horizontal_; }
  double zenithLuminance() const;
  const SkyModel& model() const { return *model_; }
  double scale() const { return scale_; }  // cd/m2 per relative unit

 private:
  std::shared_ptr<const SkyModel> model_;
  double diffuse_horizontal_;
  double scale_;
};

// Integral of relativeLuminance(d) * cos z over the upper hemisphere, by quadrature accurate to
// better than 1e-5 relative (the circumsolar peak of clear skies included).
double horizontalIntegral(const SkyModel& model);

}  // namespace dayflux::sky
