#pragma once
#include <optional>
#include <string>
#include <vector>

#include "cmd/estimate.h"
#include "cmd/options.h"

namespace dayflux::cli {

// Runs the solve and writes the result files; returns the exit status.
int runSolveCommand(const SolveCommand& command);

// Shared by the commands: the one-line forecast of a long run (through `progress`, so --quiet
// silences it with the rest of the progress), and the warnings, always on stderr.
void announceLongRun(const std::optional<RunEstimate>& estimate, Progress& progress);
void printWarnings(const std::vector<std::string>& warnings);

}  // namespace dayflux::cli
