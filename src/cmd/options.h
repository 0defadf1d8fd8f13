#pragma once
// The command line of `dayflux solve` (INTERFACE.md section 2) and `dayflux annual`, parsed into
// their requests.
// Parsing is a pure function of the arguments so it can be tested and fuzzed on its own.
#include <optional>
#include <string>
#include <vector>

#include "annual/annual_run.h"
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

// `dayflux annual`: shares the scene, sensor, accuracy and output options of solve; the sky
// comes from the weather file.
struct AnnualCommand {
  annual::AnnualRequest request;
  std::string out_dir;
  bool quiet = false;
  ImageOptions images;
};

enum class Action { Solve, Annual, Help, Version };

struct Parsed {
  Action action = Action::Help;
  SolveCommand solve;
  AnnualCommand annual;  // for Action::Annual (its request.solve holds the shared options)
};

// args excludes the program name: {"solve", "room.gltf", "--sky", "none", ...}. Throws
// InputError("option --x", "", what) (or naming the argument) for anything malformed.
Parsed parseArguments(const std::vector<std::string>& args);

std::string helpText();

// Parsers of the option value forms, exposed for the tests.
double parseNumber(const std::string& text, const std::string& option);
std::optional<ViewSpec> parseView(const std::string& text, const std::string& option);

}  // namespace dayflux::cli
