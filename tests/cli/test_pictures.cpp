// The pictures a solve writes: the grid's EXR map holds exactly the numbers of sensors.csv, and
// every promised file is there.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_support.h"
#include "io/images.h"
#include "support.h"

using namespace dayflux;
using dayflux::test::readFile;
using dayflux::test::runDayflux;
using dayflux::test::TempDir;

TEST_CASE("cli: the grid's EXR illuminance map equals sensors.csv exactly") {
  TempDir out("pictures");
  const std::string box = std::string(DAYFLUX_TEST_DATA) + "/scenes/lit-box.gltf";
  const auto r = runDayflux({"solve", box, "--sky", "none", "--grid", "0.8:0.3", "--view",
                             "1,1,1.9:0,0,-1:70", "--out", out.path().string(), "--quiet"});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  const auto exr = readExr((out.path() / "grid-illuminance.exr").string());
  CHECK(exr.channel == "illuminance");
  const auto summary = nlohmann::json::parse(readFile(out.path() / "summary.json"));
  const int columns = summary["sensors"]["grid"]["columns"], rows = summary["sensors"]["grid"]["rows"];
  REQUIRE(exr.image.width == columns);
  REQUIRE(exr.image.height == rows);
  // The grid's points are in row-major order of the lattice, which is the map's pixel order.
  std::istringstream csv(readFile(out.path() / "sensors.csv"));
  std::string line;
  std::getline(csv, line);
  // Pixels with no grid point are invalid and 0; a flagged point is invalid and NaN, and its
  // row has no number.
  size_t matched = 0;
  for (int y = 0; y < rows; ++y) {
    for (int x = 0; x < columns; ++x) {
      const bool flagged = std::isnan(exr.image.at(x, y));
      if (!exr.image.isValid(x, y) && !flagged) continue;
      REQUIRE(std::getline(csv, line));
      std::vector<std::string> fields;
      std::stringstream ls(line);
      for (std::string f; std::getline(ls, f, ',');) fields.push_back(f);
      REQUIRE(fields.size() == 9);
      CHECK((fields[8] != "ok") == flagged);
      if (flagged) {
        CHECK(fields[6].empty());
        continue;
      }
      CHECK(exr.image.isValid(x, y));
      CHECK(exr.image.at(x, y) == float(std::stod(fields[6])));
      ++matched;
    }
  }
  CHECK(matched == summary["sensors"]["grid"]["count"].get<size_t>());
  CHECK_FALSE(std::getline(csv, line));
  for (const char* f : {"grid-isolux.png", "view-view-1.exr", "view-view-1.png", "view-view-1-isolux.png"}) {
    CAPTURE(f);
    CHECK(std::filesystem::file_size(out.path() / f) > 100);
  }
}
