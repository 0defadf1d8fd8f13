#pragma once
// The command line of `dayflux solve` (INTERFACE.md section 2), parsed into a SolveRequest.
// Parsing is a pure function of the arguments so it can be tested and fuzzed on its own.
#include <optional>
#include <string>
#include <vector>

#include "daylight/pipeline.h"
#include "io/view_outputs.h"

namespace dayflux::cli {

struct ViewSpec {
  glm::dvec3 position{0}, direction{0, 0, -1};
  double fov_degrees = 60;
};

struct SolveCommand {
  SolveRequest request;
  std::string out_dir;
  bool quiet = false;
  std::vector<ViewSpec> views;
  ImageOptions images;
};

enum class Action { Solve, Help, Version };

struct Parsed {
  Action action = Action::Help;
  SolveCommand solve;
};

// args excludes the program name: {"solve", "room.gltf", "--sky", "none", ...}. Throws
// InputError("option --x", "", what) (or naming the argument) for anything malformed.
Parsed parseArguments(const std::vector<std::string>& args);

std::string helpText();

// Parsers of the option value forms, exposed for the tests.
double parseNumber(const std::string& text, const std::string& option);
std::optional<ViewSpec> parseView(const std::string& text, const std::string& option);

}  // namespace dayflux::cli
