#pragma once
// Daylight coefficients of a view: the 180-degree fisheye that DGP is judged from (glare/glare.h)
// is linear in the outside's sources like a sensor's illuminance, so an hour's picture is a
// weighted sum. Each pixel is a few terms: a surface the view sees (a room element, a closed
// shade, an exterior patch through the glazing or the virtual ground, each with its luminance
// per unit of every outside column), or a direction where the sky itself is seen through the
// glazing, evaluated for the hour's sky at that very direction rather than as its patch's mean.
// The sun's disc is not drawn: per hour direction the share of the beam that reaches the eye
// (the glazing's transmittance, or 0 behind anything opaque or a closed shade) makes it a glare
// source of its true size.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "glare/glare.h"
#include "render/fisheye.h"
#include "sky/direction.h"
#include "sky/sky_model.h"

namespace dayflux {
class ItemScene;
class TransitionOptics;
class Orientation;
}  // namespace dayflux

namespace dayflux::annual {

struct ExteriorSolution;

// The outside columns the coefficients are carried in: K sky patches, the ground, B sun bins.
struct OutsideColumns {
  size_t patches = 0, sun_bins = 0;
  size_t ground() const { return patches; }
  size_t sun(size_t b) const { return patches + 1 + b; }
  size_t count() const { return patches + 1 + sun_bins; }
};

struct ViewCoefficients {
  ViewCamera view;
  int size = 0;  // fisheye pixels across
  OutsideColumns columns;
  // The surfaces seen: luminance (cd/m2) per unit of each outside column, columns x surfaces
  // (column-major, so an hour's sum runs along contiguous surfaces).
  size_t surfaces = 0;
  std::vector<float> surface_columns;
  // Where the sky itself is seen (east-north-up, above the horizon).
  std::vector<sky::Enu> sky_directions;
  // Per pixel (row-major, size x size), its terms first[p] .. first[p + 1]: a surface row when
  // `what` < surfaces, else sky direction what - surfaces; `weight` is the pixel's share of that
  // sample times the transmittance in front of it.
  struct Term {
    uint32_t what = 0;
    float weight = 0;
  };
  std::vector<uint32_t> first;
  std::vector<Term> terms;
  // Per sun direction of the coefficient request: the share of the beam the eye receives, and
  // the direction in the view's frame (x right, y up, z forward).
  std::vector<float> sun_through;
  std::vector<glm::vec3> sun_in_view;
};

// What the view coefficients are built from, inside computeCoefficients.
struct ViewSources {
  ItemScene& items;
  const TransitionOptics& optics;
  const Orientation& orientation;
  OutsideColumns columns;
  // Room elements' (and closed shades') exitance, elements x columns, lm/m2.
  const std::vector<float>& exitance;
  // The exterior's patches, or null without exterior geometry.
  const ExteriorSolution* exterior = nullptr;
  const std::vector<sky::Enu>& sun_directions;
  bool outdoor_view = true;  // the eye's own view of the sky when it stands outdoors
};

// `samples`: per pixel, samples x samples points (those inside the circle) are averaged.
ViewCoefficients computeViewCoefficients(const ViewSources& sources, const ViewCamera& view, int size,
                                         int samples = 3);

// One hour's outside: the patches' mean luminance (cd/m2), the ground's luminance, the sun's
// direct normal illuminance (lux) with its bin weights (sunBinWeights) and direction index, and
// the sky's luminance at any direction (scale x the model's relative luminance).
struct HourOutside {
  const std::vector<double>* patch_luminance = nullptr;
  double ground_luminance = 0;
  double direct_normal = 0;
  std::vector<std::pair<size_t, double>> sun_bins;
  int sun_index = -1;
  sky::Enu sun{0, 0, 1};
  const sky::SkyModel* sky = nullptr;
  double sky_scale = 0;
};

// Adds the view's picture for the hour (without the sun's disc) to `image` (size x size).
void addViewImage(const ViewCoefficients& v, const HourOutside& hour, std::vector<float>& image);

}  // namespace dayflux::annual
