// The mistakes real models bring, run as a user would: each refused or warned as README.md says,
// with the message checked, and every bundled example found sound.
#include <doctest/doctest.h>

#include <filesystem>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_support.h"
#include "support.h"

using dayflux::test::readFile;
using dayflux::test::runDayflux;
using dayflux::test::TempDir;
using dayflux::test::writeFile;

namespace {

const std::string kWindowBox = std::string(DAYFLUX_TEST_DATA) + "/scenes/window-box.gltf";

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// window-box.gltf is 3 x 2.5 x 4 m (x, y up, z). Its grid points at 0.8 m, as a Z-up tool
// (Honeybee, Radiance) writes them: glTF (x, y, z) is (x, -z, y) there, facing +Z.
std::string zUpPoints() {
  std::ostringstream s;
  for (double x : {0.5, 1.5, 2.5}) {
    for (double z : {0.5, 1.5, 2.5, 3.5}) s << x << ' ' << -z << " 0.8 0 0 1\n";
  }
  return s.str();
}

// window-box.gltf with its grey material's red reflectance set to `red`.
std::string windowBoxWithRed(double red) {
  auto g = nlohmann::json::parse(readFile(kWindowBox));
  auto& grey = g["materials"][0];
  REQUIRE(grey["name"] == "grey");
  grey["pbrMetallicRoughness"]["baseColorFactor"][0] = red;
  return g.dump();
}

}  // namespace

TEST_CASE("cli: a Z-up sensor file is refused with what to give, and read with --sensors-up z") {
  TempDir dir("zup");
  const auto pts = (dir.path() / "honeybee.pts").string();
  writeFile(pts, zUpPoints());
  const auto refused = runDayflux({"solve", kWindowBox, "--sensors", pts, "--out",
                                   (dir.path() / "a").string(), "--quiet"});
  CAPTURE(refused.err);
  CHECK(refused.status == 2);
  CHECK(has(refused.err, pts));
  CHECK(has(refused.err, "12 of 12 points lie outside the model as read with +Y up"));
  CHECK(has(refused.err, "give --sensors-up z"));
  CHECK_FALSE(std::filesystem::exists(dir.path() / "a"));

  const auto read = runDayflux({"solve", kWindowBox, "--sensors", pts, "--sensors-up", "z",
                                "--out", (dir.path() / "b").string(), "--quiet", "--no-images"});
  CAPTURE(read.err);
  REQUIRE(read.status == 0);
  std::istringstream csv(readFile(dir.path() / "b" / "sensors.csv"));
  std::string line;
  std::getline(csv, line);
  size_t rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    CHECK(line.substr(line.size() - 3) == ",ok");
  }
  CHECK(rows == 12);
}

TEST_CASE("cli: a reflectance glTF forbids is refused naming the material") {
  TempDir dir("bad-material");
  const auto scene = (dir.path() / "bright.gltf").string();
  writeFile(scene, windowBoxWithRed(1.5));
  const auto r = runDayflux({"check", scene});
  CAPTURE(r.err);
  CHECK(r.status == 2);
  CHECK(has(r.err, scene));
  CHECK(has(r.err, "'grey'"));
  CHECK(has(r.err, "baseColorFactor"));
  // The same file within [0, 1] is sound: the refusal is the value's.
  writeFile(scene, windowBoxWithRed(0.9));
  CHECK(runDayflux({"check", scene, "--quiet"}).status == 0);
}

TEST_CASE("cli: a sunny sky at night is refused naming the sun's altitude, the date and time") {
  TempDir dir("night");
  const auto r = runDayflux({"solve", kWindowBox, "--sky", "cie:12", "--lat", "52.5", "--lon", "13.4",
                             "--tz", "1", "--date", "2026-12-21", "--time", "23:00", "--grid",
                             "0.8:0.5", "--out", (dir.path() / "o").string(), "--quiet"});
  CAPTURE(r.err);
  CHECK(r.status == 2);
  CHECK(has(r.err, "the sun is at altitude -"));
  CHECK(has(r.err, "on 2026-12-21 at 23:00"));
  CHECK(has(r.err, "not above the horizon"));
  CHECK_FALSE(std::filesystem::exists(dir.path() / "o"));
}

TEST_CASE("cli: warnings of the model check reach stderr with --quiet, and --strict refuses them") {
  TempDir dir("strict");
  // The grid's middle points, 100 m above the room, are far from it.
  const auto pts = (dir.path() / "far.pts").string();
  writeFile(pts, "1.5 0.8 2 0 1 0\n1.5 100 2 0 1 0\n");
  const auto warned = runDayflux({"check", kWindowBox, "--sensors", pts, "--quiet"});
  CAPTURE(warned.err);
  CAPTURE(warned.out);
  CHECK(warned.status == 0);
  CHECK(has(warned.out, "sensors: 2, 1 ok"));
  CHECK(has(warned.out, "1 sensor(s) far from the model"));
  const auto strict = runDayflux({"check", kWindowBox, "--sensors", pts, "--strict", "--quiet"});
  CHECK(strict.status == 2);
}

TEST_CASE("cli: dayflux check finds no problem in any bundled example") {
  for (const auto& entry : std::filesystem::directory_iterator(DAYFLUX_EXAMPLES)) {
    if (entry.path().extension() != ".gltf" && entry.path().extension() != ".glb") continue;
    const auto r = runDayflux({"check", entry.path().string(), "--grid", "0.85:1", "--strict", "--quiet"});
    CAPTURE(entry.path().string());
    CAPTURE(r.out);
    CAPTURE(r.err);
    CHECK(r.status == 0);
    CHECK(has(r.out, "no problems found"));
    CHECK_FALSE(has(r.out, "warning"));
    CHECK_FALSE(has(r.err, "warning"));
  }
}
