// Real buildings in: Honeybee models, OBJ + MTL with --materials, Radiance scenes. The same test
// room written in every format (scripts/make_interop_room.py) must give the same readings as its
// Honeybee original; the honeybee-schema sample models must load and solve; each format's
// malformed files must be refused naming the place.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_support.h"
#include "support.h"

using dayflux::test::readFile;
using dayflux::test::runDayflux;
using dayflux::test::TempDir;
using dayflux::test::writeFile;

namespace {

const std::string kData = std::string(DAYFLUX_TEST_DATA);
const std::string kRoom = kData + "/interop/test-room";
const std::string kHoneybee = kData + "/honeybee/";

struct Row {
  double x = 0, y = 0, z = 0, dx = 0, dy = 0, dz = 0, lux = 0;
  std::string status, grid;
};


std::vector<Row> readSensors(const std::filesystem::path& csv, std::string* header = nullptr) {
  std::istringstream in(readFile(csv));
  std::string line;
  std::getline(in, line);
  if (header) *header = line;
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    const auto f = dayflux::test::csvFields(line);
    REQUIRE(f.size() >= 9);
    Row r;
    r.x = std::stod(f[0]);
    r.y = std::stod(f[1]);
    r.z = std::stod(f[2]);
    r.lux = f[6].empty() ? NAN : std::stod(f[6]);
    r.status = f[8];
    r.dx = std::stod(f[3]);
    r.dy = std::stod(f[4]);
    r.dz = std::stod(f[5]);
    if (f.size() > 9) r.grid = f[9];
    rows.push_back(r);
  }
  return rows;
}

// The same settings for every format, so that only the reading of the file differs.
std::vector<Row> solveRoom(const TempDir& dir, const std::string& name, std::vector<std::string> extra) {
  std::vector<std::string> args = {"solve", extra[0], "--grid", "0.8:0.5", "--element-size", "0.25",
                                   "--out", (dir.path() / name).string(), "--quiet"};
  args.insert(args.end(), extra.begin() + 1, extra.end());
  const auto r = runDayflux(args);
  CAPTURE(name);
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  return readSensors(dir.path() / name / "sensors.csv");
}

double worstDeviation(const std::vector<Row>& a, const std::vector<Row>& reference) {
  REQUIRE(a.size() == reference.size());
  double worst = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    // The grid is made from the floors in dayflux's frame: the same points whatever the format.
    CHECK(a[i].x == doctest::Approx(reference[i].x).epsilon(1e-9));
    CHECK(a[i].y == doctest::Approx(reference[i].y).epsilon(1e-9));
    CHECK(a[i].z == doctest::Approx(reference[i].z).epsilon(1e-9));
    REQUIRE(reference[i].lux > 0);
    worst = std::max(worst, std::abs(a[i].lux - reference[i].lux) / reference[i].lux);
  }
  return worst;
}

}  // namespace

TEST_CASE("interop: the test room reads the same as Honeybee, glTF, OBJ + MTL + --materials and .rad") {
  TempDir dir("interop-room");
  const auto honeybee = solveRoom(dir, "hb", {kRoom + ".hbjson"});
  REQUIRE(honeybee.size() == 80);  // 4 x 5 m floor, 0.5 m apart
  // The level is the room's, not a near-zero one where every format would agree: the window
  // (3 m2 of 0.6 glazing) in a 20 m2 floor gives a few per cent of the 10 klx overcast sky.
  double mean = 0;
  for (const Row& r : honeybee) mean += r.lux / double(honeybee.size());
  CHECK(mean > 150);
  CHECK(mean < 800);

  CHECK(worstDeviation(solveRoom(dir, "gltf", {kRoom + ".gltf"}), honeybee) < 0.005);
  // The MTL's floor Kd (0.9), its glass (no transmittance) and the outer skins' role are set by
  // the rules; without them the model has no window at all.
  CHECK(worstDeviation(solveRoom(dir, "obj", {kRoom + ".obj", "--materials", kRoom + "-materials.json"}),
                       honeybee) < 0.005);
  const auto bare = runDayflux({"solve", kRoom + ".obj", "--grid", "0.8:0.5", "--out", (dir.path() / "bare").string(), "--quiet"});
  CHECK(bare.status == 2);  // the MTL's glass is opaque white: no window
  CHECK(bare.err.find("needs a window") != std::string::npos);
  // Radiance surfaces have no front: dayflux makes .rad's opaque surfaces double-sided, and
  // those coincident back faces cost about 0.3 % here (measured: the interior ambient term is
  // spread over them too). A rule saying the file's faces are wound consistently removes them.
  const auto rules = (dir.path() / "single-sided.json").string();
  writeFile(rules, R"({"rules": [{"material": "*", "double_sided": false}]})");
  CHECK(worstDeviation(solveRoom(dir, "rad", {kRoom + ".rad", "--materials", rules}), honeybee) < 0.005);
  CHECK(worstDeviation(solveRoom(dir, "rad-two-sided", {kRoom + ".rad"}), honeybee) < 0.01);

  // dayflux convert: the glTF it writes solves as the model it came from (positions are stored
  // as 32-bit floats, so not to the bit), and says where it came from.
  const auto glb = (dir.path() / "room.glb").string();
  const auto converted = runDayflux({"convert", kRoom + ".hbjson", glb, "--quiet"});
  CAPTURE(converted.err);
  REQUIRE(converted.status == 0);
  CHECK(worstDeviation(solveRoom(dir, "glb", {glb}), honeybee) < 0.005);
  const std::string bytes = readFile(glb);
  CHECK(bytes.find("\"format\":\"Honeybee\"") != std::string::npos);
  CHECK(bytes.find("\"role\":\"window\"") != std::string::npos);
}

