// One truth per run: grid points inside a closed cabinet are flagged, and counted, the same way
// in sensors.csv, summary.json, the grid's EXR map and the legend of its false-colour picture.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "daylight/pipeline.h"
#include "gl_fixture.h"
#include "io/images.h"
#include "io/output_files.h"
#include "io/results.h"
#include "io/sensor_status.h"
#include "io/view_outputs.h"
#include "scene_builder.h"
#include "support.h"

using namespace dayflux;

namespace {

std::vector<std::string> fieldsOf(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream s(line);
  for (std::string x; std::getline(s, x, ',');) f.push_back(x);
  if (!line.empty() && line.back() == ',') f.push_back("");
  return f;
}

std::string textOf(const ImageMetadata& text, const std::string& key) {
  for (const auto& [k, v] : text)
    if (k == key) return v;
  return "";
}

}  // namespace

TEST_CASE("flagged: points in a cabinet are the same no data in the table, summary, map and legend") {
  // A 4 x 3 x 4 m room lit by a ceiling panel, a closed cabinet (faces out) 0.5..1.5 m in x and z
  // and 1 m high: of the 8 x 8 grid at 0.8 m (x, z = 0.25, 0.75, ..., 3.75) the four at x, z in
  // {0.75, 1.25} are inside it.
  test::SceneBuilder sb;
  const int grey = sb.material(glm::dvec3(0.5));
  const int lum = sb.material(glm::dvec3(0.5), glm::dvec3(500));
  sb.boxInside({0, 0, 0}, {4, 3, 4}, grey);
  sb.rectangle({1.5, 2.99, 1.5}, {1, 0, 0}, {0, 0, 1}, lum, Role::Interior, "panel");
  const glm::dvec3 dx(1, 0, 0), dy(0, 1, 0), dz(0, 0, 1);
  const glm::dvec3 lo(0.5, 0.02, 0.5);
  sb.rectangle(lo, dx, dz, grey);                      // bottom, faces -y
  sb.rectangle({0.5, 1, 0.5}, dz, dx, grey);           // top, faces +y
  sb.rectangle(lo, dz, {0, 0.98, 0}, grey);            // x-, faces -x
  sb.rectangle({1.5, 0.02, 0.5}, {0, 0.98, 0}, dz, grey);  // x+, faces +x
  sb.rectangle(lo, {0, 0.98, 0}, dx, grey);            // z-, faces -z
  sb.rectangle({0.5, 0.02, 1.5}, dx, {0, 0.98, 0}, grey);  // z+, faces +z
  SolveRequest req;
  req.scene_path = "<test>";
  req.daylight.sky = "none";
  req.daylight.sky_given = true;
  req.mesh.element_size = 0.25;
  req.grid = GridSpec{0.8, 0.5};
  req.backend = test::testBackend();
  Progress quiet(true);
  const SolveResult r = solveScene(sb.build(), req, quiet);
  REQUIRE(r.grid.has_value());
  REQUIRE(r.grid->columns == 8);
  REQUIRE(r.grid->rows == 8);
  REQUIRE(r.sensors.size() == 64);

  // What the pipeline flagged: exactly the four points in the cabinet.
  std::set<size_t> flagged;
  for (size_t i = 0; i < r.readings.size(); ++i)
    if (statusOf(r.readings[i]) != SensorStatus::Ok) flagged.insert(i);
  std::set<size_t> in_cabinet;
  for (size_t i = 0; i < r.sensors.size(); ++i) {
    const glm::dvec3 p = r.sensors[i].position;
    if (p.x > 0.5 && p.x < 1.5 && p.z > 0.5 && p.z < 1.5) in_cabinet.insert(i);
  }
  REQUIRE(in_cabinet.size() == 4);
  CHECK(flagged == in_cabinet);

  // sensors.csv: the status column says so; the flagged rows have no numbers.
  std::istringstream csv(sensorsCsv(r));
  std::string line;
  std::getline(csv, line);
  CHECK(line == "x,y,z,dx,dy,dz,illuminance_lux,daylight_factor_pct,status");
  std::set<size_t> csv_flagged;
  double lo_lux = 1e300, hi_lux = -1e300, sum = 0;
  size_t ok = 0;
  for (size_t i = 0; std::getline(csv, line); ++i) {
    const auto f = fieldsOf(line);
    REQUIRE(f.size() == 9);
    if (f[8] == "ok") {
      const double e = std::stod(f[6]);
      lo_lux = std::min(lo_lux, e);
      hi_lux = std::max(hi_lux, e);
      sum += e;
      ++ok;
    } else {
      CHECK(f[8] == "inside geometry");
      CHECK(f[6].empty());
      CHECK(f[7].empty());
      csv_flagged.insert(i);
    }
  }
  CHECK(csv_flagged == flagged);
  REQUIRE(ok == 60);

  // summary.json: counted the same, and the statistics are those of the rows marked ok.
  const auto summary = summaryJson(req, r);
  const auto& s = summary["sensors"];
  CHECK(s["flagged"]["count"] == 4);
  CHECK(s["flagged"]["by_reason"]["inside geometry"] == 4);
  const auto indices = s["flagged"]["indices"].get<std::vector<size_t>>();
  CHECK(std::set<size_t>(indices.begin(), indices.end()) == flagged);
  const auto inside = s["inside_geometry"].get<std::vector<size_t>>();
  CHECK(std::set<size_t>(inside.begin(), inside.end()) == flagged);
  CHECK(s["grid"]["count"] == 60);
  CHECK(s["grid"]["flagged"] == 4);
  const double min_lux = s["grid"]["min_lux"], mean_lux = s["grid"]["mean_lux"];
  CHECK(min_lux == doctest::Approx(lo_lux).epsilon(1e-6));
  CHECK(mean_lux == doctest::Approx(sum / double(ok)).epsilon(1e-6));
  CHECK(double(s["grid"]["max_lux"]) == doctest::Approx(hi_lux).epsilon(1e-6));
  // The cabinet's dark inside no longer drags the uniformity to nothing.
  CHECK(min_lux > 0);

  // The pictures.
  test::TempDir dir("flagged");
  {
    OutputFiles out(dir.path().string());
    writeImages(req, r, {}, ImageOptions{}, out);
    out.commit();
  }
  const auto exr = readExr((dir.path() / "grid-illuminance.exr").string());
  REQUIRE(exr.image.width == 8);
  REQUIRE(exr.image.height == 8);
  size_t nan_pixels = 0;
  for (size_t i = 0; i < r.sensors.size(); ++i) {
    const int x = r.grid->column[i], y = r.grid->row[i];
    CAPTURE(i);
    if (flagged.count(i)) {
      CHECK(std::isnan(exr.image.at(x, y)));
      CHECK_FALSE(exr.image.isValid(x, y));
    } else {
      CHECK(exr.image.at(x, y) == float(r.readings[i].illuminance));
      CHECK(exr.image.isValid(x, y));
    }
    nan_pixels += std::isnan(exr.image.at(x, y));
  }
  CHECK(nan_pixels == 4);
  CHECK(textOf(exr.metadata, "dayflux:flagged_points") == "4");

  // The legend: the numbers it shows are the summary's, of the same 60 points.
  const auto legend = readPngText((dir.path() / "grid-isolux.png").string());
  CHECK(textOf(legend, "dayflux:count") == "60");
  CHECK(textOf(legend, "dayflux:no_data") == "4");
  const double png_min = std::strtod(textOf(legend, "dayflux:min").c_str(), nullptr);
  const double png_mean = std::strtod(textOf(legend, "dayflux:mean").c_str(), nullptr);
  CHECK(png_min == doctest::Approx(min_lux).epsilon(1e-6));
  CHECK(png_mean == doctest::Approx(mean_lux).epsilon(1e-6));
  CHECK(formatStatistic(png_min) == formatStatistic(min_lux));
  CHECK(formatStatistic(png_mean) == formatStatistic(mean_lux));
  CHECK(formatNumber(png_min / png_mean, 2) == formatNumber(min_lux / mean_lux, 2));
}
