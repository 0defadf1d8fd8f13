// Regression tests for inputs that crash, hang, exhaust memory, throw something other than
// InputError or give a message that is not one clean line: what the fuzzers (fuzz/,
// scripts/fuzz.sh) find, and what was found while writing them.
//
// How a finding becomes a test:
//  1. Minimise it: build-fuzz/fuzz/fuzz_<target> -minimize_crash=1 -max_total_time=120
//     -exact_artifact_path=min.bin crash-<sha>; or, where that stays unreadable, write a clean
//     file of the same shape by hand and check that it still fails the fuzzer.
//  2. Keep it as tests/data/regressions/<what-it-caught>.<ext> (.gltf, .glb, .pts, .args: one
//     argument a line, as fuzz_options reads them), named after the bug, not the hash.
//  3. Add a TEST_CASE named after the same bug that feeds the file to the same entry point and
//     checks the outcome the interface promises: for malformed input, an InputError of one line
//     that names the file.
//  4. Copy the file into fuzz/corpus/<target>/ too, so the fuzzer starts from it.
#include <doctest/doctest.h>

#include <fstream>
#include <string>
#include <vector>

#include "cmd/options.h"
#include "core/error.h"
#include "io/pts.h"
#include "scene/gltf_loader.h"

using namespace dayflux;

namespace {

const std::string kRegressions = std::string(DAYFLUX_TEST_DATA) + "/regressions/";

// The message of the InputError that `load` throws; fails the test if it throws anything else or
// nothing, or if the message is not one line that starts with `file`.
template <class F>
std::string cleanInputError(const std::string& file, F&& load) {
  std::string message;
  try {
    load();
    FAIL("no InputError for " << file);
  } catch (const InputError& e) {
    message = e.what();
  }
  CHECK(message.find_first_of("\r\n") == std::string::npos);
  CHECK(message.rfind(file + ":", 0) == 0);
  return message;
}

}  // namespace

// --- glTF: work not bounded by LoadOptions::max_triangles -------------------------------------
// Found reading the loader while writing fuzz_gltf (the fuzzer's inputs are too short to reach
// it). An accessor without a bufferView is zeros of any count up to 3 x max_triangles + 2, for a
// few bytes of JSON, and each primitive (~30 bytes) and node (~10 bytes) that used it was paid
// for in full: with the command line's default limit, a 269-byte file of three primitives on one
// such accessor took 6.4 GB and a minute before failing with "no triangles", and each further
// primitive added 1.6 GB (the kernel's OOM killer ends it long before the message). These files
// are the same shapes at a limit of 1000 triangles: before the fix each loaded in full and failed
// with "the scene has no triangles"; now the limit stops them before the work.

namespace {

LoadOptions smallLimit() {
  LoadOptions o;
  o.max_triangles = 1000;
  return o;
}

}  // namespace

TEST_CASE("regression: POSITION accessors without data exhaust memory (each read in full)") {
  const std::string file = kRegressions + "position-accessors-without-data-exhaust-memory.gltf";
  const std::string e = cleanInputError(file, [&] { loadGltf(file, smallLimit()); });
  CHECK_MESSAGE(e.find("accessors[1] (POSITION of meshes[0].primitives[1])") != std::string::npos,
                e);
  CHECK_MESSAGE(e.find("max_triangles") != std::string::npos, e);
}

TEST_CASE("regression: primitives sharing a POSITION accessor exhaust memory (copied per primitive)") {
  const std::string file =
      kRegressions + "shared-position-accessor-primitives-exhaust-memory.gltf";
  const std::string e = cleanInputError(file, [&] { loadGltf(file, smallLimit()); });
  CHECK_MESSAGE(e.find("more than 1000 triangles") != std::string::npos, e);
  CHECK_MESSAGE(e.find("max_triangles") != std::string::npos, e);
  // Below the limit the shared accessor is read once and the file fails only for what it is.
  LoadOptions roomy;
  roomy.max_triangles = 8000;
  const std::string e2 = cleanInputError(file, [&] { loadGltf(file, roomy); });
  CHECK_MESSAGE(e2.find("no triangles") != std::string::npos, e2);
}

