// README.md's note on bad input, from the outside: every kind of bad input gets one line on
// stderr that names the file or option, exit status 2, and no result files.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>

#include "cli_support.h"
#include "support.h"

using dayflux::test::runDayflux;
using dayflux::test::TempDir;
using dayflux::test::writeFile;
namespace fs = std::filesystem;

namespace {
const std::string kBox = std::string(DAYFLUX_TEST_DATA) + "/scenes/lit-box.gltf";
const std::string kExteriorOnly = std::string(DAYFLUX_TEST_DATA) + "/scenes/exterior-only.gltf";

// Runs a solve expected to be refused; checks the refusal's form and that nothing was written.
void expectRefused(std::vector<std::string> args, const std::string& must_mention) {
  TempDir out("refused");
  args.insert(args.begin(), "solve");
  args.push_back("--out");
  args.push_back(out.path().string());
  args.push_back("--quiet");
  const auto r = runDayflux(args);
  CAPTURE(r.err);
  CHECK(r.status == 2);
  CHECK(r.err.find(must_mention) != std::string::npos);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK(r.err.rfind("dayflux: ", 0) == 0);
  CHECK(fs::is_empty(out.path()));
}
}  // namespace

TEST_CASE("cli: a missing scene file is named") {
  expectRefused({"/nonexistent/room.gltf", "--sky", "none"}, "/nonexistent/room.gltf");
}

TEST_CASE("cli: a malformed glTF is named") {
  expectRefused({std::string(DAYFLUX_TEST_DATA) + "/gltf/malformed_json.gltf", "--sky", "none"},
                "malformed_json.gltf");
}

TEST_CASE("cli: an unknown option is named") {
  expectRefused({kBox, "--sky", "none", "--frobnicate", "3"}, "--frobnicate");
}

TEST_CASE("cli: an unknown sky is named") {
  expectRefused({kBox, "--sky", "cie:16"}, "--sky");
}

TEST_CASE("cli: values out of range are named with the option") {
  expectRefused({kBox, "--sky", "none", "--ground-reflectance", "1.5"}, "--ground-reflectance");
  expectRefused({kBox, "--sky", "none", "--hemicube", "7"}, "--hemicube");
  expectRefused({kBox, "--sky", "none", "--element-size", "-1"}, "--element-size");
  expectRefused({kBox, "--sky", "none", "--element-size", "nan"}, "--element-size");
  expectRefused({kBox, "--sky", "none", "--grid", "0.85"}, "--grid");
  expectRefused({kBox, "--lat", "95", "--lon", "0", "--tz", "0", "--date", "2024-06-21",
                 "--time", "12:00", "--sky", "cie:12"},
                "--lat");
}

TEST_CASE("cli: a daylight sky needs a transition surface and an interior") {
  expectRefused({kBox, "--sky", "cie-overcast"}, "lit-box.gltf");
  expectRefused({kExteriorOnly, "--sky", "cie-overcast"}, "exterior-only.gltf");
}

TEST_CASE("cli: a bad sensor file is named with its line") {
  TempDir dir("pts");
  const auto pts = (dir.path() / "points.pts").string();
  writeFile(pts, "# two good, one bad\n1 1 1 0 1 0\n\n1 0.8 1 0 1 x\n");
  expectRefused({kBox, "--sky", "none", "--sensors", pts}, pts + ": line 4");
  writeFile(pts, "1 1 1 0 0 0\n");
  expectRefused({kBox, "--sky", "none", "--sensors", pts}, "line 1");
  writeFile(pts, "1 1 1 0 1\n");
  expectRefused({kBox, "--sky", "none", "--sensors", pts}, "line 1");
  writeFile(pts, "");
  expectRefused({kBox, "--sky", "none", "--sensors", pts}, pts);
  expectRefused({kBox, "--sky", "none", "--sensors", "/nonexistent.pts"}, "/nonexistent.pts");
}

TEST_CASE("cli: no --out is refused before any work") {
  const auto r = runDayflux({"solve", kBox, "--sky", "none"});
  CHECK(r.status == 2);
  CHECK(r.err.find("--out") != std::string::npos);
}

TEST_CASE("cli: --help and --version exit 0") {
  const auto help = runDayflux({"--help"});
  CHECK(help.status == 0);
  CHECK(help.out.find("--sky") != std::string::npos);
  const auto version = runDayflux({"--version"});
  CHECK(version.status == 0);
  CHECK(version.out.rfind("dayflux ", 0) == 0);
}
