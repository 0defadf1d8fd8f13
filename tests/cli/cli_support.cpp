#include "cli_support.h"

namespace dayflux::test {

RunResult runDayflux(const std::vector<std::string>& args) { return runProgram(DAYFLUX_EXE, args); }

}  // namespace dayflux::test
