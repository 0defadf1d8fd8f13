#include "glare/glare.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <numeric>
#include <sstream>

#include "core/error.h"
#include "core/math.h"

namespace dayflux::glare {

namespace {

constexpr double kPi = kPiValue;
constexpr double kDegree = kPi / 180;
constexpr double kMaxPositionIndex = 16;
constexpr double kLowLightLimit = 1000;  // lx

std::string show(double value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

// ---- input checks ----

void requirePixel(int size, int row, int col) {
  if (size < 1 || row < 0 || row >= size || col < 0 || col >= size) {
    throw InputError("fisheye pixel", "",
                     "row " + std::to_string(row) + ", column " + std::to_string(col) +
                         " is not in a " + std::to_string(size) + "-pixel image");
  }
}

void requireValidImage(const FisheyeImage& image) {
  if (image.size < 2) {
    throw InputError("fisheye image", "",
                     "size must be at least 2, got " + std::to_string(image.size));
  }
  const std::size_t n = static_cast<std::size_t>(image.size) * image.size;
  if (image.luminance.size() != n) {
    throw InputError("fisheye image", "",
                     std::to_string(image.luminance.size()) + " luminances for " +
                         std::to_string(image.size) + " x " + std::to_string(image.size) +
                         " pixels");
  }
  for (std::size_t i = 0; i < n; ++i) {
    const float l = image.luminance[i];
    if (std::isfinite(l) && l >= 0) continue;
    const std::string where =
        "row " + std::to_string(i / image.size) + ", column " + std::to_string(i % image.size);
    throw InputError("fisheye image", where, "luminance must be finite and >= 0, got " + show(l));
  }
}

void requirePositive(double value, const char* name) {
  if (std::isfinite(value) && value > 0) return;
  throw InputError("glare options", name, "must be finite and > 0, got " + show(value));
}

void requireValidOptions(const GlareOptions& options) {
  requirePositive(options.threshold, "threshold");
  requirePositive(options.merge_angle, "merge_angle");
  requirePositive(options.peak_threshold, "peak_threshold");
  if (options.merge_angle > kPi) {
    throw InputError("glare options", "merge_angle",
                     "must be at most pi, got " + show(options.merge_angle));
  }
  if (options.task) {
    requirePositive(options.task->opening_angle, "task opening_angle");
    if (!unitDirection(options.task->direction)) {
      throw InputError("glare options", "task direction", "must be finite and non-zero");
    }
  }
}

void requireIlluminance(double ev) {
  if (std::isfinite(ev) && ev >= 0) return;
  throw InputError("DGP", "", "vertical illuminance must be finite and >= 0, got " + show(ev));
}

// ---- projection ----

// The image plane scaled to the unit disc: u right, v up, pixel edges at multiples of 2/size.
double pixelEdgeU(int size, int col) { return col * (2.0 / size) - 1; }
double pixelEdgeV(int size, int row) { return 1 - row * (2.0 / size); }

glm::dvec3 directionAt(double u, double v) {
  double r = std::hypot(u, v);
  if (r > 1) {
    u /= r;
    v /= r;
    r = 1;
  }
  if (r == 0) return {0, 0, 1};
  const double theta = r * (kPi / 2);
  const double s = std::sin(theta) / r;
  return {u * s, v * s, std::cos(theta)};
}

// dω/dA of the equidistant projection (θ = (π/2) r, dω = sinθ dθ dφ, dA = r dr dφ), paired
// with cosθ dω/dA: a pixel's solid angle and its projected solid angle in one quadrature.
glm::dvec2 measures(double u, double v) {
  const double r = std::hypot(u, v);
  const double theta = r * (kPi / 2);
  const double jacobian = r < 1e-12 ? kPi * kPi / 4 : (kPi / 2) * std::sin(theta) / r;
  return {jacobian, jacobian * std::cos(theta)};
}

struct GaussRule {
  std::span<const double> nodes, weights;  // on [-1, 1]
};
constexpr std::array<double, 3> kNodes3{-0.7745966692414834, 0, 0.7745966692414834};
constexpr std::array<double, 3> kWeights3{5.0 / 9, 8.0 / 9, 5.0 / 9};
constexpr std::array<double, 8> kNodes8{
    -0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
    0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
constexpr std::array<double, 8> kWeights8{
    0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
    0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
// The integrand is analytic and a pixel small: inside the circle 3 x 3 points agree with 8 x 8
// to 2e-15 from 200 pixels up (1e-9 at 7). On the rim the clipped pieces are only piecewise
// smooth and get 8 x 8.
const GaussRule kInside{kNodes3, kWeights3};
const GaussRule kRim{kNodes8, kWeights8};

template <class F>
glm::dvec2 integrate(double a, double b, const GaussRule& rule, F&& f) {
  const double half = (b - a) / 2, mid = (a + b) / 2;
  glm::dvec2 sum(0);
  for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
    sum += rule.weights[k] * f(mid + half * rule.nodes[k]);
  }
  return sum * half;
}

// Where the circle v = ±sqrt(1 - u²) crosses the lines v = v0 and v = v1, the clipped v-range
// changes formula; integrating piece by piece keeps each piece smooth.
std::vector<double> rimBreaks(double a, double b, double v0, double v1) {
  std::vector<double> breaks{a, b};
  for (double v : {v0, v1}) {
    if (std::abs(v) >= 1) continue;
    const double c = std::sqrt(1 - v * v);
    for (double u : {-c, c}) {
      if (u > a && u < b) breaks.push_back(u);
    }
  }
  std::sort(breaks.begin(), breaks.end());
  return breaks;
}

glm::dvec2 clippedMeasures(double u0, double u1, double v0, double v1) {
  const double a = std::max(u0, -1.0), b = std::min(u1, 1.0);
  if (a >= b) return glm::dvec2(0);
  const auto column = [&](double u) {
    const double s = std::sqrt(std::max(0.0, 1 - u * u));
    const double lo = std::max(v0, -s), hi = std::min(v1, s);
    if (hi <= lo) return glm::dvec2(0);
    return integrate(lo, hi, kRim, [&](double v) { return measures(u, v); });
  };
  const std::vector<double> breaks = rimBreaks(a, b, v0, v1);
  glm::dvec2 sum(0);
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    sum += integrate(breaks[k], breaks[k + 1], kRim, column);
  }
  return sum;
}

// The solid angle and projected solid angle of the rectangle [u0, u1] x [v0, v1] clipped to the
// unit disc.
glm::dvec2 rectangleMeasures(double u0, double u1, double v0, double v1) {
  const double near_u = std::max({0.0, u0, -u1}), near_v = std::max({0.0, v0, -v1});
  if (near_u * near_u + near_v * near_v >= 1) return glm::dvec2(0);
  const double far_u = std::max(-u0, u1), far_v = std::max(-v0, v1);
  if (far_u * far_u + far_v * far_v > 1) return clippedMeasures(u0, u1, v0, v1);
  return integrate(u0, u1, kInside, [&](double u) {
    return integrate(v0, v1, kInside, [&](double v) { return measures(u, v); });
  });
}

glm::dvec2 pixelMeasures(int size, int row, int col) {
  return rectangleMeasures(pixelEdgeU(size, col), pixelEdgeU(size, col + 1),
                           pixelEdgeV(size, row + 1), pixelEdgeV(size, row));
}

// Every pixel's solid angle ω and projected solid angle ∫ cosθ dω. The table of the last size is
// kept per thread: an annual run evaluates thousands of images of one size, and at 1000 pixels
// the table takes some 60 ms, ten times an evaluation.
struct PixelTable {
  int size = 0;
  std::vector<double> omega, omega_cos;
};

std::shared_ptr<const PixelTable> makePixelTable(int size) {
  auto table = std::make_shared<PixelTable>();
  table->size = size;
  const std::size_t n = static_cast<std::size_t>(size) * size;
  table->omega.resize(n);
  table->omega_cos.resize(n);
  const int half = (size + 1) / 2;  // the projection is symmetric about both image axes
  for (int row = 0; row < half; ++row) {
    for (int col = 0; col < half; ++col) {
      const glm::dvec2 m = pixelMeasures(size, row, col);
      for (int r : {row, size - 1 - row}) {
        for (int c : {col, size - 1 - col}) {
          table->omega[static_cast<std::size_t>(r) * size + c] = m.x;
          table->omega_cos[static_cast<std::size_t>(r) * size + c] = m.y;
        }
      }
    }
  }
  return table;
}

std::shared_ptr<const PixelTable> pixelTable(int size) {
  thread_local std::shared_ptr<const PixelTable> last;
  if (!last || last->size != size) last = makePixelTable(size);
  return last;
}

double illuminance(const FisheyeImage& image, const PixelTable& table) {
  double ev = 0;
  for (std::size_t i = 0; i < table.omega_cos.size(); ++i) {
    ev += image.luminance[i] * table.omega_cos[i];
  }
  return ev;
}

// ---- glare-source pixels ----

struct BrightPixel {
  int row = 0, col = 0;
  double luminance = 0, omega = 0;
  glm::dvec3 direction{0, 0, 1};
};

double meanLuminance(const FisheyeImage& image, const PixelTable& table,
                     const std::optional<TaskArea>& task) {
  const glm::dvec3 axis = task ? *unitDirection(task->direction) : glm::dvec3(0, 0, 1);
  const double cos_half = task ? std::cos(std::min(task->opening_angle / 2, kPi)) : -2.0;
  double lw = 0, w = 0;
  for (int row = 0; row < image.size; ++row) {
    for (int col = 0; col < image.size; ++col) {
      const std::size_t i = static_cast<std::size_t>(row) * image.size + col;
      if (table.omega[i] <= 0) continue;
      if (task && glm::dot(fisheyeDirection(image.size, row, col), axis) < cos_half) continue;
      lw += image.luminance[i] * table.omega[i];
      w += table.omega[i];
    }
  }
  if (w <= 0) throw InputError("glare options", "task", "the task area holds no pixel");
  return lw / w;
}

double sourceLuminance(const FisheyeImage& image, const PixelTable& table,
                       const GlareOptions& options) {
  if (options.threshold > 100) return options.threshold;
  return options.threshold * meanLuminance(image, table, options.task);
}

std::vector<BrightPixel> brightPixels(const FisheyeImage& image, const PixelTable& table,
                                      double above) {
  std::vector<BrightPixel> out;
  for (int row = 0; row < image.size; ++row) {
    for (int col = 0; col < image.size; ++col) {
      const std::size_t i = static_cast<std::size_t>(row) * image.size + col;
      if (table.omega[i] <= 0 || !(image.luminance[i] > above)) continue;
      out.push_back(
          {row, col, image.luminance[i], table.omega[i], fisheyeDirection(image.size, row, col)});
    }
  }
  return out;
}

class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n) {
    std::iota(parent_.begin(), parent_.end(), 0);
  }
  int find(int i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }
  // Dense labels 0, 1, ... in the order each set's first member comes.
  std::vector<int> labels() {
    std::vector<int> label(parent_.size()), of_root(parent_.size(), -1);
    int next = 0;
    for (std::size_t i = 0; i < parent_.size(); ++i) {
      int& l = of_root[find(static_cast<int>(i))];
      if (l < 0) l = next++;
      label[i] = l;
    }
    return label;
  }

