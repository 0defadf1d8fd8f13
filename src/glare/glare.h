#pragma once
// Daylight Glare Probability (Wienold and Christoffersen 2006) from a 180-degree angular fisheye
// luminance image, as Radiance's evalglare (3.0x) computes it with its default options:
// glare-source pixels above 2000 cd/m2, grouped when they lie within half of the 0.2 rad search
// angle of each other, peaks above 50 000 cd/m2 (the sun) split off as their own sources, Guth's
// position index above the line of sight and Iwata and Osterhaus' below it, DGP capped at 1 and
// the low-light correction off unless asked for. Formulas, constants and reference values:
// docs/standards.md, Glare.
//
// Where we part from evalglare on purpose (on its synthetic reference cases, tests/test_glare.cpp,
// P moves by up to 0.6 % and DGP by under 0.15 %; Ev and the sources' L and ω by under 1e-5):
//  - pixel solid angles are integrals of the projection's Jacobian over the pixel's part inside
//    the circle, so a pixel straddling the rim counts with its inside part (evalglare drops it);
//  - a source's position index is taken at its luminance-weighted mean direction; evalglare
//    truncates the mean pixel coordinates to a pixel and takes that pixel's centre, up to one
//    pixel off;
//  - grouping is exact single linkage (every pixel within the link angle of a source pixel joins
//    it); evalglare's scans leave two nearby sources of exactly equal solid angle apart;
//  - below about 45 pixels, where evalglare's search radius is under one pixel, it stops merging
//    and splitting peaks; here the rules stay the same at every size.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

