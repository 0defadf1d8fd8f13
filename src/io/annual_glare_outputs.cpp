#include "io/annual_glare_outputs.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "annual/standards_year.h"
#include "core/error.h"
#include "io/images.h"
#include "io/results.h"

namespace dayflux {

namespace {

namespace en = annual::en17037;

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

const char* className(const annual::HourGlare& h) { return glare::glareClassName(h.cls).data(); }

nlohmann::ordered_json summaryJson(const annual::GlareYearSummary& s) {
  nlohmann::ordered_json hours;
  for (size_t c = 0; c < s.hours_per_class.size(); ++c) {
    hours[std::string(glare::glareClassName(glare::GlareClass(c)))] = s.hours_per_class[c];
  }
  const int64_t total = s.hours_per_class[0] + s.hours_per_class[1] + s.hours_per_class[2] + s.hours_per_class[3];
  auto pct = [&](int64_t n) { return total > 0 ? 100.0 * double(n) / double(total) : 0.0; };
  nlohmann::ordered_json above;
  for (size_t l = 0; l < en::kGlareDgp.size(); ++l) above[fixed(en::kGlareDgp[l], 2)] = s.en17037.percent_above[l];
  return {{"hours_per_class", hours},
          {"pct_perceptible_or_worse", pct(s.hours_per_class[1] + s.hours_per_class[2] + s.hours_per_class[3])},
          {"pct_disturbing_or_worse", pct(s.hours_per_class[2] + s.hours_per_class[3])},
          {"pct_intolerable", pct(s.hours_per_class[3])},
          {"en17037_glare", {{"met", en::levelName(s.en17037.level)}, {"pct_hours_dgp_above", above}}}};
}

}  // namespace

std::string glareCsv(const annual::AnnualRequest& q, const annual::AnnualResult& r) {
  std::string out = "view,month,day,hour,ev_lux,dgp,class,ev_lux_lm83,dgp_lm83,class_lm83";
  out += q.glare.simplified ? ",dgps_simplified\n" : "\n";
  for (const annual::ViewGlareYear& y : r.glare) {
    for (size_t h = 0; h < y.open.size(); ++h) {
      if (!y.occupied[h]) continue;
      const annual::EpwRecord& rec = r.epw.records[h];
      const annual::HourGlare& o = y.open[h];
      const annual::HourGlare& l = y.lm83[h];
      out += csvField(y.view) + "," + std::to_string(rec.month) + "," + std::to_string(rec.day) + "," +
             std::to_string(rec.hour) + "," + fixed(o.ev, 1) + "," + fixed(o.dgp, 4) + "," + className(o) + "," +
             fixed(l.ev, 1) + "," + fixed(l.dgp, 4) + "," + className(l);
      if (q.glare.simplified) out += "," + fixed(y.simplified[h], 4);
      out += "\n";
    }
  }
  return out;
}

nlohmann::ordered_json annualGlareJson(const annual::AnnualRequest& q, const annual::AnnualResult& r) {
  nlohmann::ordered_json views = nlohmann::ordered_json::array();
  const bool operable = !annual::operableGroups(r.scene).empty();
  for (const annual::ViewGlareYear& y : r.glare) {
    int64_t occupied = 0;
    for (bool o : y.occupied) occupied += o ? 1 : 0;
    nlohmann::ordered_json v{{"view", y.view},
                             {"occupied_hours", occupied},
                             {"sun_in_view_hours", y.sun_in_view_hours},
                             {"shades_open", summaryJson(y.open_summary)}};
    if (operable) v["shades_lm83"] = summaryJson(y.lm83_summary);
    views.push_back(v);
  }
  nlohmann::ordered_json j;
  j["method"] = "DGP (Wienold and Christoffersen 2006) each occupied hour from the view's daylight "
                "coefficients: evalglare's constants and source detection, the sun's disc a source of "
                "its true size where it is seen";
  j["simplified_dgps"] = q.glare.simplified ? "in glare.csv (DGPs = 6.22e-5 Ev + 0.184: blind to the sun's disc)"
                                            : "not computed (--glare-simplified)";
  j["source_threshold"] = q.glare.glare.threshold > 100
                              ? fixed(q.glare.glare.threshold, 0) + " cd/m2"
                              : fixed(q.glare.glare.threshold, 3) + " x the mean luminance";
  j["low_light_correction"] = q.glare.glare.low_light;
  j["fisheye_pixels"] = q.glare.fisheye_size;
  j["usage_time"] = std::to_string(q.schedule.start_hour) + ":00-" + std::to_string(q.schedule.end_hour) +
                    ":00 local standard time (--occupancy); dark hours count as imperceptible";
  j["shades"] = operable ? "shades_open: every operable shade open; shades_lm83: as LM-83's rule closed them each hour"
                         : "the model has no operable shades";
  j["views"] = views;
  return j;
}

std::vector<std::string> glareComplianceLines(const annual::AnnualResult& r) {
  std::vector<std::string> lines;
  const bool operable = !annual::operableGroups(r.scene).empty();
  char buf[512];
  for (const annual::ViewGlareYear& y : r.glare) {
    const annual::GlareYearSummary& s = operable ? y.lm83_summary : y.open_summary;
    std::snprintf(buf, sizeof buf, "EN 17037 glare, view %-20s %s (DGP > 0.45 / 0.40 / 0.35 in %.1f / %.1f / %.1f %% of occupied hours%s)",
                  ("'" + y.view + "':").c_str(), en::levelName(s.en17037.level), s.en17037.percent_above[0],
                  s.en17037.percent_above[1], s.en17037.percent_above[2], operable ? ", LM-83 shading" : "");
    lines.push_back(buf);
  }
  return lines;
}

std::vector<std::string> writeGlareYearImages(const annual::AnnualResult& r, const ImageOptions& options,
                                              OutputFiles& out) {
  std::vector<std::string> written;
  if (!options.enabled) return written;
  const bool operable = !annual::operableGroups(r.scene).empty();
  constexpr int kRowPixels = 6;  // each hour a band: a year is 365 columns wide
  for (const annual::ViewGlareYear& y : r.glare) {
    const size_t days = (y.open.size() + 23) / 24;
    FloatImage map;
    map.width = int(days);
    map.height = 24 * kRowPixels;
    map.channels = 1;
    map.pixels.assign(size_t(map.width) * size_t(map.height), std::numeric_limits<float>::quiet_NaN());
    const auto& hours = operable ? y.lm83 : y.open;
    for (size_t h = 0; h < hours.size(); ++h) {
      if (!y.occupied[h]) continue;
      const int hour_of_day = r.epw.records[h].hour - 1;  // the interval's start, 0 at the top
      for (int k = 0; k < kRowPixels; ++k) {
        map.pixels[size_t(hour_of_day * kRowPixels + k) * size_t(map.width) + h / 24] = hours[h].dgp;
      }
    }
    FalseColourOptions f;
    f.title = "DGP by day (left to right) and hour (top to bottom), view " + y.view +
              (operable ? ", LM-83 shading" : "");
    f.unit = "DGP";
    f.min = 0.2;
    f.max = 0.5;
    f.contours = options.contours;
    f.contour_levels = {0.35, 0.40, 0.45};
    f.contour_labels = false;
    f.pixel_scale = 2;
    const std::string name = "view-" + fileNameOf(y.view) + "-dgp-year.png";
    writePng(out.stage(name), falseColour(map, f));
    written.push_back(name);
  }
  return written;
}

}  // namespace dayflux