 private:
  std::vector<int> parent_;
};

// Single-linkage grouping: two pixels link when their directions lie within link_angle, and a
// group is everything joined by a chain of links. The projection stretches image distance by at
// most π/size rad per pixel, so the image is cut into square cells small enough that all pixels
// of one cell link: a cell is one group at once. Image distance never exceeds angular distance
// (in units of size/2), so partners lie within link_angle * size / 2 pixels, a few cells away;
// two such cells are compared pixel by pixel only while they are in different groups, and only
// until one link turns up, and not at all when their centres are too far apart for any pair to
// link. Dense speckle then costs little more than a solid patch.
class CellLinker {
 public:
  CellLinker(int size, const std::vector<BrightPixel>& pixels, double link_angle)
      : pixels_(pixels), cos_link_(std::cos(link_angle)), sets_(pixels.size()) {
    const double sure_pixels = link_angle * size / (kPi * std::sqrt(2.0)) * (1 - 1e-9);
    side_ = 1 + static_cast<int>(std::min<double>(sure_pixels, size));
    per_row_ = (size + side_ - 1) / side_;
    reach_ = static_cast<int>(std::ceil(std::min<double>(link_angle * size / 2, size) / side_)) + 1;
    cells_.resize(static_cast<std::size_t>(per_row_) * per_row_);
    centres_.resize(cells_.size());
    for (int row = 0; row < per_row_; ++row) {
      for (int col = 0; col < per_row_; ++col) {
        centres_[cell(row, col)] = cellCentre(size, row, col);
      }
    }
    // Every pixel centre of a cell lies within half its diagonal, π/size rad per pixel, of the
    // cell's centre direction.
    const double cell_radius = std::sqrt(2.0) * (side_ - 1) / 2 * kPi / size;
    cos_cell_reach_ = std::cos(std::min(kPi, link_angle + 2 * cell_radius) * (1 + 1e-9));
    for (std::size_t i = 0; i < pixels.size(); ++i) {
      cells_[cell(pixels[i].row / side_, pixels[i].col / side_)].push_back(static_cast<int>(i));
    }
  }

