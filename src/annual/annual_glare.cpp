#include "annual/annual_glare.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>

#include "annual/standards_year.h"
#include "core/error.h"
#include "render/fisheye.h"

namespace dayflux::annual {

bool setInUse(const Scene& scene, const CoefficientSet& set, const std::vector<int>& operable, uint32_t closed) {
  if (set.group < 0) return true;
  if (!scene.shade_groups[size_t(set.group)].operable) return set.closed;
  for (size_t k = 0; k < operable.size(); ++k) {
    if (operable[k] == set.group) return set.closed == (((closed >> k) & 1u) != 0);
  }
  return false;
}

GlareYear::GlareYear(const Scene& scene, const std::vector<CoefficientSet>& sets, const AnnualGlareOptions& options,
                     size_t records)
    : scene_(scene), sets_(sets), options_(options), operable_(operableGroups(scene)) {
  if (sets.empty()) return;
  const auto& first = sets.front().coefficients.views;
  for (const CoefficientSet& set : sets) DAYFLUX_CHECK_EQ(set.coefficients.views.size(), first.size());
  for (const ViewCoefficients& v : first) {
    ViewGlareYear y;
    y.view = v.view.name;
    y.open.resize(records);
    y.lm83.resize(records);
    y.occupied.assign(records, false);
    if (options.simplified) y.simplified.assign(records, 0.0f);
    views_.push_back(std::move(y));
  }
}

HourGlare GlareYear::evaluate(size_t view, const HourOutside& hour, uint32_t closed, bool* sun_seen) const {
  const ViewCoefficients& any = sets_.front().coefficients.views[view];
  glare::FisheyeImage image;
  image.size = any.size;
  image.luminance.assign(size_t(any.size) * size_t(any.size), 0.0f);
  double through = 0;
  for (const CoefficientSet& set : sets_) {
    if (!setInUse(scene_, set, operable_, closed)) continue;
    const ViewCoefficients& v = set.coefficients.views[view];
    addViewImage(v, hour, image.luminance);
    if (hour.sun_index >= 0) through += v.sun_through[size_t(hour.sun_index)];
  }
  std::vector<glare::GlareSource> disc;
  if (hour.sun_index >= 0 && hour.direct_normal > 0 && through > 0) {
    const glm::dvec3 local = glm::normalize(glm::dvec3(any.sun_in_view[size_t(hour.sun_index)]));
    glare::GlareSource sun;
    sun.solid_angle = sunSolidAngle();
    sun.luminance = through * hour.direct_normal / sun.solid_angle;
    sun.direction = local;
    sun.position_index = glare::positionIndex(local);
    sun.pixels = 0;
    disc.push_back(sun);
  }
  if (sun_seen) *sun_seen = !disc.empty();
  const glare::GlareResult g = glare::evaluateGlare(image, options_.glare, nullptr, disc);
  return {float(g.ev), float(g.dgp), g.cls};
}

void GlareYear::addHour(size_t record, bool occupied, const HourOutside& hour, uint32_t closed) {
  if (!occupied) return;
  addHours({OccupiedHour{record, closed, hour}}, 1);
}

void GlareYear::addHours(const std::vector<OccupiedHour>& hours, int threads) {
  struct Evaluated {
    HourGlare open, lm83;
    bool sun_seen = false;
  };
  const size_t n_views = views_.size();
  std::vector<Evaluated> evaluated(hours.size() * n_views);
  auto evaluateHour = [&](size_t i) {
    const OccupiedHour& h = hours[i];
    for (size_t v = 0; v < n_views; ++v) {
      Evaluated& e = evaluated[i * n_views + v];
      e.open = evaluate(v, h.outside, 0, &e.sun_seen);
      e.lm83 = h.closed == 0 ? e.open : evaluate(v, h.outside, h.closed, nullptr);
    }
  };
  const size_t workers = std::min(hours.size(), size_t(std::max(threads, 1)));
  if (workers <= 1) {
    for (size_t i = 0; i < hours.size(); ++i) evaluateHour(i);
  } else {
    std::atomic<size_t> next{0};
    std::exception_ptr error;
    std::mutex error_mutex;
    auto drain = [&] {
      for (size_t i; (i = next++) < hours.size();) {
        try {
          evaluateHour(i);
        } catch (...) {
          std::lock_guard lock(error_mutex);
          if (!error) error = std::current_exception();
        }
      }
    };
    std::vector<std::thread> pool;
    try {
      for (size_t t = 1; t < workers; ++t) pool.emplace_back(drain);
    } catch (const std::system_error&) {
      // No more threads to be had: the hours are shared by those there are.
    }
    drain();
    for (auto& t : pool) t.join();
    if (error) std::rethrow_exception(error);
  }
  for (size_t i = 0; i < hours.size(); ++i) {
    const size_t record = hours[i].record;
    for (size_t v = 0; v < n_views; ++v) {
      ViewGlareYear& y = views_[v];
      const Evaluated& e = evaluated[i * n_views + v];
      y.occupied[record] = true;
      y.open[record] = e.open;
      y.lm83[record] = e.lm83;
      if (e.sun_seen) ++y.sun_in_view_hours;
      if (options_.simplified) y.simplified[record] = float(glare::simplifiedDgp(e.open.ev));
    }
  }
}

void GlareYear::addDarkHour(size_t record, bool occupied) {
  if (!occupied) return;
  // No light: DGP's constant term, which the low-light correction takes almost to 0.
  const double factor = options_.glare.low_light ? glare::lowLightFactor(0) : 1.0;
  const double dark_dgp = glare::dgp(0, {}, options_.glare.constants) * factor;
  const HourGlare dark{0.0f, float(dark_dgp), glare::classify(dark_dgp)};
  for (ViewGlareYear& y : views_) {
    y.occupied[record] = true;
    y.open[record] = y.lm83[record] = dark;
    if (options_.simplified) y.simplified[record] = float(glare::simplifiedDgp(0));
  }
}

namespace {

GlareYearSummary summarize(const std::vector<HourGlare>& hours, const std::vector<bool>& occupied) {
  GlareYearSummary s;
  std::vector<float> usage;
  for (size_t h = 0; h < hours.size(); ++h) {
    if (!occupied[h]) continue;
    usage.push_back(hours[h].dgp);
    ++s.hours_per_class[size_t(hours[h].cls)];
  }
  s.en17037 = en17037::glareCriterion(usage);
  return s;
}

}  // namespace

std::vector<ViewGlareYear> GlareYear::result() const {
  std::vector<ViewGlareYear> out = views_;
  for (ViewGlareYear& y : out) {
    y.open_summary = summarize(y.open, y.occupied);
    y.lm83_summary = summarize(y.lm83, y.occupied);
  }
  return out;
}

}  // namespace dayflux::annual
