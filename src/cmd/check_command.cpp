#include "cmd/check_command.h"

#include <cstdio>

namespace dayflux::cli {

int runCheckCommand(const CheckCommand& command) {
  Progress progress(command.quiet);
  const CheckResult result = runCheck(command.request, progress);
  // The report is the command's result, so it goes to stdout whatever --quiet says; its warnings
  // go to stderr, as every command's do.
  for (const auto& line : result.lines) {
    const bool problem = line.rfind("warning: ", 0) == 0;
    std::fprintf(problem ? stderr : stdout, "%s\n", line.c_str());
  }
  std::fflush(stdout);
  std::fflush(stderr);
  return result.exitStatus(command.request.strict);
}

}  // namespace dayflux::cli