TEST_CASE("interop: every honeybee-schema sample model loads, checks and solves") {
  TempDir dir("interop-samples");
  for (const char* name : {"model_complete_patient_room", "model_complete_single_zone_office",
                           "model_radiance_dynamic_states", "model_radiance_grid_views"}) {
    CAPTURE(name);
    const std::string model = kHoneybee + name + ".hbjson";
    const auto check = runDayflux({"check", model, "--quiet"});
    CAPTURE(check.err);
    CHECK(check.status == 0);
    const auto out = dir.path() / name;
    const auto r = runDayflux({"solve", model, "--grid", "0.8:1", "--hemicube", "64", "--sensor-hemicube", "64",
                               "--element-size", "0.5", "--out", out.string(), "--quiet"});
    CAPTURE(r.err);
    REQUIRE(r.status == 0);
    const auto rows = readSensors(out / "sensors.csv");
    REQUIRE(!rows.empty());
    size_t ok = 0;
    for (const Row& row : rows) ok += row.status == "ok" && row.lux > 0;
    // Every room of these samples has a window, so a work-plane point in a room sees daylight.
    CHECK(ok * 10 >= rows.size() * 9);
  }
}

TEST_CASE("interop: a Honeybee model's sensor grids are the sensors, one row per sensor, grid by grid in order") {
  TempDir dir("interop-grids");
  const std::string model = kHoneybee + "model_radiance_grid_views.hbjson";
  const auto r = runDayflux({"solve", model, "--hemicube", "64", "--sensor-hemicube", "64", "--element-size", "0.5",
                             "--out", (dir.path() / "out").string(), "--quiet"});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  std::string header;
  const auto rows = readSensors(dir.path() / "out" / "sensors.csv", &header);
  CHECK(header == "x,y,z,dx,dy,dz,illuminance_lux,daylight_factor_pct,status,grid");
  // The model's grids, read here independently of dayflux: each sensor's pos, Z-up, in order.
  const auto model_json = nlohmann::json::parse(readFile(model));
  const auto& grids = model_json["properties"]["radiance"]["sensor_grids"];
  REQUIRE(grids.size() == 2);
  size_t row = 0;
  for (const auto& g : grids) {
    for (const auto& s : g["sensors"]) {
      REQUIRE(row < rows.size());
      CAPTURE(row);
      CHECK(rows[row].grid == g["identifier"].get<std::string>());
      // dayflux's frame: (x, y, z) Z-up is (x, z, -y).
      CHECK(rows[row].x == doctest::Approx(s["pos"][0].get<double>()));
      CHECK(rows[row].y == doctest::Approx(s["pos"][2].get<double>()));
      CHECK(rows[row].z == doctest::Approx(-s["pos"][1].get<double>()));
      CHECK(rows[row].dx == doctest::Approx(s["dir"][0].get<double>()));
      CHECK(rows[row].dy == doctest::Approx(s["dir"][2].get<double>()));
      CHECK(rows[row].dz == doctest::Approx(-s["dir"][1].get<double>()));
      ++row;
    }
  }
  CHECK(row == rows.size());
  const auto summary = nlohmann::json::parse(readFile(dir.path() / "out" / "summary.json"));
  const auto& per_grid = summary["sensors"]["model_grids"];
  REQUIRE(per_grid.size() == 2);
  CHECK(per_grid[0]["identifier"] == "Tiny_House_Zone");
  CHECK(per_grid[0]["sensors"] == grids[0]["sensors"].size());
  CHECK(per_grid[1]["first_row"] == 200);
  // The houses' own skins are seen by no window: meshed one element per patch, and counted.
  CHECK(summary["elements"]["exterior_surfaces_unseen"].get<int>() > 0);
  // The model's two views are rendered.
  CHECK(std::filesystem::exists(dir.path() / "out" / "view-tiny-house-zone.png"));
  CHECK(std::filesystem::exists(dir.path() / "out" / "view-tiny-garage.png"));
}

