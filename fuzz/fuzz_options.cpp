// libFuzzer target: dayflux::cli::parseArguments on arbitrary argument lists.
//
// The input is split into arguments at each NUL or newline (a final newline ends the last
// argument rather than adding an empty one), so the corpus files are readable: one argument a
// line. The list is parsed as given and, when it does not start with "solve", once more with
// "solve" put in front, so that mutations of an option list reach the option parsing.
// Accepted outcomes: a Parsed that keeps parseArguments' promises, or an InputError of one line.
// Anything else (crash, sanitizer report, another exception, which escapes and aborts) is a bug.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cmd/options.h"
#include "core/error.h"
#include "fuzz_common.h"

namespace {

using dayflux::fuzz::expect;

void parse(const std::vector<std::string>& args) {
  try {
    const dayflux::cli::Parsed parsed = dayflux::cli::parseArguments(args);
    using dayflux::cli::Action;
    if (parsed.action == Action::Help || parsed.action == Action::Version || parsed.action == Action::Usage) {
      expect(!parsed.text.empty(), "help, version or usage without text");
      return;
    }
    if (parsed.action == Action::Annual) {
      expect(!parsed.annual.out_dir.empty(), "annual parsed without --out");
      expect(!parsed.annual.request.epw_path.empty(), "annual parsed without --epw");
      return;
    }
    if (parsed.action == Action::Check) {
      expect(!parsed.check.request.scene_path.empty(), "check parsed without a scene");
      return;
    }
    const dayflux::cli::SolveCommand& cmd = parsed.solve;
    expect(!cmd.out_dir.empty(), "solve parsed without --out");
    for (const dayflux::cli::ViewSpec& v : cmd.views) {
      expect(dayflux::fuzz::finite(v.position) && dayflux::fuzz::finite(v.direction) &&
                 std::abs(glm::length(v.direction) - 1.0) < 1e-9,
             "--view position or direction not finite, or direction not unit length");
      expect(v.fov_degrees >= 1 && v.fov_degrees <= 170, "--view fov outside 1..170");
    }
    if (cmd.request.grid) {
      expect(std::isfinite(cmd.request.grid->height) && std::isfinite(cmd.request.grid->spacing) &&
                 cmd.request.grid->spacing >= 0.01,
             "--grid not finite or spacing below 0.01");
    }
  } catch (const dayflux::InputError& e) {
    dayflux::fuzz::expectCleanMessage(e.what(), "", "\n");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<std::string> args;
  if (size > 0) {
    std::string arg;
    const size_t end = data[size - 1] == '\n' ? size - 1 : size;
    for (size_t i = 0; i < end; ++i) {
      const char c = char(data[i]);
      if (c == '\0' || c == '\n') {
        args.push_back(arg);
        arg.clear();
      } else {
        arg += c;
      }
    }
    args.push_back(arg);
  }
  parse(args);
  if (args.empty() || args[0] != "solve") {
    args.insert(args.begin(), "solve");
    parse(args);
  }
  return 0;
}
