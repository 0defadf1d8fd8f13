// `dayflux annual` from the outside: its files, and its refusals.
#include <doctest/doctest.h>

#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_support.h"
#include "support.h"

using dayflux::test::readFile;
using dayflux::test::runDayflux;
using dayflux::test::TempDir;
using dayflux::test::writeFile;

namespace {
const std::string kRoom = std::string(DAYFLUX_TEST_DATA) + "/scenes/window-box.gltf";
const std::string kEpw = std::string(DAYFLUX_EXAMPLES) + "/weather/dayflux-synthetic.epw";
}  // namespace

TEST_CASE("cli: an annual run writes per-sensor metrics and the spatial summary") {
  TempDir out("annual");
  const auto r = runDayflux({"annual", kRoom, "--epw", kEpw, "--grid", "0.8:0.5", "--element-size",
                             "0.25", "--out", out.path().string(), "--quiet"});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  std::istringstream csv(readFile(out.path() / "annual.csv"));
  std::string line;
  std::getline(csv, line);
  CHECK(line.rfind("x,y,z,dx,dy,dz,da_pct,cda_pct,", 0) == 0);
  size_t rows = 0;
  while (std::getline(csv, line)) ++rows;
  const auto summary = nlohmann::json::parse(readFile(out.path() / "summary.json"));
  CHECK(summary["metrics"]["sensors"].get<size_t>() == rows);
  CHECK(summary["hours"]["occupied"].get<int>() == 3650);
  const double sda = summary["metrics"]["sda_300_50_pct"];
  CHECK(sda >= 0);
  CHECK(sda <= 100);
  CHECK(summary["coefficients"]["sky_patches"] == 145);
  CHECK(std::filesystem::file_size(out.path() / "grid-da.png") > 100);
}

TEST_CASE("cli: annual refuses what it cannot use, naming it") {
  TempDir out("annual-bad");
  auto refused = [&](std::vector<std::string> args, const std::string& mention) {
    args.insert(args.begin(), "annual");
    args.push_back("--out");
    args.push_back(out.path().string());
    args.push_back("--quiet");
    const auto r = runDayflux(args);
    CAPTURE(r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find(mention) != std::string::npos);
    CHECK(std::filesystem::is_empty(out.path()));
  };
  refused({kRoom, "--grid", "0.8:0.5"}, "--epw");
  refused({kRoom, "--epw", kEpw, "--grid", "0.8:0.5", "--sky", "cie:12"}, "--sky");
  refused({kRoom, "--epw", kEpw}, "sensors");
  refused({kRoom, "--epw", std::string(DAYFLUX_TEST_DATA) + "/epw/bad-hour.epw", "--grid", "0.8:0.5"},
          "bad-hour.epw");
  refused({kRoom, "--epw", kEpw, "--grid", "0.8:0.5", "--occupancy", "18-8"}, "--occupancy");
}