TEST_CASE("regression: degenerate triangles instanced by many nodes are unbounded work") {
  const std::string file = kRegressions + "degenerate-instances-unbounded-work.gltf";
  const std::string e = cleanInputError(file, [&] { loadGltf(file, smallLimit()); });
  CHECK_MESSAGE(e.find("counting degenerate ones") != std::string::npos, e);
  CHECK_MESSAGE(e.find("max_triangles") != std::string::npos, e);
}

// --- glTF: a PNG texture whose IDAT chunk declares 2 GiB --------------------------------------
// Found by fuzz_gltf's heap budget: a 76-byte PNG (a 2 x 2 image, so peekImageSize lets it
// through) whose IDAT length field says 2^31 - 64 made stb_image (Debian's, v2.27) realloc its
// data buffer to that length before it read the chunk and found the data missing (3 s a load
// under ASan). The loader now walks the PNG's chunks and refuses one that runs past the end of
// the image bytes before stb sees them: the file loads, the texture is ignored with one warning
// that says why, the base colour factor remains.
TEST_CASE("regression: a PNG IDAT length past the end is refused before stb reserves 2 GiB") {
  const std::string file = kRegressions + "png-idat-length-past-end-allocates-2gb.gltf";
  const Scene s = loadGltf(file);
  REQUIRE(s.surfaces.size() == 1);
  const Material& m = s.materials[size_t(s.surfaces[0].material)];
  CHECK(m.reflectance.x == doctest::Approx(0.5).scale(0));
  CHECK(m.reflectance.y == doctest::Approx(0.5).scale(0));
  CHECK(m.reflectance.z == doctest::Approx(0.5).scale(0));
  int warned = 0;
  for (const std::string& w : s.warnings) {
    CHECK(w.find('\n') == std::string::npos);
    if (w.find("images[0]") != std::string::npos && w.find("runs past the end") != std::string::npos) {
      ++warned;
    }
  }
  CHECK(warned == 1);
}

// --- a direction whose length overflows -------------------------------------------------------
// Found by fuzz_options in CI's first fuzzing run: --view 0,1,0:1,-0.2,01e308:90 was accepted,
// and its direction divided by its length, which overflows to infinity, became (0, -0, 0), a
// camera looking nowhere. The .pts reader had the same division and called such a direction
// "zero". Both now scale a direction by its largest component before normalising it
// (unitDirection), so it is the unit vector it means: here straight along +z.
namespace {
std::vector<std::string> argumentsFile(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> args;
  for (std::string line; std::getline(in, line);) args.push_back(line);
  return args;
}
}  // namespace

TEST_CASE("regression: a --view direction whose length overflows is the unit vector it means") {
  const auto parsed = cli::parseArguments(argumentsFile(kRegressions + "view-direction-length-overflows.args"));
  REQUIRE(parsed.solve.views.size() == 1);
  const glm::dvec3 d = parsed.solve.views[0].direction;
  CHECK(d.x == doctest::Approx(0).epsilon(1e-12));
  CHECK(d.y == doctest::Approx(0).epsilon(1e-12));
  CHECK(d.z == doctest::Approx(1).epsilon(1e-12).scale(0));
}

TEST_CASE("regression: a .pts direction whose length overflows is the unit vector it means") {
  const auto sensors = readPts(kRegressions + "pts-direction-length-overflows.pts");
  REQUIRE(sensors.size() == 1);
  CHECK(sensors[0].direction.x == doctest::Approx(0).epsilon(1e-12));
  CHECK(sensors[0].direction.y == doctest::Approx(0).epsilon(1e-12));
  CHECK(sensors[0].direction.z == doctest::Approx(1).epsilon(1e-12).scale(0));
}
