// The tests' main: doctest's own, plus `--gl=NAME`, which picks the GL back-end a GL test binary
// runs on (the same as DAYFLUX_GL=NAME), so `dayflux_gl_tests --gl=egl` runs the whole suite in
// one process on one back-end.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <cstdlib>
#include <cstring>

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--gl=", 5) == 0) setenv("DAYFLUX_GL", argv[i] + 5, 1);
  }
  doctest::Context context(argc, argv);
  return context.run();
}
