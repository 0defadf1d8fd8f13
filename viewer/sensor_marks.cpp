#include "viewer/sensor_marks.h"

#include <algorithm>
#include <numeric>

namespace dayflux::viewer {

void drawSensorMarks(Overlay& o, const std::vector<SensorValue>& sensors, const ColourScale& scale,
                     const glm::dvec3& eye, int width, int height, bool labels) {
  const Rgba border{0.1f, 0.1f, 0.1f, 1};
  const Rgba label_back{0.1f, 0.1f, 0.1f, 0.75f};
  const Rgba label_ink{1, 1, 1, 1};
  const float text_scale = 1.5f;
  std::vector<size_t> order(sensors.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return glm::length(sensors[a].position - eye) < glm::length(sensors[b].position - eye);
  });
  // Labels claim cells of a coarse screen grid, nearest sensor first.
  const int cell = 8;
  const int cols = width / cell + 1, rows = height / cell + 1;
  std::vector<uint8_t> taken(size_t(cols) * rows, 0);
  auto claim = [&](float x0, float y0, float x1, float y1) {
    const int c0 = std::max(0, int(x0) / cell), c1 = std::min(cols - 1, int(x1) / cell);
    const int r0 = std::max(0, int(y0) / cell), r1 = std::min(rows - 1, int(y1) / cell);
    if (x0 < 0 || y0 < 0 || x1 >= float(width) || y1 >= float(height)) return false;
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c)
        if (taken[size_t(r) * cols + c]) return false;
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) taken[size_t(r) * cols + c] = 1;
    return true;
  };
  const float half = kSensorMarkSize / 2;
  // Which get a label is decided nearest first; drawing goes farthest first, so nearer marks
  // and labels lie over farther ones.
  std::vector<uint8_t> labelled(sensors.size(), 0);
  std::vector<glm::dvec2> pixel(sensors.size());
  std::vector<uint8_t> seen(sensors.size(), 0);
  for (size_t i : order) {
    if (!o.projects(sensors[i].position, pixel[i])) continue;
    seen[i] = 1;
    if (!labels) continue;
    const std::string text = formatStatistic(sensors[i].illuminance);
    const float w = textWidth(text, text_scale) + 4, h = kTextCapHeight * text_scale + 5;
    const glm::dvec2 px = pixel[i];
    // The mark itself is claimed too, so no later label covers it.
    labelled[i] = claim(float(px.x) - half - 1, float(px.y) - half - 1, float(px.x) + half + 3 + w,
                        float(px.y) + h / 2);
  }
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const size_t i = *it;
    if (!seen[i]) continue;
    const SensorValue& s = sensors[i];
    o.rectAt(s.position, -half - 1, -half - 1, kSensorMarkSize + 2, kSensorMarkSize + 2, border);
    o.rectAt(s.position, -half, -half, kSensorMarkSize, kSensorMarkSize, Rgba::of(scale.colour(s.illuminance)));
    if (!labelled[i]) continue;
    const std::string text = formatStatistic(s.illuminance);
    const float w = textWidth(text, text_scale) + 4, h = kTextCapHeight * text_scale + 5;
    o.rectAt(s.position, half + 3, -h / 2, w, h, label_back);
    o.textAt(s.position, half + 5, -h / 2 + 2.5f, text, text_scale, label_ink);
  }
}

}  // namespace dayflux::viewer
