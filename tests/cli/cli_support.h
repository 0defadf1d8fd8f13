#pragma once
// Runs the dayflux binary as a user would and collects what it says.
#include <string>
#include <vector>

namespace dayflux::test {

struct RunResult {
  int status = -1;  // exit status
  std::string out, err;
};

// Runs DAYFLUX_EXE with `args` (no shell involved in the arguments themselves).
RunResult runDayflux(const std::vector<std::string>& args);

}  // namespace dayflux::test
