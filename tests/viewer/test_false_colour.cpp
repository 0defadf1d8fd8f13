// The false-colour view drawn in the viewer's own window (a hidden GLFW window under Xvfb): every
// surface pixel has the legend bar's colour at the illuminance the frame holds there, and that
// illuminance is the mesh.glb's, interpolated across the triangle.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "viewer/glfw_context.h"
#include "viewer/result_files.h"
#include "viewer/scene_view.h"
#include "viewer_test_support.h"

using namespace dayflux;
using namespace dayflux::test;

TEST_CASE("false colour: a surface pixel shows the bar's colour at its illuminance") {
  requireDisplay();
  const viewer::ResultFiles result = viewer::loadResult(officeResult());
  viewer::WindowOptions w;
  w.width = 800;
  w.height = 500;
  w.visible = false;
  viewer::GlfwContext context(w);
  viewer::SceneView view(context, result.mesh, result.values, result.background, result.sensors);
  view.settings().false_colour = true;
  view.settings().sensors = false;  // only surfaces and the legend
  const ViewCamera camera = cameraOf("1,1.6,0.8:6,-0.4,7.2:70", w.width, w.height);
  view.render(camera);
  REQUIRE(view.legendShown());
  const viewer::LegendLayout& legend = view.legend();
  const RgbaImage frame = view.targets().frame();
  const FloatImage lux = view.targets().hdrScalar();
  const FalseColourLayout& bar = legend.bar;
  size_t surfaces = 0, matched = 0, inside = 0;
  for (int y = 0; y < frame.height; y += 3) {
    for (int x = 0; x < frame.width; x += 3) {
      if (x >= legend.x - 2 && y <= legend.y + legend.height + 2) continue;
      if (!lux.isValid(x, y)) continue;
      ++surfaces;
      const double v = lux.at(x, y);
      inside += v > bar.min && v < bar.max;
      const uint8_t* p = &frame.rgba[(size_t(y) * frame.width + x) * 4];
      const Rgb8 want = legend.rowColour(bar.barRow(v));
      const int d = std::max({std::abs(p[0] - want.r), std::abs(p[1] - want.g), std::abs(p[2] - want.b)});
      matched += d <= 2;
    }
  }
  CAPTURE(surfaces);
  CAPTURE(inside);
  REQUIRE(surfaces > 5000);
  CHECK(inside > surfaces / 2);
  CHECK(matched == surfaces);
  // The frame's illuminance is the mesh's: within the range of the result's vertex values.
  const auto [lo, hi] = std::minmax_element(result.values.illuminance.begin(), result.values.illuminance.end());
  for (int y = 0; y < lux.height; y += 7) {
    for (int x = 0; x < lux.width; x += 7) {
      if (!lux.isValid(x, y)) continue;
      CHECK(lux.at(x, y) >= *lo - 1e-3f);
      CHECK(lux.at(x, y) <= *hi * 1.0001f);
    }
  }
}
