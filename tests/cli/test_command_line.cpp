// The command line people expect: usage when nothing is asked, per-command help with units and
// defaults, --option=value, suggestions for a mistyped option, warnings on stderr even when
// quiet, and an --out folder that never holds a failed run's debris or an earlier run's stale
// files. Most cases run the binary; the parser is also called directly where that is cheaper.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "cli_support.h"
#include "cmd/estimate.h"
#include "cmd/options.h"
#include "core/error.h"
#include "support.h"

using dayflux::test::readFile;
using dayflux::test::runDayflux;
using dayflux::test::TempDir;
using dayflux::test::writeFile;
namespace fs = std::filesystem;
namespace cli = dayflux::cli;

namespace {
const std::string kBox = std::string(DAYFLUX_TEST_DATA) + "/scenes/lit-box.gltf";
const std::string kWindowBox = std::string(DAYFLUX_TEST_DATA) + "/scenes/window-box.gltf";
const std::string kOffice = std::string(DAYFLUX_EXAMPLES) + "/office.gltf";

size_t lines(const std::string& s) { return size_t(std::count(s.begin(), s.end(), '\n')); }

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The InputError message parseArguments throws for `args`; fails the test if it accepts them.
std::string refusal(const std::vector<std::string>& args) {
  try {
    cli::parseArguments(args);
  } catch (const dayflux::InputError& e) {
    return e.what();
  }
  FAIL("accepted");
  return "";
}

bool anyViewFile(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().rfind("view-", 0) == 0) return true;
  }
  return false;
}
}  // namespace

TEST_CASE("cli: dayflux alone prints the usage on stderr and exits 2") {
  const auto r = runDayflux({});
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  CHECK(has(r.err, "usage:"));
  CHECK(has(r.err, "dayflux solve"));
  CHECK(has(r.err, "dayflux check"));
}

TEST_CASE("cli: dayflux --help is the overview of the commands") {
  const auto r = runDayflux({"--help"});
  CHECK(r.status == 0);
  for (const char* c : {"solve", "annual", "check", "COMMAND --help"}) {
    CAPTURE(c);
    CHECK(has(r.out, c));
  }
  CHECK(runDayflux({"help", "annual"}).out == runDayflux({"annual", "--help"}).out);
}

TEST_CASE("cli: dayflux solve --help lists solve's options only, grouped, with units and defaults") {
  const auto r = runDayflux({"solve", "--help"});
  CHECK(r.status == 0);
  CHECK(r.err.empty());
  for (const char* s : {"sky and sun:", "sensors:", "accuracy and speed:", "output:", "--sky SPEC",
                        "--grid H:S", "--units mm|cm|m|in|ft", "--up y|z", "--sensors-up y|z", "--strict",
                        "--no-exact-view", "--out DIR", "--view", "(default 256)", "(default 0.2)",
                        "metres"}) {
    CAPTURE(s);
    CHECK(has(r.out, s));
  }
  for (const char* s : {"--epw", "--occupancy", "--hourly", "--ase-rule"}) {
    CAPTURE(s);
    CHECK_FALSE(has(r.out, s));
  }
  // The groups come in the order of the old single help page.
  CHECK(r.out.find("sky and sun:") < r.out.find("sensors:"));
  CHECK(r.out.find("sensors:") < r.out.find("accuracy and speed:"));
  CHECK(r.out.find("accuracy and speed:") < r.out.find("output:"));
  // The --out policy is stated where --out is described.
  CHECK(has(r.out, "summary.json"));
  CHECK(has(r.out, "refused"));

  const auto annual = runDayflux({"annual", "--help"});
  CHECK(annual.status == 0);
  CHECK(has(annual.out, "--epw FILE"));
  CHECK_FALSE(has(annual.out, "--sky "));
  CHECK_FALSE(has(annual.out, "--shade GROUP"));  // solve's: annual operates the shades itself
  CHECK(has(annual.out, "--view"));                // annual judges views for glare every hour
  CHECK(has(annual.out, "--glare-fisheye PIXELS"));
  CHECK(has(annual.out, "--threads N"));

  const auto check = runDayflux({"check", "-h"});
  CHECK(check.status == 0);
  CHECK(has(check.out, "--grid H:S"));
  CHECK(has(check.out, "--sky SPEC"));
  CHECK(has(check.out, "--strict"));
  CHECK_FALSE(has(check.out, "--out"));
  CHECK_FALSE(has(check.out, "--epw"));
}

