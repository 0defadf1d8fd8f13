#include "viewer/legend.h"

#include <algorithm>
#include <cmath>

namespace dayflux::viewer {

namespace {
constexpr Rgba kPanel{1, 1, 1, 1};
constexpr Rgba kInk{30 / 255.0f, 30 / 255.0f, 30 / 255.0f, 1};
constexpr Rgba kFrameInk{90 / 255.0f, 90 / 255.0f, 90 / 255.0f, 1};
constexpr float kTextScale = 1.5f;
constexpr int kMargin = 12;
}  // namespace

double ColourScale::position(double value) const {
  FalseColourLayout l;
  l.min = min;
  l.max = max;
  l.log = log;
  return l.scalePosition(value);
}

ColourScale illuminanceScale(const DisplayMesh& mesh, const VertexValues& values) {
  std::vector<std::pair<double, double>> interior, opaque;  // (lux, area)
  for (size_t t = 0; t < mesh.triangleCount(); ++t) {
    const Role role = mesh.triangle_role[t];
    if (isTransition(role)) continue;
    const uint32_t* i = &mesh.indices[3 * t];
    const double area = 0.5 * glm::length(glm::cross(mesh.positions[i[1]] - mesh.positions[i[0]],
                                                      mesh.positions[i[2]] - mesh.positions[i[0]]));
    const double lux = (double(values.illuminance[i[0]]) + values.illuminance[i[1]] +
                        values.illuminance[i[2]]) / 3;
    if (!(area > 0) || !std::isfinite(lux)) continue;
    opaque.emplace_back(lux, area);
    if (role == Role::Interior) interior.emplace_back(lux, area);
  }
  auto& set = interior.empty() ? opaque : interior;
  std::sort(set.begin(), set.end());
  double total = 0;
  for (const auto& [v, a] : set) total += a;
  double p98 = 0, cumulative = 0;
  for (const auto& [v, a] : set) {
    cumulative += a;
    p98 = v;
    if (cumulative >= 0.98 * total) break;
  }
  ColourScale s;
  if (!(p98 > 0)) return s;
  // The first tick at or above it, and a tick of the scale's own ticks, so the top is labelled.
  s.max = p98;
  for (int i = 0; i < 8; ++i) {
    const double step = linearTickStep(0, s.max);
    const double top = std::ceil(s.max / step - 1e-9) * step;
    if (std::abs(top - s.max) <= 1e-9 * top) break;
    s.max = top;
  }
  return s;
}

ColourScale steppedScale(const ColourScale& scale, int direction) {
  ColourScale s = scale;
  if (s.log) {
    const double k = std::round(std::log10(s.max)) + (direction > 0 ? 1 : -1);
    if (std::pow(10.0, k) > s.min * 10) s.max = std::pow(10.0, k);
    return s;
  }
  static const double mantissas[] = {1, 1.5, 2, 3, 5, 7.5};
  std::vector<double> ladder;
  const int e = int(std::floor(std::log10(std::max(s.max, 1e-12))));
  for (int k = e - 1; k <= e + 1; ++k) {
    for (double m : mantissas) ladder.push_back(m * std::pow(10.0, k));
  }
  if (direction > 0) {
    for (double v : ladder) {
      if (v > s.max * (1 + 1e-9)) {
        s.max = v;
        return s;
      }
    }
  } else {
    for (auto it = ladder.rbegin(); it != ladder.rend(); ++it) {
      if (*it < s.max * (1 - 1e-9) && *it > s.min) {
        s.max = *it;
        return s;
      }
    }
  }
  return s;
}

Rgb8 LegendLayout::rowColour(int row) const { return colourMap(bar.scalePosition(bar.barValue(row))); }

LegendLayout legendLayout(const ColourScale& scale, const std::vector<std::string>& notes, int width,
                          int height) {
  LegendLayout l;
  l.bar.min = scale.min;
  l.bar.max = scale.max;
  l.bar.log = scale.log;
  l.bar.ticks = scale.log ? logTicks(scale.min, scale.max) : linearTicks(scale.min, scale.max);
  for (double t : l.bar.ticks) l.tick_labels.push_back(formatTick(t));
  l.title = scale.title + ", " + scale.unit;
  l.notes = notes;
  const float line = kTextLineHeight * kTextScale;
  float label_width = 0;
  for (const auto& s : l.tick_labels) label_width = std::max(label_width, textWidth(s, kTextScale));
  float notes_width = textWidth(l.title, kTextScale);
  for (const auto& s : l.notes) notes_width = std::max(notes_width, textWidth(s, kTextScale));
  l.bar.bar_width = 22;
  l.width = int(std::ceil(std::max(notes_width, l.bar.bar_width + 14 + label_width))) + 2 * kMargin;
  l.x = width - l.width - 10;
  l.y = 10;
  const int notes_height = int(std::ceil(line * (float(l.notes.size()) + 0.5f)));
  l.bar.bar_height = std::clamp(height - 2 * l.y - 3 * kMargin - int(line) - notes_height, 40, 360);
  l.bar.bar_x = l.x + kMargin;
  l.bar.bar_y = l.y + kMargin + int(line) + 6;
  l.height = l.bar.bar_y - l.y + l.bar.bar_height + kMargin + notes_height;
  return l;
}

void drawLegend(Overlay& o, const LegendLayout& l) {
  o.rect(float(l.x), float(l.y), float(l.width), float(l.height), kPanel);
  o.frameRect(float(l.x), float(l.y), float(l.width), float(l.height), kFrameInk);
  o.text(float(l.x + kMargin), float(l.y + kMargin), l.title, kTextScale, kInk);
  const FalseColourLayout& b = l.bar;
  for (int y = b.bar_y; y < b.bar_y + b.bar_height; ++y) {
    o.rect(float(b.bar_x), float(y), float(b.bar_width), 1, Rgba::of(l.rowColour(y)));
  }
  o.frameRect(float(b.bar_x), float(b.bar_y), float(b.bar_width), float(b.bar_height), kFrameInk);
  // Labels, skipping those that would crowd the one below (every k-th from the bottom).
  const float label_height = kTextCapHeight * kTextScale;
  size_t every = 1;
  if (b.ticks.size() > 1) {
    const float gap = float(b.bar_height) / float(b.ticks.size());
    every = size_t(std::ceil((label_height + 4) / std::max(1.0f, gap)));
  }
  for (size_t i = 0; i < b.ticks.size(); ++i) {
    const int row = b.barRow(b.ticks[i]);
    o.rect(float(b.bar_x + b.bar_width), float(row), 6, 1, kInk);
    if (i % every != 0 && i + 1 != b.ticks.size()) continue;
    o.text(float(b.bar_x + b.bar_width + 10), float(row) - label_height / 2, l.tick_labels[i],
           kTextScale, kInk);
  }
  float y = float(b.bar_y + b.bar_height + kMargin);
  for (const auto& s : l.notes) {
    o.text(float(l.x + kMargin), y, s, kTextScale, kInk);
    y += kTextLineHeight * kTextScale;
  }
}

std::vector<std::string> sensorNotes(const std::vector<SensorValue>& sensors, const std::string& unit) {
  if (sensors.empty()) return {};
  double lo = 1e300, hi = -1e300, sum = 0;
  for (const auto& s : sensors) {
    lo = std::min(lo, s.illuminance);
    hi = std::max(hi, s.illuminance);
    sum += s.illuminance;
  }
  const double mean = sum / double(sensors.size());
  std::vector<std::string> notes = {
      "sensors: " + std::to_string(sensors.size()),
      "min " + formatStatistic(lo) + " " + unit,
      "mean " + formatStatistic(mean) + " " + unit,
      "max " + formatStatistic(hi) + " " + unit};
  if (lo >= 0 && mean > 0) notes.push_back("U0 " + formatStatistic(lo / mean));
  return notes;
}

}  // namespace dayflux::viewer
