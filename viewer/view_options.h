#pragma once
// The command line of dayflux-view (README.md, The viewer), parsed into ViewerOptions. Pure,
// like the solver's parser, so the tests reach it; bad input throws InputError (exit 2).
#include <optional>
#include <string>
#include <vector>

#include "cmd/options.h"

namespace dayflux::viewer {

struct ViewerOptions {
  enum class Action { View, Help, Version };
  Action action = Action::View;
  std::string result;                    // RESULT: a solve's --out directory or its mesh.glb
  std::optional<cli::ViewSpec> camera;   // --camera
  std::string screenshot;                // --screenshot FILE.png
  bool false_colour = false;             // --false-colour
  int width = 1280, height = 800;        // --size WxH
  double benchmark_seconds = 0;          // --benchmark SECONDS
  double exposure = 0;                   // --exposure (0: automatic)
  double max_lux = 0;                    // --max-lux (0: automatic)
  bool no_sensors = false;               // --no-sensors
  // Teaching mode: --teach SCENE [the options of dayflux solve]: the scene is solved here, live.
  bool teach = false;
  cli::SolveCommand solve;
  // Scripted teaching (for --screenshot and the tests): shots to take first, then a click at
  // this pixel (a surface: its hemicube; the sky: that patch's projection), or the sun's.
  size_t shots = 0;                            // --shots N
  std::optional<std::pair<int, int>> click;    // --click X,Y
  bool sun = false;                            // --sun
};

// args excludes the program name.
ViewerOptions parseViewerArguments(const std::vector<std::string>& args);
std::string viewerHelp();
// The keys, for --help and the in-window help.
std::vector<std::string> keyHelp(bool teaching);

}  // namespace dayflux::viewer