TEST_CASE("cli: --option=value is --option value") {
  const std::vector<std::pair<std::string, std::string>> options = {
      {"--grid", "0.8:0.5"}, {"--sky", "cie:7"}, {"--north", "-30"}, {"--element-size", "0.2"},
      {"--hemicube", "128"}, {"--units", "mm"}, {"--up", "z"}, {"--sensors-up", "z"},
      {"--view", "1,1,1:0,-1,0:60"}};
  for (const auto& [name, value] : options) {
    CAPTURE(name);
    const auto spaced = cli::parseArguments({"solve", kBox, name, value, "--out", "o"});
    const auto joined = cli::parseArguments({"solve", kBox, name + "=" + value, "--out", "o"});
    CHECK(spaced.solve.request.daylight.sky == joined.solve.request.daylight.sky);
    CHECK(spaced.solve.request.north == joined.solve.request.north);
    CHECK(spaced.solve.request.mesh.element_size == joined.solve.request.mesh.element_size);
    CHECK(spaced.solve.request.solver.hemicube == joined.solve.request.solver.hemicube);
    CHECK(spaced.solve.request.units_to_metres == joined.solve.request.units_to_metres);
    CHECK(spaced.solve.request.up_axis == joined.solve.request.up_axis);
    CHECK(spaced.solve.request.sensors_up_axis == joined.solve.request.sensors_up_axis);
    CHECK(spaced.solve.views.size() == joined.solve.views.size());
    REQUIRE(spaced.solve.request.grid.has_value() == joined.solve.request.grid.has_value());
    if (spaced.solve.request.grid) CHECK(spaced.solve.request.grid->spacing == joined.solve.request.grid->spacing);
  }
  CHECK(cli::parseArguments({"solve", kBox, "--out=a=b"}).solve.out_dir == "a=b");

  TempDir out("equals");
  const auto spaced = runDayflux({"solve", kBox, "--sky", "none", "--grid", "0.8:0.5", "--no-images",
                                  "--out", (out.path() / "spaced").string(), "--quiet"});
  const auto joined = runDayflux({"solve", kBox, "--sky=none", "--grid=0.8:0.5", "--no-images",
                                  "--out=" + (out.path() / "joined").string(), "--quiet"});
  CAPTURE(joined.err);
  REQUIRE(spaced.status == 0);
  REQUIRE(joined.status == 0);
  CHECK(readFile(out.path() / "spaced" / "sensors.csv") == readFile(out.path() / "joined" / "sensors.csv"));
}

