#include "cmd/check_command.h"

#include <cstdio>

namespace dayflux::cli {

int runCheckCommand(const CheckCommand& command) {
  Progress progress(command.quiet);
  const CheckResult result = runCheck(command.request, progress);
  // The report is the command's result, so it goes to stdout whatever --quiet says.
  for (const auto& line : result.lines) std::printf("%s\n", line.c_str());
  std::fflush(stdout);
  return result.exitStatus(command.request.strict);
}

}  // namespace dayflux::cli
