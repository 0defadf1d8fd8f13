#include "annual/standards_year.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace dayflux::annual {

std::vector<int> operableGroups(const Scene& scene) {
  std::vector<int> out;
  for (size_t g = 0; g < scene.shade_groups.size(); ++g) {
    if (scene.shade_groups[g].operable) out.push_back(int(g));
  }
  return out;
}

namespace {

void addTo(std::vector<float>& sum, const std::vector<float>& v) {
  if (sum.empty()) sum.assign(v.size(), 0.0f);
  for (size_t s = 0; s < v.size(); ++s) sum[s] += v[s];
}

int setOf(const std::vector<CoefficientSet>& sets, int group, bool closed) {
  for (size_t i = 0; i < sets.size(); ++i) {
    if (sets[i].group == group && sets[i].closed == closed) return int(i);
  }
  return -1;
}

}  // namespace

HourLight combineSets(const Scene& scene, const std::vector<CoefficientSet>& sets,
                      const std::vector<std::vector<float>>& totals, const std::vector<std::vector<float>>& directs,
                      const std::vector<bool>& counted, const ShadingRule& rule) {
  HourLight light;
  const size_t sensors = totals.empty() ? 0 : totals[0].size();
  std::vector<float> unshaded_direct(sensors, 0.0f), fixed_total(sensors, 0.0f);
  light.all_open.assign(sensors, 0.0f);
  light.direct_all_open.assign(sensors, 0.0f);
  if (const int u = setOf(sets, -1, false); u >= 0) {
    unshaded_direct = directs[size_t(u)];
    addTo(fixed_total, totals[size_t(u)]);
  }
  for (size_t g = 0; g < scene.shade_groups.size(); ++g) {
    if (scene.shade_groups[g].operable) continue;
    const size_t closed = size_t(setOf(sets, int(g), true));
    addTo(fixed_total, totals[closed]);
    // A closed shade passes no beam; what beam a fixed group's set has is outdoor sensors' own.
    addTo(unshaded_direct, directs[closed]);
  }
  // Fixed shades pass no beam: the direct light with the operable ones open is the unshaded
  // windows' and theirs.
  const std::vector<int> operable = operableGroups(scene);
  std::vector<std::span<const float>> group_direct, group_direct_closed;
  for (int g : operable) {
    group_direct.emplace_back(directs[size_t(setOf(sets, g, false))]);
    group_direct_closed.emplace_back(directs[size_t(setOf(sets, g, true))]);
  }
  light.choice = chooseShades(unshaded_direct, group_direct, counted, rule, {}, group_direct_closed);
  light.all_open = fixed_total;
  light.chosen = fixed_total;
  addTo(light.direct_all_open, unshaded_direct);
  for (size_t k = 0; k < operable.size(); ++k) {
    const int open = setOf(sets, operable[k], false), closed = setOf(sets, operable[k], true);
    addTo(light.all_open, totals[size_t(open)]);
    addTo(light.direct_all_open, directs[size_t(open)]);
    addTo(light.chosen, totals[size_t((light.choice.closed >> k) & 1u ? closed : open)]);
  }
  return light;
}

en17037::Openings openingsOf(const Scene& scene) {
  bool any = false;
  const double up = std::cos(30.0 * 3.14159265358979323846 / 180);
  for (const Surface& s : scene.surfaces) {
    if (!isTransition(s.role)) continue;
    for (const Triangle& t : s.triangles) {
      const glm::dvec3 c = glm::cross(t.p[1] - t.p[0], t.p[2] - t.p[0]);
      const double len = glm::length(c);
      if (len <= 0) continue;
      any = true;
      // Windows face their rooms: a roof light's normal points down, into the room.
      if (-c.y / len < up) return en17037::Openings::VerticalOrInclined;
    }
  }
  return any ? en17037::Openings::RoofOpenings : en17037::Openings::VerticalOrInclined;
}

En17037Year::En17037Year(std::vector<ReferencePlane> planes, const std::vector<bool>& counted,
                         en17037::Openings openings, const std::vector<double>& global_horizontal_lux,
                         const std::vector<double>& diffuse_horizontal_lux)
    : planes_(std::move(planes)), openings_(openings), daylight_(global_horizontal_lux.size(), false) {
  const size_t count = std::min(en17037::kDaylightHours, global_horizontal_lux.size());
  const std::vector<size_t> hours = en17037::daylightHours(global_horizontal_lux, count);
  for (size_t h : hours) daylight_[h] = true;
  median_diffuse_ = en17037::medianDiffuseHorizontal(diffuse_horizontal_lux, hours);
  for (const ReferencePlane& p : planes_) {
    en17037::PlaneOptions options;
    options.openings = openings_;
    options.counted.assign(counted.begin() + std::ptrdiff_t(p.first), counted.begin() + std::ptrdiff_t(p.first + p.count));
    methods_.emplace_back(p.count, options);
    options_.push_back(std::move(options));
  }
}

void En17037Year::addHour(size_t record, const std::vector<float>& illuminance) {
  if (!daylight_[record]) return;
  ++hours_;
  for (size_t i = 0; i < planes_.size(); ++i) {
    methods_[i].addHour(std::span<const float>(illuminance).subspan(planes_[i].first, planes_[i].count));
  }
}

En17037Result En17037Year::result(const std::vector<double>& daylight_factor) const {
  En17037Result r;
  r.daylight_hours = hours_;
  r.median_diffuse_lux = median_diffuse_;
  r.openings = openings_;
  r.not_confirmed = en17037::notConfirmed();
  if (median_diffuse_ > 0) r.df_targets = en17037::dfTargets(median_diffuse_);
  for (size_t i = 0; i < planes_.size(); ++i) {
    const ReferencePlane& p = planes_[i];
    En17037PlaneResult out{};
    out.name = p.name;
    const std::vector<bool>& counted = options_[i].counted;
    out.points_counted = size_t(std::count(counted.begin(), counted.end(), true));
    out.illuminance = methods_[i].hourFirst();
    if (median_diffuse_ > 0) {
      const std::span<const double> df(daylight_factor.data() + p.first, p.count);
      out.daylight_factor = en17037::evaluateDaylightFactor(df, median_diffuse_, options_[i]);
    }
    r.planes.push_back(out);
  }
  return r;
}

}  // namespace dayflux::annual