  std::vector<int> groups() {
    for (const std::vector<int>& members : cells_) {
      for (int m : members) sets_.unite(members.front(), m);
    }
    for (int row = 0; row < per_row_; ++row) {
      for (int col = 0; col < per_row_; ++col) linkToLaterCells(row, col);
    }
    return sets_.labels();
  }

 private:
  std::size_t cell(int row, int col) const {
    return static_cast<std::size_t>(row) * per_row_ + col;
  }
  glm::dvec3 cellCentre(int size, int row, int col) const {
    const double h = 2.0 / size, middle = (side_ - 1) / 2.0 + 0.5;
    return directionAt(pixelEdgeU(size, col * side_) + middle * h,
                       pixelEdgeV(size, row * side_) - middle * h);
  }

  // Each pair of cells once: the later ones in row-major order within reach.
  void linkToLaterCells(int row, int col) {
    const std::vector<int>& here = cells_[cell(row, col)];
    if (here.empty()) return;
    for (int r = row; r <= std::min(per_row_ - 1, row + reach_); ++r) {
      for (int c = std::max(0, col - reach_); c <= std::min(per_row_ - 1, col + reach_); ++c) {
        if (r == row && c <= col) continue;
        const std::vector<int>& there = cells_[cell(r, c)];
        if (there.empty() || sets_.find(here.front()) == sets_.find(there.front())) continue;
        if (glm::dot(centres_[cell(row, col)], centres_[cell(r, c)]) < cos_cell_reach_) continue;
        if (anyLinked(here, there)) sets_.unite(here.front(), there.front());
      }
    }
  }

