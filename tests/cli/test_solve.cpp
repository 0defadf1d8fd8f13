// The command line's results: the files README.md promises (Results), and the same bits for
// the same input.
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
const std::string kBox = std::string(DAYFLUX_TEST_DATA) + "/scenes/lit-box.gltf";
}

TEST_CASE("cli: a solve writes sensors.csv in input order and summary.json") {
  TempDir out("solve");
  const auto pts = (out.path() / "in.pts").string();
  writeFile(pts, "1 0.8 1 0 1 0\n0.5 0.8 0.5 0 1 0 # a comment\n1.5 1 1.5 1 0 0\n");
  const auto r = runDayflux({"solve", kBox, "--sky", "none", "--sensors", pts, "--out",
                             (out.path() / "result").string(), "--quiet"});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.err.empty());
  const std::string csv = readFile(out.path() / "result" / "sensors.csv");
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  CHECK(line == "x,y,z,dx,dy,dz,illuminance_lux,daylight_factor_pct,status");
  std::getline(lines, line);
  CHECK(line.rfind("1,0.8,1,0,1,0,", 0) == 0);
  CHECK(line.size() > 4);
  CHECK(line.substr(line.size() - 4) == ",,ok");  // no daylight factor without a daylight sky
  std::getline(lines, line);
  CHECK(line.rfind("0.5,0.8,0.5,0,1,0,", 0) == 0);
  std::getline(lines, line);
  CHECK(line.rfind("1.5,1,1.5,1,0,0,", 0) == 0);
  const auto summary = nlohmann::json::parse(readFile(out.path() / "result" / "summary.json"));
  CHECK(summary["sensors"]["all"]["count"] == 3);
  CHECK(summary["solve"]["interior"]["converged"] == true);
  CHECK(summary["gl"]["renderer"].get<std::string>().size() > 0);
  CHECK(summary["elements"]["total"].get<int>() > 100);
  CHECK(summary["elements"]["exterior_surfaces_unseen"] == 0);  // no window, so no exterior is judged
}

TEST_CASE("cli: the same solve twice gives byte-identical sensors.csv") {
  TempDir out("determinism");
  std::string first;
  for (int run = 0; run < 2; ++run) {
    const auto dir = (out.path() / std::to_string(run)).string();
    const auto r = runDayflux({"solve", kBox, "--sky", "none", "--grid", "0.8:0.25", "--out", dir,
                               "--quiet"});
    REQUIRE(r.status == 0);
    const std::string csv = readFile(std::filesystem::path(dir) / "sensors.csv");
    REQUIRE(csv.size() > 100);
    if (run == 0) {
      first = csv;
    } else {
      CHECK(csv == first);
    }
  }
}

TEST_CASE("cli: progress goes to stderr unless --quiet") {
  TempDir out("progress");
  const auto r = runDayflux({"solve", kBox, "--sky", "none", "--out", out.path().string()});
  REQUIRE(r.status == 0);
  CHECK(r.err.find("interreflection") != std::string::npos);
  CHECK(r.err.find("%") != std::string::npos);
}

TEST_CASE("cli: daylight factors only under overcast or uniform skies with no sun") {
  const std::string windowed = std::string(DAYFLUX_TEST_DATA) + "/scenes/window-box.gltf";
  struct Sky {
    std::vector<std::string> args;
    bool defined;
  };
  const Sky skies[] = {
      {{"--sky", "cie-overcast"}, true},
      {{"--sky", "uniform"}, true},
      {{"--sky", "cie:1"}, true},
      {{"--sky", "cie:12", "--sun-altitude", "40", "--sun-azimuth", "180"}, false},
      {{"--sky", "cie:7", "--sun-altitude", "40", "--sun-azimuth", "180", "--direct-normal-lux", "0"}, false},
      {{"--sky", "uniform", "--sun-altitude", "40", "--sun-azimuth", "180", "--direct-normal-lux", "50000"}, false},
      {{"--sky", "perez", "--dni", "600", "--dhi", "120", "--sun-altitude", "40", "--sun-azimuth", "180"}, false},
  };
  for (const Sky& sky : skies) {
    std::string name;
    for (const auto& a : sky.args) name += a + " ";
    CAPTURE(name);
    TempDir out("df");
    const auto dir = (out.path() / "r").string();
    std::vector<std::string> args{"solve", windowed, "--grid", "0.8:0.5", "--out", dir, "--quiet"};
    args.insert(args.end(), sky.args.begin(), sky.args.end());
    const auto r = runDayflux(args);
    CAPTURE(r.err);
    REQUIRE(r.status == 0);
    std::istringstream lines(readFile(std::filesystem::path(dir) / "sensors.csv"));
    std::string line;
    std::getline(lines, line);
    std::getline(lines, line);
    // The daylight factor is the field before the trailing status.
    CHECK(line.rfind(",ok") == line.size() - 3);
    CHECK((line[line.size() - 4] != ',') == sky.defined);
    const auto summary = nlohmann::json::parse(readFile(std::filesystem::path(dir) / "summary.json"));
    CHECK(summary["sky"]["daylight_factor_defined"] == sky.defined);
    CHECK(summary["sky"].contains("daylight_factor_note") == !sky.defined);
    CHECK(summary["sensors"]["grid"].contains("daylight_factor") == sky.defined);
    CHECK(std::filesystem::exists(std::filesystem::path(dir) / "grid-daylight-factor.png") == sky.defined);
  }
}
