#pragma once
// Runs the dayflux binary as a user would and collects what it says.
#include <string>
#include <vector>

#include "support.h"

namespace dayflux::test {

using RunResult = ProgramRun;

// Runs DAYFLUX_EXE with `args` (no shell involved in the arguments themselves).
RunResult runDayflux(const std::vector<std::string>& args);

}  // namespace dayflux::test