TEST_CASE("cli: the new options fill the request") {
  const auto p = cli::parseArguments({"solve", kBox, "--units", "in", "--up", "z", "--sensors-up", "z",
                                      "--strict", "--no-exact-view", "--out", "o"});
  CHECK(p.action == cli::Action::Solve);
  CHECK(p.solve.request.units_to_metres == 0.0254);
  CHECK(p.solve.request.up_axis == 'z');
  CHECK(p.solve.request.sensors_up_axis == 'z');
  CHECK(p.solve.request.strict);
  CHECK_FALSE(p.solve.request.sensor_exact);
  const std::pair<const char*, double> units[] = {{"mm", 0.001}, {"cm", 0.01}, {"m", 1}, {"in", 0.0254}, {"ft", 0.3048}};
  for (const auto& [u, metres] : units) {
    CAPTURE(u);
    CHECK(cli::parseArguments({"check", kBox, "--units", u}).check.request.units_to_metres == metres);
  }
  CHECK(has(refusal({"solve", kBox, "--units", "km", "--out", "o"}), "option --units"));
  CHECK(has(refusal({"solve", kBox, "--up", "x", "--out", "o"}), "option --up"));

  const auto a = cli::parseArguments({"annual", kBox, "--epw", "w.epw", "--grid", "0.8:0.5", "--units", "cm",
                                      "--up", "z", "--strict", "--out", "o"});
  CHECK(a.action == cli::Action::Annual);
  CHECK(a.annual.request.solve.units_to_metres == 0.01);
  CHECK(a.annual.request.solve.up_axis == 'z');
  CHECK(a.annual.request.solve.strict);

  const auto c = cli::parseArguments({"check", kBox, "--grid", "0.8:0.5", "--sky", "cie:12", "--element-size",
                                      "0.2", "--strict", "--quiet"});
  CHECK(c.action == cli::Action::Check);
  CHECK(c.check.request.scene_path == kBox);
  CHECK(c.check.request.grid.has_value());
  CHECK(c.check.request.daylight.sky == "cie:12");
  CHECK(c.check.request.mesh.element_size == 0.2);
  CHECK(c.check.request.strict);
  CHECK(c.check.quiet);
  CHECK(has(refusal({"check", kBox, "--out", "o"}), "option --out: is for dayflux solve and annual"));

  // --threads: how many GL workers draw; 0 is the machine's choice.
  CHECK(cli::parseArguments({"solve", kBox, "--out", "o"}).solve.request.threads == 0);
  CHECK(cli::parseArguments({"solve", kBox, "--threads", "3", "--out", "o"}).solve.request.threads == 3);
  CHECK(cli::parseArguments({"annual", kBox, "--epw", "w", "--threads", "1", "--out", "o"}).annual.request.solve.threads == 1);
  for (const char* bad : {"-1", "65", "two"}) {
    CAPTURE(bad);
    CHECK(has(refusal({"solve", kBox, "--threads", bad, "--out", "o"}), "option --threads"));
  }
}

TEST_CASE("cli: a mistyped option is named with the nearest known one") {
  const auto r = runDayflux({"solve", kBox, "--gird", "0.8:0.5", "--out", "unused", "--quiet"});
  CHECK(r.status == 2);
  CHECK(lines(r.err) == 1);
  CHECK(r.err.rfind("dayflux: option --gird: ", 0) == 0);
  CHECK(has(r.err, "did you mean --grid?"));
  CHECK_FALSE(fs::exists("unused"));

  CHECK(has(refusal({"solve", kBox, "--gird=0.8:0.5", "--out", "o"}), "did you mean --grid?"));
  CHECK(has(refusal({"solve", kBox, "--hemicub", "64", "--out", "o"}), "did you mean --hemicube?"));
  CHECK(has(refusal({"solve", kBox, "--element", "0.2", "--out", "o"}), "did you mean --element-size?"));
  CHECK(has(refusal({"annual", kBox, "--epv", "w.epw", "--out", "o"}), "did you mean --epw?"));
  // Nothing near: no suggestion, still the option and where to look.
  const std::string far = refusal({"solve", kBox, "--frobnicate", "3", "--out", "o"});
  CHECK(far == "option --frobnicate: unknown option for dayflux solve (see dayflux solve --help)");
  // An option of another command says which.
  CHECK(has(refusal({"annual", kBox, "--epw", "w", "--sky", "cie:12", "--out", "o"}), "option --sky: is for dayflux solve"));
  CHECK(has(refusal({"solve", kBox, "--hourly", "--out", "o"}), "option --hourly: is for dayflux annual"));
  CHECK(has(refusal({"solv", kBox}), "did you mean solve?"));
  CHECK(cli::editDistance("--gird", "--grid") == 1);
  CHECK(cli::editDistance("", "abc") == 3);
  CHECK(cli::editDistance("--tolerance", "--tolerance") == 0);
}