namespace dayflux::glare {

// A square 180-degree angular (equidistant) fisheye of luminances in cd/m2, row-major, row 0 at
// the top, column 0 at the viewer's left. A pixel's normalised radius r is the distance of its
// centre from the image centre over size/2; its off-axis angle is r * 90 degrees.
struct FisheyeImage {
  int size = 0;
  std::vector<float> luminance;  // size * size values, finite and >= 0
};

// ---- Pixel geometry (view frame: x right, y up, z forward) ----

// The direction through the pixel's centre. A pixel whose centre lies outside the circle
// (r > 1) only counts with its sliver inside, so it gets the rim direction at the same azimuth.
glm::dvec3 fisheyeDirection(int size, int row, int col);
// The direction at image coordinates (u, v) scaled to the unit disc (u right, v up, the centre
// 0, 0); beyond the circle, the rim direction at the same azimuth.
glm::dvec3 fisheyeDirectionAt(double u, double v);

// The solid angle of the pixel's part inside the circle, in sr: Gauss-Legendre quadrature of the
// projection's Jacobian dω/dA = (π/2) sin(θ)/r (image coordinates scaled to the unit disc) over
// the pixel clipped to the disc, split where the circle crosses the pixel's edges so each piece
// is smooth. The values over all pixels sum to 2π within 1e-9 (tests).
double fisheyePixelSolidAngle(int size, int row, int col);

// Ev = Σ L cosθ ω over the image, in lx, with cosθ ω integrated over each pixel by the same
// quadrature as ω rather than taken at its centre (which is off by 7e-7 for a uniform image at
// 1000 pixels): a uniform L gives π L.
double verticalIlluminance(const FisheyeImage& image);

// ---- Position index ----

// Guth's position index (IES Lighting Handbook form) for a source sigma degrees off the line of
// sight, tau degrees around it from straight up (0 up, 90 sideways, 180 down); capped at 16.
double guthPositionIndex(double sigma_deg, double tau_deg);
// Below the line of sight: Iwata and Osterhaus (CIE 2010) in evalglare's coordinates (since
// 3.02), beta = atan(tan(sigma) sqrt(1 + 0.3225 cos^2(tau))); capped at 16 as evalglare does.
double iwataPositionIndex(double sigma_deg, double tau_deg);
// Guth at or above the line of sight (y >= 0), Iwata below, as evalglare chooses.
double positionIndex(const glm::dvec3& direction_in_view_frame);

// ---- Glare sources ----

enum class DgpConstants {
  Evalglare,  // c2 = 0.092, c3 = 0.159: evalglare's defaults
  Paper,      // c2 = 0.0918, c3 = 0.16: Wienold and Christoffersen 2006
};

// A task area, evalglare's -t: the pixels within opening_angle / 2 of the direction.
struct TaskArea {
  glm::dvec3 direction{0, 0, 1};  // view frame
  double opening_angle = 0.2;     // rad, the full cone angle
};

struct GlareOptions {
  // cd/m2. A value <= 100 is a multiple of the task luminance, or of the image's mean luminance
  // without a task area. evalglare uses 5 x task luminance when given a task and no -b: pass 5.
  double threshold = 2000;
  // rad, evalglare's -r. evalglare compares it with twice the angular distance, so a pixel joins
  // a source when it lies within merge_angle / 2 (0.1 rad) of one of its pixels.
  double merge_angle = 0.2;
  // cd/m2: pixels at or above it split off into their own sources (the sun), grouped the same
  // way, when some pixel exceeds it; the rest of their source stays a source.
  double peak_threshold = 50000;
  bool peak_extraction = true;
  bool low_light = false;  // evalglare's -C l+; off by default since evalglare 2.14
  DgpConstants constants = DgpConstants::Evalglare;
  std::optional<TaskArea> task;
};

struct GlareSource {
  double luminance = 0;           // cd/m2, solid-angle weighted mean
  double solid_angle = 0;         // sr
  double position_index = 1;      // at `direction`
  glm::dvec3 direction{0, 0, 1};  // luminance x solid-angle weighted mean, view frame
  std::size_t pixels = 0;
};

// The glare sources, non-peak sources first (in the order their first pixel comes row by row),
// then the split-off peaks. `source_of_pixel`, when given, receives for every pixel the index of
// its source or -1.
std::vector<GlareSource> findGlareSources(const FisheyeImage& image,
                                          const GlareOptions& options = {},
                                          std::vector<int>* source_of_pixel = nullptr);
// For a picture of the sources: per pixel -1 or the index into findGlareSources' result.
std::vector<int> sourceMask(const FisheyeImage& image, const GlareOptions& options = {});

// ---- DGP ----

// DGP = c1 Ev + c2 log10(1 + Σ Ls² ωs / (Ev^1.87 P²)) + c3, capped at 1 as evalglare does; not
// floored: it falls to c3 + c1 Ev without sources, where evalglare only warns (GlareResult).
double dgp(double ev, std::span<const GlareSource> sources,
           DgpConstants constants = DgpConstants::Evalglare);
// exp(0.024 Ev - 4) / (1 + exp(0.024 Ev - 4)) below 1000 lx, else 1: evalglare's low-light
// correction (since 1.03), a factor on DGP.
double lowLightFactor(double ev);
// DGPs = 6.22e-5 Ev + 0.184: a simplification from Ev alone that cannot see the sun's disc, so
// it understates glare from direct sun; for screening only.
double simplifiedDgp(double ev);

enum class GlareClass { Imperceptible, Perceptible, Disturbing, Intolerable };
// < 0.35 imperceptible <= ... < 0.40 perceptible <= ... < 0.45 disturbing <= intolerable.
GlareClass classify(double dgp);
std::string_view glareClassName(GlareClass cls);

struct GlareResult {
  double ev = 0;                 // lx
  double dgp = 0;                // with the low-light correction when options.low_light
  double dgp_no_correction = 0;  // without it
  GlareClass cls = GlareClass::Imperceptible;  // of `dgp`
  std::vector<GlareSource> sources;
  // evalglare's warnings for scenes outside DGP's validated range (Ev below 380 or 100 lx, DGP
  // at or below 0.2), which it prints but does not act on.
  std::vector<std::string> notices;
};

// `source_of_pixel`: where given, per pixel -1 or the index into the result's sources (as
// sourceMask, from the same detection). `disc_sources`: sources known apart from the image and
// not drawn in it (the sun's disc at its true size, where the annual run's fisheye is too coarse
// to draw it: a disc smeared over a pixel would lose most of its L^2 omega), each adding
// L omega cos(theta) to Ev and appended to the sources, as evalglare's peak extraction would
// split it off; a threshold relative to the mean luminance does not see them.
GlareResult evaluateGlare(const FisheyeImage& image, const GlareOptions& options = {},
                          std::vector<int>* source_of_pixel = nullptr,
                          std::span<const GlareSource> disc_sources = {});

}  // namespace dayflux::glare
