// Regression tests for inputs the fuzzers (fuzz/, scripts/fuzz.sh) found to crash, hang, throw
// something other than InputError or give a message that is not one clean line.
//
// How a finding becomes a test:
//  1. Minimise it: build-fuzz/fuzz/fuzz_<target> -minimize_crash=1 -runs=100000
//     -exact_artifact_path=min.bin crash-<sha>.
//  2. Keep it as tests/data/regressions/<what-it-caught>.<ext> (.gltf, .glb, .pts, .args: one
//     argument a line, as fuzz_options reads them), named after the bug, not the hash.
//  3. Add a TEST_CASE named after the same bug that feeds the file to the same entry point and
//     checks the outcome the interface promises: for malformed input, an InputError of one line
//     that names the file.
//  4. Copy the file into fuzz/corpus/<target>/ too, so the fuzzer starts from it.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "cmd/options.h"
#include "core/error.h"
#include "io/pts.h"
#include "scene/gltf_loader.h"

using namespace dayflux;

namespace {

[[maybe_unused]] const std::string kRegressions = std::string(DAYFLUX_TEST_DATA) + "/regressions/";

// The message of the InputError that `load` throws; fails the test if it throws anything else or
// nothing, or if the message is not one line that starts with `file`.
template <class F>
[[maybe_unused]] std::string cleanInputError(const std::string& file, F&& load) {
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

// (No fuzzer finding so far: test cases go here, one per bug.)