TEST_CASE("cli: malformed command lines are one line naming the option") {
  CHECK(refusal({"solve", kBox, "--sky"}) == "option --sky: needs a value");
  CHECK(refusal({"solve", kBox, "--sky", "none", "--sky", "none", "--out", "o"}) == "option --sky: given twice");
  CHECK(refusal({"solve", kBox, "--quiet=maybe", "--out", "o"}) == "option --quiet: takes no value");
  CHECK(has(refusal({"--quiet", "solve", kBox, "--out", "o"}), "option --quiet: options follow the command"));
  CHECK(has(refusal({"solve", kBox, kBox, "--out", "o"}), "only one scene file"));
  CHECK(has(refusal({"solve", "--out", "o"}), "no scene file given"));
  CHECK(has(refusal({"check"}), "no scene file given"));
}

TEST_CASE("cli: a failed run leaves no --out folder it created") {
  TempDir dir("failed");
  const fs::path out = dir.path() / "new" / "result";
  // Refused once the scene is loaded: a daylight sky in a box without a window.
  auto r = runDayflux({"solve", kBox, "--sky", "cie-overcast", "--grid", "0.8:0.5", "--out", out.string(), "--quiet"});
  CAPTURE(r.err);
  CHECK(r.status == 2);
  CHECK(fs::is_empty(dir.path()));
  // A sensor file that cannot be read.
  r = runDayflux({"solve", kBox, "--sky", "none", "--sensors", (dir.path() / "none.pts").string(), "--out",
                  out.string(), "--quiet"});
  CHECK(r.status == 2);
  CHECK(fs::is_empty(dir.path()));
  // A scene that is not one.
  r = runDayflux({"solve", std::string(DAYFLUX_TEST_DATA) + "/gltf/malformed_json.gltf", "--sky", "none", "--out",
                  out.string(), "--quiet"});
  CHECK(r.status == 2);
  CHECK(fs::is_empty(dir.path()));
  // A folder that was there already stays, empty.
  fs::create_directories(out);
  r = runDayflux({"solve", kBox, "--sky", "cie-overcast", "--out", out.string(), "--quiet"});
  CHECK(r.status == 2);
  CHECK(fs::is_directory(out));
  CHECK(fs::is_empty(out));
}

TEST_CASE("cli: a rerun into an earlier result replaces it and leaves no stale file") {
  TempDir dir("rerun");
  const fs::path out = dir.path() / "result";
  auto r = runDayflux({"solve", kBox, "--sky", "none", "--grid", "0.8:0.5", "--view", "1,1,1.9:0,0,-1:70",
                       "--image-width", "64", "--out", out.string(), "--quiet"});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  REQUIRE(fs::exists(out / "view-view-1.png"));
  REQUIRE(fs::exists(out / "grid-isolux.png"));
  writeFile(out / "notes.txt", "the user's own file\n");

  // A failed rerun keeps the earlier result whole.
  r = runDayflux({"solve", kBox, "--sky", "cie-overcast", "--out", out.string(), "--quiet"});
  CHECK(r.status == 2);
  CHECK(fs::exists(out / "view-view-1.png"));
  CHECK(fs::exists(out / "summary.json"));

  r = runDayflux({"solve", kBox, "--sky", "none", "--sensors", (dir.path() / "missing.pts").string(),
                  "--out", out.string(), "--quiet"});
  CHECK(r.status == 2);
  CHECK(fs::exists(out / "summary.json"));

  // Without --view and --grid: no view-* and no grid-* file remains.
  const fs::path pts = dir.path() / "in.pts";
  writeFile(pts, "1 0.8 1 0 1 0\n");
  r = runDayflux({"solve", kBox, "--sky", "none", "--sensors", pts.string(), "--out", out.string(), "--quiet"});
  REQUIRE(r.status == 0);
  CHECK_FALSE(anyViewFile(out));
  CHECK_FALSE(fs::exists(out / "grid-isolux.png"));
  CHECK_FALSE(fs::exists(out / "grid-illuminance.exr"));
  CHECK(fs::exists(out / "sensors.csv"));
  CHECK(fs::exists(out / "mesh.glb"));
  CHECK(readFile(out / "notes.txt") == "the user's own file\n");
  for (const auto& e : fs::directory_iterator(out)) {
    CHECK(e.path().filename().string().find(".partial-") == std::string::npos);
  }
  const auto summary = nlohmann::json::parse(readFile(out / "summary.json"));
  CHECK(summary["sensors"]["all"]["count"] == 1);
}

