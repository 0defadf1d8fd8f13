#pragma once
// What the fuzzers share: the oracle beyond "no crash". An InputError must be one line
// (README.md's note on bad input); anything a fuzzer finds wrong with a result aborts, so
// libFuzzer keeps the input.
// Exceptions other than InputError are not caught anywhere: they escape LLVMFuzzerTestOneInput,
// std::terminate aborts, and libFuzzer reports the input as a crash.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <glm/glm.hpp>

namespace dayflux::fuzz {

[[noreturn]] inline void fail(const std::string& what, const std::string& detail) {
  std::fprintf(stderr, "\n==dayflux-fuzz== %s\n  %s\n", what.c_str(), detail.c_str());
  std::fflush(stderr);
  std::abort();
}

inline void expect(bool ok, const std::string& what, const std::string& detail = "") {
  if (!ok) fail(what, detail);
}

// A message the user sees: one line (no byte of `line_breaks` in it), and, where given,
// starting with the name of the file. Text read from files must not break the line with '\r'
// either; command-line arguments are the user's own and are quoted as typed.
inline void expectCleanMessage(const std::string& message, const std::string& starts_with = "",
                               const char* line_breaks = "\n\r") {
  expect(!message.empty(), "empty InputError message");
  expect(message.find_first_of(line_breaks) == std::string::npos,
         "InputError message is not one line", message);
  if (!starts_with.empty()) {
    expect(message.rfind(starts_with + ":", 0) == 0, "InputError message does not start with '" +
                                                         starts_with + ":'", message);
  }
}

inline bool finite(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace dayflux::fuzz
