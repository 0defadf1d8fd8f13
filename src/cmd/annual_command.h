#pragma once
#include "cmd/options.h"

namespace dayflux::cli {

// Runs `dayflux annual` and writes its results; returns the exit status.
int runAnnualCommand(const AnnualCommand& command);

}  // namespace dayflux::cli