TEST_CASE("cli: a non-empty folder that is not a dayflux result is refused, untouched") {
  TempDir dir("foreign");
  writeFile(dir.path() / "thesis.tex", "\\documentclass{article}\n");
  const auto r = runDayflux({"solve", kBox, "--sky", "none", "--out", dir.path().string(), "--quiet"});
  CHECK(r.status == 2);
  CHECK(lines(r.err) == 1);
  CHECK(has(r.err, "option --out"));
  CHECK(has(r.err, "summary.json"));
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir.path())) names.push_back(e.path().filename().string());
  CHECK(names == std::vector<std::string>{"thesis.tex"});

  // A summary.json that is not a result's is not taken for one either.
  writeFile(dir.path() / "summary.json", "my notes\n");
  CHECK(runDayflux({"solve", kBox, "--sky", "none", "--out", dir.path().string(), "--quiet"}).status == 2);
  CHECK(readFile(dir.path() / "summary.json") == "my notes\n");
}

TEST_CASE("cli: warnings reach stderr with --quiet, progress does not") {
  TempDir out("warnings");
  // No sky and nothing luminous: the solve warns that everything is dark.
  const auto r = runDayflux({"solve", kWindowBox, "--sky", "none", "--no-images", "--out", out.path().string(),
                             "--quiet"});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  CHECK(has(r.err, "warning: --sky none and no luminous surface"));
  CHECK_FALSE(has(r.err, "meshing"));
  CHECK_FALSE(has(r.err, "done in"));
}

TEST_CASE("cli: dayflux check prints its report and exits 0 for a sound model") {
  const auto r = runDayflux({"check", kWindowBox, "--grid", "0.8:0.5", "--quiet"});
  CAPTURE(r.err);
  CHECK(r.status == 0);
  CHECK(has(r.out, "window"));
  CHECK(has(r.out, "sensors:"));
  CHECK(lines(r.out) >= 2);
  const auto plain = runDayflux({"check", kWindowBox});
  CHECK(plain.status == 0);
  CHECK(plain.out.size() > 0);
}

TEST_CASE("cli: a run of many minutes is forecast, a small one is not") {
  dayflux::SolveRequest request;
  request.scene_path = kOffice;
  request.grid = dayflux::GridSpec{0.85, 0.5};
  const auto normal = cli::estimateSolve(request);
  REQUIRE(normal.has_value());
  CHECK(normal->sensors > 100);
  CHECK(normal->seconds < cli::kAnnounceSeconds);
  request.mesh.element_size = 0.03;
  request.grid = dayflux::GridSpec{0.85, 0.1};
  const auto fine = cli::estimateSolve(request);
  REQUIRE(fine.has_value());
  CHECK(fine->elements > 10 * normal->elements);
  CHECK(fine->seconds > cli::kAnnounceSeconds);
  const std::string line = cli::describeEstimate(*fine);
  CHECK(has(line, "estimate"));
  CHECK(lines(line) == 0);
  request.scene_path = "/nonexistent.gltf";
  CHECK_FALSE(cli::estimateSolve(request).has_value());
}