TEST_CASE("interop: malformed files of each format are refused naming the file and the place") {
  TempDir dir("interop-bad");
  struct Case {
    const char* name;
    std::string text;
    std::string expected;  // part of the message
  };
  const std::vector<Case> cases = {
      {"bad.hbjson", R"({"type": "Model", "identifier": "m", "rooms": [{"identifier": "r", "faces": [{"identifier": "f", "face_type": "Wall", "geometry": {"type": "Face3D", "boundary": [[0,0,0],[1,0,0],[1,0,"x"]]}}]}]})",
       "rooms[0].faces[0].geometry.boundary[2]"},
      {"truncated.hbjson", "{\"type\": \"Model\",\n \"rooms\": [\n", "line 3"},
      {"units.hbjson", R"({"type": "Model", "identifier": "m", "units": "Furlongs", "rooms": []})", "units"},
      {"bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 nan\nf 1 2 3\n", "line 3"},
      {"index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n", "bad.obj"},
      {"bad.rad", "void plastic grey\n0\n0\n5 0.5 0.5 0.5 0 0\n\ngrey polygon floor\n0\n0\n9 0 0 0 1 0 0\n", "line 6"},
      {"sphere.rad", "void plastic grey\n0\n0\n5 0.5 0.5 0.5 0 0\ngrey sphere ball\n0\n0\n4 0 0 0 1\n", "line 5"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.name);
    const auto path = (dir.path() / c.name).string();
    writeFile(path, c.text);
    const auto r = runDayflux({"solve", path, "--out", (dir.path() / "out").string(), "--quiet"});
    CAPTURE(r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find(path) != std::string::npos);
    // index.obj names its own file; the expectation string is only for the others.
    if (std::string(c.name) != "index.obj") CHECK(r.err.find(c.expected) != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);  // one line
    CHECK(!std::filesystem::exists(dir.path() / "out" / "summary.json"));
  }
}

TEST_CASE("interop: a .rad with a command is refused and runs nothing") {
  TempDir dir("interop-command");
  const auto marker = dir.path() / "marker";
  const auto rad = (dir.path() / "command.rad").string();
  writeFile(rad, "void plastic grey\n0\n0\n5 0.5 0.5 0.5 0 0\n!touch " + marker.string() +
                     "\ngrey polygon floor\n0\n0\n9 0 0 0 1 0 0 0 1 0\n");
  for (const char* command : {"solve", "check", "convert"}) {
    CAPTURE(command);
    std::vector<std::string> args = {command, rad};
    if (std::string(command) == "convert") args.push_back((dir.path() / "out.glb").string());
    if (std::string(command) == "solve") args.insert(args.end(), {"--out", (dir.path() / "out").string()});
    const auto r = runDayflux(args);
    CAPTURE(r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find("line 5") != std::string::npos);
    CHECK(!std::filesystem::exists(marker));
  }
}

TEST_CASE("interop: a file is recognised by what it holds, whatever its extension") {
  TempDir dir("interop-sniff");
  // A Honeybee model named .gltf is read as the Honeybee model it is.
  const auto renamed = (dir.path() / "model.gltf").string();
  writeFile(renamed, readFile(kRoom + ".hbjson"));
  const auto check = runDayflux({"check", renamed, "--quiet"});
  CAPTURE(check.err);
  CHECK(check.status == 0);
  CHECK(check.out.find(" 1 window(s)") != std::string::npos);
  struct Case {
    std::string file, text, expected;
  };
  const std::vector<Case> cases = {
      {"lib.obj", "newmtl grey\nKd 0.5 0.5 0.5\n", "MTL material library"},
      {"rules.gltf", R"({"rules": []})", "--materials rules file"},
      {"points.gltf", "1 0.8 1 0 1 0\n2 0.8 1 0 1 0\n", "sensor file"},
      {"other.json", R"({"hello": 1})", "neither glTF"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.file);
    const auto path = (dir.path() / c.file).string();
    writeFile(path, c.text);
    const auto r = runDayflux({"check", path});
    CAPTURE(r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find(c.expected) != std::string::npos);
  }
}

