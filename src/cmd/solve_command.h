#pragma once
#include "cmd/options.h"

namespace dayflux::cli {

// Runs the solve and writes the result files; returns the exit status.
int runSolveCommand(const SolveCommand& command);

}  // namespace dayflux::cli