  bool anyLinked(const std::vector<int>& a, const std::vector<int>& b) const {
    for (int i : a) {
      for (int j : b) {
        if (glm::dot(pixels_[i].direction, pixels_[j].direction) >= cos_link_) return true;
      }
    }
    return false;
  }

  const std::vector<BrightPixel>& pixels_;
  double cos_link_, cos_cell_reach_ = -1;
  int side_ = 1, per_row_ = 1, reach_ = 1;
  std::vector<std::vector<int>> cells_;
  std::vector<glm::dvec3> centres_;
  DisjointSets sets_;
};

int groupCount(const std::vector<int>& groups) {
  return groups.empty() ? 0 : *std::max_element(groups.begin(), groups.end()) + 1;
}

// Peak pixels leave their source and are grouped among themselves the same way, numbered after
// the existing groups. evalglare splits only when some pixel is strictly above the limit, then
// moves the pixels at or above it.
void splitPeaks(int size, const std::vector<BrightPixel>& pixels, double link_angle, double peak,
                std::vector<int>& groups) {
  const bool any_above = std::any_of(pixels.begin(), pixels.end(),
                                     [&](const BrightPixel& p) { return p.luminance > peak; });
  if (!any_above) return;
  std::vector<BrightPixel> peaks;
  std::vector<std::size_t> origin;
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    if (pixels[i].luminance < peak) continue;
    peaks.push_back(pixels[i]);
    origin.push_back(i);
  }
  const int first = groupCount(groups);
  const std::vector<int> peak_groups = CellLinker(size, peaks, link_angle).groups();
  for (std::size_t k = 0; k < peaks.size(); ++k) groups[origin[k]] = first + peak_groups[k];
}

// Renumbers groups densely in increasing order, dropping those left empty by splitPeaks.
void compactGroups(std::vector<int>& groups) {
  std::vector<int> renumber(groupCount(groups), -1);
  for (int g : groups) renumber[g] = 0;
  int next = 0;
  for (int& r : renumber) {
    if (r == 0) r = next++;
  }
  for (int& g : groups) g = renumber[g];
}

