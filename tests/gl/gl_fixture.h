#pragma once
// GL tests run once per back-end: ctest sets DAYFLUX_GL to osmesa or egl. A back-end that cannot
// make a context here ends the test with status 77, which ctest reports as skipped.
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "core/error.h"
#include "gl/context.h"

namespace dayflux::test {

inline gl::Backend testBackend() {
  const char* env = std::getenv("DAYFLUX_GL");
  return gl::parseBackend(env ? env : "auto", "DAYFLUX_GL");
}

// The process-wide context of this test binary on the back-end under test.
inline gl::Context& testContext() {
  static std::unique_ptr<gl::Context> context = [] {
    try {
      return gl::createOffscreenContext(testBackend());
    } catch (const InternalError& e) {
      std::fprintf(stderr, "skipping: %s\n", e.what());
      std::fflush(stderr);
      std::_Exit(77);
    }
  }();
  context->makeCurrent();
  return *context;
}

}  // namespace dayflux::test
