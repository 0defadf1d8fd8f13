#pragma once
#include "cmd/options.h"

namespace dayflux::cli {

// Runs `dayflux check`: the report on stdout; returns the exit status (2 for a model with
// errors, or with warnings under --strict).
int runCheckCommand(const CheckCommand& command);

}  // namespace dayflux::cli