std::vector<GlareSource> summarize(const std::vector<BrightPixel>& pixels,
                                   const std::vector<int>& groups) {
  std::vector<GlareSource> sources(groupCount(groups));
  std::vector<double> lw(sources.size(), 0);
  std::vector<glm::dvec3> weighted(sources.size(), glm::dvec3(0));
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    GlareSource& s = sources[groups[i]];
    s.solid_angle += pixels[i].omega;
    s.pixels += 1;
    lw[groups[i]] += pixels[i].luminance * pixels[i].omega;
    weighted[groups[i]] += pixels[i].luminance * pixels[i].omega * pixels[i].direction;
  }
  for (std::size_t g = 0; g < sources.size(); ++g) {
    sources[g].luminance = lw[g] / sources[g].solid_angle;
    sources[g].direction = unitDirection(weighted[g]).value_or(glm::dvec3(0, 0, 1));
    sources[g].position_index = positionIndex(sources[g].direction);
  }
  return sources;
}

struct DgpCoefficients {
  double c1, c2, c3;
};

DgpCoefficients coefficients(DgpConstants constants) {
  if (constants == DgpConstants::Paper) return {5.87e-5, 0.0918, 0.16};
  return {5.87e-5, 0.092, 0.159};
}

void requireValidSource(const GlareSource& s, std::size_t i) {
  const bool ok = std::isfinite(s.luminance) && s.luminance >= 0 && std::isfinite(s.solid_angle) &&
                  s.solid_angle >= 0 && std::isfinite(s.position_index) && s.position_index > 0;
  if (ok) return;
  throw InputError("glare source", std::to_string(i),
                   "luminance and solid angle must be finite and >= 0, the position index > 0");
}

std::vector<std::string> rangeNotices(double ev, double dgp) {
  std::vector<std::string> notices;
  if (ev < 100) notices.push_back("vertical illuminance below 100 lx");
  if (ev < 380) notices.push_back("vertical illuminance below 380 lx: DGP may understate glare");
  if (dgp <= 0.2) notices.push_back("DGP at or below 0.2: a dim scene, DGP may understate glare");
  return notices;
}

}  // namespace

// ---- public: geometry ----

glm::dvec3 fisheyeDirection(int size, int row, int col) {
  requirePixel(size, row, col);
  const double h = 2.0 / size;
  return directionAt(pixelEdgeU(size, col) + h / 2, pixelEdgeV(size, row) - h / 2);
}

glm::dvec3 fisheyeDirectionAt(double u, double v) {
  if (!std::isfinite(u) || !std::isfinite(v)) throw InputError("fisheye", "", "image coordinates must be finite");
  return directionAt(u, v);
}

double fisheyePixelSolidAngle(int size, int row, int col) {
  requirePixel(size, row, col);
  return pixelMeasures(size, row, col).x;
}

double verticalIlluminance(const FisheyeImage& image) {
  requireValidImage(image);
  return illuminance(image, *pixelTable(image.size));
}

// ---- public: position index ----

double guthPositionIndex(double sigma_deg, double tau_deg) {
  if (!(sigma_deg >= 0 && sigma_deg <= 180 && tau_deg >= 0 && tau_deg <= 180)) {
    throw InputError("position index", "",
                     "sigma and tau must lie in [0, 180] degrees, got " + show(sigma_deg) + ", " +
                         show(tau_deg));
  }
  const double s = sigma_deg, t = tau_deg;
  const double exponent = (35.2 - 0.31889 * t - 1.22 * std::exp(-2 * t / 9)) * 1e-3 * s +
                          (21 + 0.26667 * t - 0.002963 * t * t) * 1e-5 * s * s;
  return std::min(std::exp(exponent), kMaxPositionIndex);
}

double iwataPositionIndex(double sigma_deg, double tau_deg) {
  if (!(sigma_deg >= 0 && sigma_deg <= 90 && tau_deg >= 0 && tau_deg <= 180)) {
    throw InputError("position index", "",
                     "below the line of sight sigma must lie in [0, 90] "
                     "and tau in [0, 180] degrees, got " +
                         show(sigma_deg) + ", " + show(tau_deg));
  }
  const double c = std::cos(tau_deg * kDegree);
  const double beta =
      std::atan(std::tan(sigma_deg * kDegree) * std::sqrt(1 + 0.3225 * c * c)) / kDegree;
  return std::min(std::exp(6.49e-3 * beta + 21e-5 * beta * beta), kMaxPositionIndex);
}

double positionIndex(const glm::dvec3& direction_in_view_frame) {
  const auto d = unitDirection(direction_in_view_frame);
  if (!d) throw InputError("position index", "", "the direction must be finite and non-zero");
  const double sigma = std::acos(std::clamp(d->z, -1.0, 1.0)) / kDegree;
  const double tau = std::atan2(std::abs(d->x), d->y) / kDegree;  // 0 up, 180 down
  // evalglare nudges an exactly horizontal source above the line (phi = 0 -> 1e-5). Behind the
  // viewer Iwata's atan(tan(sigma)) would fold back; no fisheye pixel lies there.
  if (d->y < 0) return iwataPositionIndex(std::min(sigma, 90.0), tau);
  return guthPositionIndex(sigma, tau);
}

