// dayflux: the command line over the library. Exit status 0 for a complete result, 2 for bad
// input (one line naming the file and what is wrong), 1 for an internal failure.
#include <cstdio>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "cmd/annual_command.h"
#include "cmd/options.h"
#include "cmd/solve_command.h"
#include "core/error.h"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  try {
    const auto parsed = dayflux::cli::parseArguments(args);
    switch (parsed.action) {
      case dayflux::cli::Action::Help:
        std::fputs(dayflux::cli::helpText().c_str(), stdout);
        return 0;
      case dayflux::cli::Action::Version:
        std::printf("dayflux %s\n", DAYFLUX_VERSION);
        return 0;
      case dayflux::cli::Action::Solve:
        return dayflux::cli::runSolveCommand(parsed.solve);
      case dayflux::cli::Action::Annual:
        return dayflux::cli::runAnnualCommand(parsed.annual);
    }
  } catch (const dayflux::InputError& e) {
    std::fprintf(stderr, "dayflux: %s\n", e.what());
    return 2;
  } catch (const dayflux::InternalError& e) {
    std::fprintf(stderr, "dayflux: internal error: %s\n", e.what());
    return 1;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "dayflux: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dayflux: internal error: %s\n", e.what());
    return 1;
  }
  return 1;
}
