// dayflux-view --screenshot on a solve of examples/office.gltf, under Xvfb with Mesa: the picture
// is not blank, the walls are brighter near the windows than at the back, and the false-colour
// legend matches the data (its bar is the colour map over its range, and the sensor values drawn
// where they are have the bar's colour at their value).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "support.h"
#include "viewer/legend.h"
#include "viewer/result_files.h"
#include "viewer_test_support.h"

using namespace dayflux;
using namespace dayflux::test;

namespace {

// Inside the office at its east end, looking west down its length: the south (window) wall on
// the left, the west wall ahead, the north (back) wall on the right.
const char* kWestCamera = "11.5,1.7,4.15:-1,0,0:80";
// High over the desks, looking down towards the south windows: the work-plane grid in view.
const char* kGridCamera = "6,2.8,1:0,-0.8,0.6:80";
constexpr int kWidth = 960, kHeight = 600;

Picture screenshot(const std::vector<std::string>& extra, const std::string& name) {
  static TempDir dir("viewer-shots");
  const std::string png = (dir.path() / name).string();
  std::vector<std::string> args = {officeResult(), "--size", std::to_string(kWidth) + "x" + std::to_string(kHeight),
                                   "--screenshot", png};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = runProgram(DAYFLUX_VIEW_EXE, args);
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  // Drawn through the GLFW window (the X server), not the offscreen fallback.
  CHECK(r.err.find("offscreen") == std::string::npos);
  return readPng(png);
}

int channelDistance(Rgb8 a, Rgb8 b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

}  // namespace

TEST_CASE("screenshot: the office is not blank") {
  requireDisplay();
  const Picture p = screenshot({"--camera", kWestCamera}, "office.png");
  REQUIRE(p.width == kWidth);
  REQUIRE(p.height == kHeight);
  double sum = 0, sum2 = 0;
  std::vector<int> histogram(256, 0);
  for (int y = 0; y < p.height; ++y) {
    for (int x = 0; x < p.width; ++x) {
      const Rgb8 c = p.at(x, y);
      const double l = 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
      sum += l;
      sum2 += l * l;
      ++histogram[size_t(std::lround(l))];
    }
  }
  const double n = double(p.width) * p.height, mean = sum / n;
  const double sd = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
  CAPTURE(mean);
  CAPTURE(sd);
  CHECK(mean > 20);
  CHECK(mean < 235);
  CHECK(sd > 15);  // levels of 0..255
  // Not two or three flat colours either: a spread of grey levels.
  const auto levels = std::count_if(histogram.begin(), histogram.end(), [](int h) { return h > 50; });
  CHECK(levels > 40);
}

TEST_CASE("screenshot: the walls are brighter near the windows than at the back") {
  requireDisplay();
  const Picture p = screenshot({"--camera", kWestCamera, "--no-sensors"}, "walls.png");
  const ViewCamera camera = cameraOf(kWestCamera, kWidth, kHeight);
  // The west wall (x = 0) by the south windows, and the same wall at the back (north) wall.
  const glm::dvec3 near_window[4] = {{0, 1.5, 7.0}, {0, 1.5, 7.6}, {0, 2.2, 7.6}, {0, 2.2, 7.0}};
  const glm::dvec3 at_back[4] = {{0, 1.5, 0.4}, {0, 1.5, 1.0}, {0, 2.2, 1.0}, {0, 2.2, 0.4}};
  const double bright = meanLuminance(p, camera, near_window);
  const double dark = meanLuminance(p, camera, at_back);
  CAPTURE(bright);
  CAPTURE(dark);
  CHECK(bright > 1.3 * dark);
  // The window wall itself, just above its windows, against the back wall at the same height.
  const glm::dvec3 above_windows[4] = {{1.0, 2.5, 8}, {5.5, 2.5, 8}, {5.5, 2.9, 8}, {1.0, 2.9, 8}};
  const glm::dvec3 back_wall[4] = {{1.0, 2.5, 0}, {5.5, 2.5, 0}, {5.5, 2.9, 0}, {1.0, 2.9, 0}};
  const double window_wall = meanLuminance(p, camera, above_windows);
  const double back = meanLuminance(p, camera, back_wall);
  CAPTURE(window_wall);
  CAPTURE(back);
  CHECK(window_wall > back);
}

TEST_CASE("screenshot: the false-colour legend matches the data") {
  requireDisplay();
  const Picture p = screenshot({"--camera", kGridCamera, "--false-colour"}, "grid.png");
  const ViewCamera camera = cameraOf(kGridCamera, kWidth, kHeight);
  // The legend the viewer draws for this result: its automatic scale and the sensors' statistics.
  const viewer::ResultFiles result = viewer::loadResult(officeResult());
  REQUIRE(!result.sensors.empty());
  const viewer::ColourScale scale = viewer::illuminanceScale(result.mesh, result.values);
  const viewer::LegendLayout legend =
      viewer::legendLayout(scale, viewer::sensorNotes(result.sensors, "lux"), kWidth, kHeight);

  SUBCASE("the bar is the colour map over the legend's range, its top the maximum") {
    const FalseColourLayout& bar = legend.bar;
    int wrong = 0;
    for (int y = bar.bar_y; y < bar.bar_y + bar.bar_height; ++y) {
      const Rgb8 want = colourMap(bar.scalePosition(bar.barValue(y)));
      wrong += channelDistance(p.at(bar.bar_x + bar.bar_width / 2, y), want) > 1;
    }
    CHECK(wrong == 0);
    CHECK(channelDistance(p.at(bar.bar_x + 3, bar.bar_y), colourMap(1.0)) <= 1);
    CHECK(channelDistance(p.at(bar.bar_x + 3, bar.bar_y + bar.bar_height - 1), colourMap(0.0)) <= 1);
    // The range covers the bulk of the data: 0 to a nice value at or above the interior's 98th
    // percentile, below the largest sensor value (a few sunlit or window-side points exceed it).
    CHECK(bar.min == 0);
    CHECK(bar.max > 0);
    CHECK(std::find(bar.ticks.begin(), bar.ticks.end(), bar.max) != bar.ticks.end());
  }

  SUBCASE("the legend's statistics are the sensors' (sensors.csv)") {
    double lo = 1e300, hi = -1e300, sum = 0;
    for (const auto& s : viewer::readSensorsCsv(officeResult() + "/sensors.csv")) {
      lo = std::min(lo, s.illuminance);
      hi = std::max(hi, s.illuminance);
      sum += s.illuminance;
    }
    const double mean = sum / double(result.sensors.size());
    const auto& notes = legend.notes;
    CHECK(std::find(notes.begin(), notes.end(), "min " + formatStatistic(lo) + " lux") != notes.end());
    CHECK(std::find(notes.begin(), notes.end(), "mean " + formatStatistic(mean) + " lux") != notes.end());
    CHECK(std::find(notes.begin(), notes.end(), "max " + formatStatistic(hi) + " lux") != notes.end());
  }

  SUBCASE("each sensor drawn where it is has the bar's colour at its value") {
    size_t in_view = 0, matched = 0;
    std::vector<int> rows;
    for (const auto& s : result.sensors) {
      glm::dvec2 px;
      if (!pixelOf(camera, s.position, px)) continue;
      const int x = int(px.x), y = int(px.y);
      if (x < 8 || y < 8 || x >= kWidth - 8 || y >= kHeight - 8) continue;
      if (x >= legend.x - 8 && y <= legend.y + legend.height + 8) continue;  // under the legend
      ++in_view;
      const Rgb8 bar = p.at(legend.bar.bar_x + legend.bar.bar_width / 2, legend.bar.barRow(s.illuminance));
      if (channelDistance(p.at(x, y), bar) <= 2) {
        ++matched;
        rows.push_back(legend.bar.barRow(s.illuminance));
      }
    }
    CAPTURE(in_view);
    CAPTURE(matched);
    REQUIRE(in_view >= 50);
    // Some marks are hidden behind the partitions or under a nearer point's label.
    CHECK(double(matched) >= 0.6 * double(in_view));
    // ... and they span the scale, not one colour.
    std::sort(rows.begin(), rows.end());
    rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
    CHECK(rows.size() >= 20);
  }
}

TEST_CASE("command line: bad arguments and missing files exit 2 with one line") {
  TempDir dir("viewer-bad");
  const std::string missing = (dir.path() / "nothing-here").string();
  const std::vector<std::vector<std::string>> cases = {
      {},
      {missing},
      {dir.path().string()},  // a directory without mesh.glb
      {officeResult(), "--camera", "1,2:0,0,1:60"},
      {officeResult(), "--size", "100"},
      {officeResult(), "--frobnicate"},
      {officeResult(), "--shots", "3"},
      {officeResult(), "--screenshot", missing + "/shot.png"},
      {"--teach", missing},
      {"--teach", std::string(DAYFLUX_EXAMPLES) + "/office.gltf", "--sky", "nonsense"},
  };
  for (const auto& args : cases) {
    const auto r = runProgram(DAYFLUX_VIEW_EXE, args);
    std::string joined;
    for (const auto& a : args) joined += a + " ";
    CAPTURE(joined);
    CAPTURE(r.err);
    CHECK(r.status == 2);
    CHECK(r.err.rfind("dayflux-view: ", 0) == 0);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
  const std::string bad_glb = (dir.path() / "mesh.glb").string();
  writeFile(bad_glb, "glTF this is not");
  const auto r = runProgram(DAYFLUX_VIEW_EXE, {bad_glb});
  CAPTURE(r.err);
  CHECK(r.status == 2);
  CHECK(r.err.find(bad_glb) != std::string::npos);
}

TEST_CASE("benchmark: the walkthrough turns round and reports frames per second") {
  requireDisplay();
  const auto r = runProgram(DAYFLUX_VIEW_EXE, {officeResult(), "--benchmark", "1", "--size", "320x200"});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  CAPTURE(r.out);
  CHECK(r.out.rfind("dayflux-view benchmark: ", 0) == 0);
  const double fps = std::stod(r.out.substr(std::string("dayflux-view benchmark: ").size()));
  CHECK(fps > 0);
  CHECK(r.out.find("triangles after culling") != std::string::npos);
}