// Regression: convert wrote "zfar": 0 (tinygltf's "infinite") for every camera, which the glTF
// schema forbids (zfar > 0), and the Khronos validator refused the file.
TEST_CASE("interop: convert_camera_zfar_zero: every converted camera has a far plane past the scene") {
  TempDir dir("interop-zfar");
  const auto glb = (dir.path() / "views.glb").string();
  const auto r = runDayflux({"convert", kHoneybee + "model_radiance_grid_views.hbjson", glb, "--quiet"});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  const std::string bytes = readFile(glb);
  REQUIRE(bytes.size() > 20);
  uint32_t json_length = 0;
  std::memcpy(&json_length, bytes.data() + 12, 4);
  REQUIRE(bytes.compare(16, 4, "JSON") == 0);
  const auto gltf = nlohmann::json::parse(bytes.substr(20, json_length));
  REQUIRE(gltf.contains("cameras"));
  REQUIRE(gltf["cameras"].size() == 2);  // the sample's two perspective views
  // The sample spans x 0..10, y -0.5..10, z 0..3 m and its views stand at (2.5, 5, 1.5) and
  // (7.5, 5, 1.5): the farthest corner from either is sqrt(7.5^2 + 5.5^2 + 1.5^2) = 9.42 m.
  for (const auto& camera : gltf["cameras"]) {
    const auto& p = camera["perspective"];
    CAPTURE(p.dump());
    REQUIRE(p.contains("zfar"));
    CHECK(p["zfar"].get<double>() > p["znear"].get<double>());
    CHECK(p["zfar"].get<double>() > 9.42);
  }
}

TEST_CASE("interop: a Honeybee aperture group of glass states is operable switched glazing, and survives convert") {
  TempDir dir("interop-aperture-group");
  const std::string model = kHoneybee + "model_radiance_dynamic_states.hbjson";
  auto solve = [&](const std::string& name, const std::string& file, bool closed, std::string* err = nullptr) {
    std::vector<std::string> args = {"solve", file, "--grid", "0.8:1", "--hemicube", "64", "--sensor-hemicube", "64",
                                     "--element-size", "0.5", "--out", (dir.path() / name).string(), "--quiet"};
    if (closed) args.insert(args.end(), {"--shade", "ElectrochromicWindow=closed"});
    const auto r = runDayflux(args);
    CAPTURE(r.err);
    REQUIRE(r.status == 0);
    if (err) *err = r.err;
    return readSensors(dir.path() / name / "sensors.csv");
  };
  std::string warnings;
  const auto open = solve("open", model, false, &warnings);
  const auto closed = solve("closed", model, true);
  // What the operable group cannot carry is said.
  CHECK(warnings.find("aperture group 'ElectrochromicWindow': 4 states") != std::string::npos);
  CHECK(warnings.find("shade geometry") == std::string::npos);  // its first two states add none
  REQUIRE(open.size() == closed.size());
  size_t darker = 0;
  for (size_t i = 0; i < open.size(); ++i) {
    if (open[i].status != "ok") continue;
    CHECK(closed[i].lux <= open[i].lux * (1 + 1e-9));
    darker += closed[i].lux < 0.9 * open[i].lux;
  }
  CHECK(darker > 0);  // the room behind the group: its second state passes 0.29 of 0.44

  // convert keeps the group's closed glazing: the glTF solved closed equals the model solved closed.
  const auto glb = (dir.path() / "dynamic.glb").string();
  const auto converted = runDayflux({"convert", model, glb, "--quiet"});
  CAPTURE(converted.err);
  REQUIRE(converted.status == 0);
  CHECK(readFile(glb).find("\"closed_glazing\"") != std::string::npos);
  const auto closed_glb = solve("closed-glb", glb, true);
  REQUIRE(closed_glb.size() == closed.size());
  for (size_t i = 0; i < closed.size(); ++i) {
    if (closed[i].status != "ok") continue;
    CHECK(closed_glb[i].lux == doctest::Approx(closed[i].lux).epsilon(0.005));
  }
}
