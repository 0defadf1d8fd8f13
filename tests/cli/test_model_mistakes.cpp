// The mistakes real models bring, run as a user would: each refused or warned as README.md says,
// with the message checked, and every bundled example found sound.
#include <doctest/doctest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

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

// window-box.gltf without its ceiling: a room open to the sky.
std::string windowBoxWithoutRoof() {
  auto g = nlohmann::json::parse(readFile(kWindowBox));
  auto& nodes = g["scenes"][0]["nodes"];
  nlohmann::json kept = nlohmann::json::array();
  for (const auto& n : nodes) {
    if (g["nodes"][n.get<size_t>()]["name"] != "ceiling") kept.push_back(n);
  }
  REQUIRE(kept.size() + 1 == nodes.size());
  nodes = kept;
  return g.dump();
}

// window-box.gltf as a Z-up tool writes it: its nodes under a root turned +90 degrees about X,
// so that the file's (x, y, z) is the room's (x, -z, y).
std::string windowBoxZUp() {
  auto g = nlohmann::json::parse(readFile(kWindowBox));
  nlohmann::json root = {{"name", "z-up root"}, {"children", g["scenes"][0]["nodes"]},
                         {"rotation", {0.70710678118654752, 0, 0, 0.70710678118654752}}};
  g["nodes"].push_back(root);
  g["scenes"][0]["nodes"] = {g["nodes"].size() - 1};
  return g.dump();
}

std::vector<std::string> csvRows(const std::string& csv) {
  std::istringstream in(csv);
  std::vector<std::string> rows;
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) rows.push_back(line);
  return rows;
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
  CHECK(has(refused.err, "12 of 12 points lie outside the rooms as read with +Y up, and all fit them with +Z up"));
  CHECK(has(refused.err, "give --sensors-up z"));
  CHECK_FALSE(std::filesystem::exists(dir.path() / "a"));

  const auto read = runDayflux({"solve", kWindowBox, "--sensors", pts, "--sensors-up", "z",
                                "--out", (dir.path() / "b").string(), "--quiet", "--no-images"});
  CAPTURE(read.err);
  REQUIRE(read.status == 0);
  // sensors.csv gives the points in dayflux's frame: on the work plane, facing up.
  const auto rows = csvRows(readFile(dir.path() / "b" / "sensors.csv"));
  REQUIRE(rows.size() == 12);
  size_t i = 0;
  for (double x : {0.5, 1.5, 2.5}) {
    for (double z : {0.5, 1.5, 2.5, 3.5}) {
      std::ostringstream expected;
      expected << x << ",0.8," << z << ",0,1,0,";
      CAPTURE(rows[i]);
      CHECK(rows[i].rfind(expected.str(), 0) == 0);
      CHECK(rows[i].substr(rows[i].size() - 3) == ",ok");
      ++i;
    }
  }
}

TEST_CASE("cli: a Z-up model with --up z is the Y-up one, and its sensor file follows it") {
  TempDir dir("zup-model");
  const auto scene = (dir.path() / "z-up.gltf").string();
  writeFile(scene, windowBoxZUp());
  const auto pts = (dir.path() / "honeybee.pts").string();
  writeFile(pts, zUpPoints());
  // Read as glTF (+Y up), the room stands on its side.
  const auto sideways = runDayflux({"check", scene, "--quiet"});
  CHECK(has(sideways.out, "bounds: (0.00, -4.00, 0.00) to (3.00, 0.00, 2.50) m"));
  const auto check = runDayflux({"check", scene, "--up", "z", "--sensors", pts, "--strict", "--quiet"});
  CAPTURE(check.err);
  CHECK(check.status == 0);
  CHECK(has(check.out, "bounds: (0.00, 0.00, 0.00) to (3.00, 2.50, 4.00) m"));
  CHECK(has(check.out, "sensors: 12, 12 ok"));
  // The sensor file follows the model's axis unless told otherwise; told Y-up, it does not fit.
  const auto told = runDayflux({"check", scene, "--up", "z", "--sensors", pts, "--sensors-up", "y", "--quiet"});
  CHECK(told.status == 2);
  CHECK(has(told.err, "12 of 12 points lie outside the rooms as read with +Y up"));
  CHECK(has(told.err, "give --sensors-up z"));
  // The same answer as the Y-up file with Y-up points.
  const auto out_z = dir.path() / "z", out_y = dir.path() / "y";
  REQUIRE(runDayflux({"solve", scene, "--up", "z", "--grid", "0.8:0.5", "--out", out_z.string(),
                      "--quiet", "--no-images"}).status == 0);
  REQUIRE(runDayflux({"solve", kWindowBox, "--grid", "0.8:0.5", "--out", out_y.string(), "--quiet",
                      "--no-images"}).status == 0);
  const auto rz = csvRows(readFile(out_z / "sensors.csv")), ry = csvRows(readFile(out_y / "sensors.csv"));
  REQUIRE(rz.size() == ry.size());
  REQUIRE(rz.size() == 48);
  for (size_t i = 0; i < rz.size(); ++i) {
    CAPTURE(rz[i]);
    CAPTURE(ry[i]);
    // Positions as written; illuminance within 0.5 % (the rotation rounds the corners).
    CHECK(rz[i].substr(0, rz[i].find(",0,1,0,")) == ry[i].substr(0, ry[i].find(",0,1,0,")));
    const auto lux = [](const std::string& row) {
      std::vector<std::string> f;
      std::stringstream ss(row);
      for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
      return std::stod(f.at(6));
    };
    CHECK(lux(rz[i]) == doctest::Approx(lux(ry[i])).epsilon(0.005).scale(0));
  }
}

