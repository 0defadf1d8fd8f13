#pragma once
// The command line of `dayflux solve`, `dayflux annual` and `dayflux check` (README.md, Command
// line), parsed into their requests.
// Parsing is a pure function of the arguments so it can be tested and fuzzed on its own: it
// prints nothing, and help or usage comes back as text for main to print.
#include <optional>
#include <string>
#include <vector>

#include "annual/annual_run.h"
#include "daylight/pipeline.h"
#include "io/glare_outputs.h"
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
  GlareSettings glare;
};

// `dayflux annual`: shares the scene, sensor, accuracy and output options of solve; the sky
// comes from the weather file.
struct AnnualCommand {
  annual::AnnualRequest request;
  std::string out_dir;
  bool quiet = false;
  ImageOptions images;
};

// `dayflux check`: the scene, sensor, sky and accuracy options of solve; writes no files.
struct CheckCommand {
  SolveRequest request;
  bool quiet = false;
};

// `dayflux convert`: the model as read, written as a glTF binary.
struct ConvertCommand {
  SolveRequest request;  // the model and how to read it (units, up, materials, strict)
  std::string out_file;
  bool quiet = false;
};

enum class Action {
  Solve,
  Annual,
  Check,
  Convert,
  Help,     // Parsed::text to stdout, exit 0
  Version,  // Parsed::text to stdout, exit 0
  Usage,    // no arguments at all: Parsed::text to stderr, exit 2
};

struct Parsed {
  Action action = Action::Usage;
  SolveCommand solve;
  AnnualCommand annual;  // for Action::Annual (its request.solve holds the shared options)
  CheckCommand check;
  ConvertCommand convert;
  std::string text;      // for Help, Version and Usage
  // --glare-low-light / --no-glare-low-light where given: the commands' defaults differ.
  std::optional<bool> glare_low_light;
};

// The --view cameras, named "view 1", "view 2", ... in the order given.
std::vector<ViewCamera> extraViews(const std::vector<ViewSpec>& specs);

// args excludes the program name: {"solve", "room.gltf", "--sky", "none", ...}. Both
// `--option value` and `--option=value` are accepted. Throws InputError("option --x", "", what)
// (or naming the argument) for anything malformed, always one line.
Parsed parseArguments(const std::vector<std::string>& args);

// The overview of every command (`dayflux --help`), or one command's options ("solve",
// "annual", "check"), grouped, each with its unit and default.
std::string helpText(const std::string& command = "");

// Parsers of the option value forms, exposed for the tests.
double parseNumber(const std::string& text, const std::string& option);
std::optional<ViewSpec> parseView(const std::string& text, const std::string& option);

// Optimal-string-alignment edit distance (a transposition counts as one edit, so --gird is one
// edit from --grid); exposed for the tests of the suggestions.
size_t editDistance(const std::string& a, const std::string& b);

}  // namespace dayflux::cli