// ---- public: sources ----

std::vector<GlareSource> findGlareSources(const FisheyeImage& image, const GlareOptions& options,
                                          std::vector<int>* source_of_pixel) {
  requireValidImage(image);
  requireValidOptions(options);
  const auto table = pixelTable(image.size);
  const std::vector<BrightPixel> pixels =
      brightPixels(image, *table, sourceLuminance(image, *table, options));
  const double link_angle = options.merge_angle / 2;
  std::vector<int> groups = CellLinker(image.size, pixels, link_angle).groups();
  if (options.peak_extraction) {
    splitPeaks(image.size, pixels, link_angle, options.peak_threshold, groups);
  }
  compactGroups(groups);
  if (source_of_pixel) {
    source_of_pixel->assign(image.luminance.size(), -1);
    for (std::size_t i = 0; i < pixels.size(); ++i) {
      (*source_of_pixel)[static_cast<std::size_t>(pixels[i].row) * image.size + pixels[i].col] =
          groups[i];
    }
  }
  return summarize(pixels, groups);
}

std::vector<int> sourceMask(const FisheyeImage& image, const GlareOptions& options) {
  std::vector<int> mask;
  findGlareSources(image, options, &mask);
  return mask;
}

// ---- public: DGP ----

double dgp(double ev, std::span<const GlareSource> sources, DgpConstants constants) {
  requireIlluminance(ev);
  double contrast = 0;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    const GlareSource& s = sources[i];
    requireValidSource(s, i);
    contrast += s.luminance * s.luminance * s.solid_angle / (s.position_index * s.position_index);
  }
  const DgpCoefficients k = coefficients(constants);
  // At Ev = 0 with a source the log is infinite and the cap gives 1.
  const double glare = contrast > 0 ? k.c2 * std::log10(1 + contrast / std::pow(ev, 1.87)) : 0.0;
  return std::min(k.c1 * ev + glare + k.c3, 1.0);
}

double lowLightFactor(double ev) {
  requireIlluminance(ev);
  if (ev >= kLowLightLimit) return 1;
  const double e = std::exp(0.024 * ev - 4);
  return e / (1 + e);
}

double simplifiedDgp(double ev) {
  requireIlluminance(ev);
  return std::min(6.22e-5 * ev + 0.184, 1.0);  // capped like dgp()
}

GlareClass classify(double value) {
  if (std::isnan(value)) throw InputError("glare class", "", "DGP is NaN");
  if (value < 0.35) return GlareClass::Imperceptible;
  if (value < 0.40) return GlareClass::Perceptible;
  if (value < 0.45) return GlareClass::Disturbing;
  return GlareClass::Intolerable;
}

std::string_view glareClassName(GlareClass cls) {
  switch (cls) {
    case GlareClass::Imperceptible: return "imperceptible";
    case GlareClass::Perceptible: return "perceptible";
    case GlareClass::Disturbing: return "disturbing";
    case GlareClass::Intolerable: return "intolerable";
  }
  return "unknown";
}

GlareResult evaluateGlare(const FisheyeImage& image, const GlareOptions& options,
                          std::vector<int>* source_of_pixel, std::span<const GlareSource> disc_sources) {
  GlareResult result;
  result.sources = findGlareSources(image, options, source_of_pixel);
  result.ev = illuminance(image, *pixelTable(image.size));
  for (std::size_t i = 0; i < disc_sources.size(); ++i) {
    const GlareSource& s = disc_sources[i];
    requireValidSource(s, result.sources.size());
    if (!(s.direction.z > 0)) throw InputError("glare source", "", "a disc source must lie in front of the view");
    result.ev += s.luminance * s.solid_angle * glm::normalize(s.direction).z;
    result.sources.push_back(s);
  }
  result.dgp_no_correction = dgp(result.ev, result.sources, options.constants);
  result.dgp = result.dgp_no_correction * (options.low_light ? lowLightFactor(result.ev) : 1.0);
  result.cls = classify(result.dgp);
  result.notices = rangeNotices(result.ev, result.dgp);
  return result;
}

}  // namespace dayflux::glare