TEST_CASE("cli: a room without its roof is warned about on stderr with --quiet; --strict refuses") {
  TempDir dir("no-roof");
  const auto scene = (dir.path() / "no-roof.gltf").string();
  writeFile(scene, windowBoxWithoutRoof());
  const auto r = runDayflux({"solve", scene, "--grid", "0.8:0.5", "--out", (dir.path() / "o").string(),
                             "--quiet", "--no-images"});
  CAPTURE(r.err);
  CHECK(r.status == 0);
  // The tops of the four walls, the south one in three pieces beside and above its window.
  CHECK(has(r.err, "warning: a gap to the outside: 6 edge(s), 14.00 m in all, of the room surfaces"));
  CHECK(has(r.err, "from (0.00, 2.50, 0.00) to (0.00, 2.50, 4.00)"));
  CHECK(has(r.err, "sensor(s) sees the sky through a gap"));
  CHECK(has(r.err, "left out of every statistic"));
  // Every point sees the sky straight above: near the walls through the gap, in the middle of
  // the room as much sky as room.
  const auto rows = csvRows(readFile(dir.path() / "o" / "sensors.csv"));
  REQUIRE(rows.size() == 48);
  for (const auto& row : rows) {
    CAPTURE(row);
    const bool gap = row.size() > 28 && row.substr(row.size() - 28) == ",,sees the sky through a gap";
    const bool outside = row.size() > 19 && row.substr(row.size() - 19) == ",,outside the rooms";
    CHECK((gap || outside));
  }
  const auto strict = runDayflux({"solve", scene, "--grid", "0.8:0.5", "--out",
                                  (dir.path() / "s").string(), "--strict", "--quiet"});
  CHECK(strict.status == 2);
  CHECK(has(strict.err, "a gap to the outside"));
  CHECK(has(strict.err, "(an error with --strict)"));
  CHECK_FALSE(std::filesystem::exists(dir.path() / "s"));
}

TEST_CASE("cli: a reflectance glTF forbids is refused naming the material") {
  TempDir dir("bad-material");
  const auto scene = (dir.path() / "bright.gltf").string();
  writeFile(scene, windowBoxWithRed(1.5));
  const auto r = runDayflux({"check", scene});
  CAPTURE(r.err);
  CHECK(r.status == 2);
  CHECK(has(r.err, scene));
  CHECK(has(r.err, "material 'grey': component 0 is 1.5, above 1"));
  CHECK(has(r.err, "baseColorFactor"));
  CHECK(runDayflux({"solve", scene, "--out", (dir.path() / "o").string(), "--quiet"}).status == 2);
  CHECK_FALSE(std::filesystem::exists(dir.path() / "o"));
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
  // dayflux check refuses the same sky.
  const auto check = runDayflux({"check", kWindowBox, "--sky", "cie:12", "--lat", "52.5", "--lon", "13.4",
                                 "--tz", "1", "--date", "2026-12-21", "--time", "23:00", "--quiet"});
  CHECK(check.status == 2);
  CHECK(has(check.err, "not above the horizon"));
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
  CHECK(has(warned.err, "warning: 1 sensor(s) far from the model"));
  CHECK_FALSE(has(warned.out, "warning"));
  const auto strict = runDayflux({"check", kWindowBox, "--sensors", pts, "--strict", "--quiet"});
  CHECK(strict.status == 2);
  // solve says the same on stderr, and --strict makes it an error there too.
  const auto solved = runDayflux({"solve", kWindowBox, "--sensors", pts, "--out",
                                  (dir.path() / "o").string(), "--quiet", "--no-images"});
  CHECK(solved.status == 0);
  CHECK(has(solved.err, "warning: 1 sensor(s) far from the model"));
  const auto refused = runDayflux({"solve", kWindowBox, "--sensors", pts, "--strict", "--out",
                                   (dir.path() / "s").string(), "--quiet"});
  CHECK(refused.status == 2);
  CHECK(has(refused.err, "(an error with --strict)"));
}

TEST_CASE("cli: dayflux check finds no problem in any bundled example") {
  size_t scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(DAYFLUX_EXAMPLES)) {
    if (entry.path().extension() != ".gltf" && entry.path().extension() != ".glb") continue;
    // The README's work plane: 0.85 m, every 0.5 m.
    const auto r = runDayflux({"check", entry.path().string(), "--grid", "0.85:0.5", "--strict", "--quiet"});
    CAPTURE(entry.path().string());
    CAPTURE(r.out);
    CAPTURE(r.err);
    CHECK(r.status == 0);
    CHECK(has(r.out, "no problems found"));
    CHECK_FALSE(has(r.out, "warning"));
    CHECK_FALSE(has(r.err, "warning"));
    ++scenes;
  }
  CHECK(scenes >= 3);
}
