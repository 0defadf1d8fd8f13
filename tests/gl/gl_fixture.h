#pragma once
// GL tests run once per back-end: ctest passes --gl=osmesa or --gl=egl (DAYFLUX_GL). A back-end
// that cannot make a context here ends the test with status 77, which ctest reports as skipped,
// unless DAYFLUX_GL_REQUIRED=1 (CI sets it): then it is a failure, so a machine that has lost a
// back-end cannot pass by skipping.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include "core/error.h"
#include "gl/context.h"

namespace dayflux::test {

inline gl::Backend testBackend() {
  const char* env = std::getenv("DAYFLUX_GL");
  return gl::parseBackend(env ? env : "auto", "DAYFLUX_GL");
}

inline bool backendRequired() {
  const char* env = std::getenv("DAYFLUX_GL_REQUIRED");
  return env && std::strcmp(env, "0") != 0 && *env != '\0';
}

// Makes a context on the back-end under test, or ends the test as described above.
inline std::unique_ptr<gl::Context> makeTestContext() {
  try {
    return gl::createOffscreenContext(testBackend());
  } catch (const InternalError& e) {
    const bool required = backendRequired();
    std::fprintf(stderr, "%s: %s\n", required ? "FAILED, the back-end is required" : "skipping",
                 e.what());
    std::fflush(stderr);
    std::_Exit(required ? 1 : 77);
  }
}

// The process-wide context of this test binary on the back-end under test.
inline gl::Context& testContext() {
  static std::unique_ptr<gl::Context> context = makeTestContext();
  context->makeCurrent();
  return *context;
}

}  // namespace dayflux::test
