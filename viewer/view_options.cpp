#include "viewer/view_options.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/error.h"

namespace dayflux::viewer {

namespace {

double number(const std::string& text, const std::string& option, double lo, double hi) {
  const double v = cli::parseNumber(text, option);
  if (v < lo || v > hi) {
    char range[96];
    std::snprintf(range, sizeof range, " is out of range (%g to %g)", lo, hi);
    throw InputError(option, "", "'" + text + "'" + range);
  }
  return v;
}

void parseSize(const std::string& text, const std::string& option, int& w, int& h) {
  const size_t x = text.find('x');
  if (x == std::string::npos) throw InputError(option, "", "'" + text + "' is not WxH (e.g. 1280x800)");
  const double a = number(text.substr(0, x), option, 16, 8192);
  const double b = number(text.substr(x + 1), option, 16, 8192);
  if (a != std::floor(a) || b != std::floor(b)) throw InputError(option, "", "'" + text + "' is not WxH in whole pixels");
  w = int(a);
  h = int(b);
}

}  // namespace

ViewerOptions parseViewerArguments(const std::vector<std::string>& args) {
  ViewerOptions o;
  std::vector<std::string> solve_args;
  std::string scene;
  bool seen_size = false, seen_camera = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw InputError("option " + a, "", "needs a value");
      return args[++i];
    };
    const std::string option = "option " + a;
    if (a == "--help" || a == "-h") {
      o.action = ViewerOptions::Action::Help;
      return o;
    } else if (a == "--version") {
      o.action = ViewerOptions::Action::Version;
      return o;
    } else if (a == "--camera") {
      if (seen_camera) throw InputError(option, "", "given twice");
      seen_camera = true;
      o.camera = cli::parseView(value(), option);
    } else if (a == "--screenshot") {
      o.screenshot = value();
      if (o.screenshot.empty()) throw InputError(option, "", "needs a file name");
    } else if (a == "--false-colour" || a == "--false-color") {
      o.false_colour = true;
    } else if (a == "--size") {
      if (seen_size) throw InputError(option, "", "given twice");
      seen_size = true;
      parseSize(value(), option, o.width, o.height);
    } else if (a == "--benchmark") {
      o.benchmark_seconds = number(value(), option, 0.1, 3600);
    } else if (a == "--exposure") {
      o.exposure = number(value(), option, 1e-9, 1e9);
    } else if (a == "--max-lux") {
      o.max_lux = number(value(), option, 1e-3, 1e7);
    } else if (a == "--no-sensors") {
      o.no_sensors = true;
    } else if (a == "--shots") {
      o.shots = size_t(number(value(), option, 0, 1e7));
    } else if (a == "--click") {
      const std::string& v = value();
      const size_t comma = v.find(',');
      if (comma == std::string::npos) throw InputError(option, "", "'" + v + "' is not X,Y (pixels)");
      o.click = std::make_pair(int(number(v.substr(0, comma), option, 0, 16384)),
                               int(number(v.substr(comma + 1), option, 0, 16384)));
    } else if (a == "--sun") {
      o.sun = true;
    } else if (a == "--teach") {
      if (o.teach) throw InputError(option, "", "given twice");
      o.teach = true;
      scene = value();
    } else if (o.teach) {
      // Everything else after --teach SCENE belongs to the solve (dayflux solve's options).
      // (Their values are passed on in turn: none of them is one of the viewer's options.)
      solve_args.push_back(a);
    } else if (a.rfind("--", 0) == 0) {
      throw InputError(option, "", "unknown option (see dayflux-view --help)");
    } else if (o.result.empty()) {
      o.result = a;
    } else {
      throw InputError("'" + a + "' is unexpected: dayflux-view shows one RESULT");
    }
  }
  if (o.teach) {
    if (!o.result.empty()) {
      throw InputError("'" + o.result + "' is unexpected: --teach solves its SCENE, it shows no RESULT");
    }
    std::vector<std::string> solve = {"solve", scene};
    solve.insert(solve.end(), solve_args.begin(), solve_args.end());
    bool has_out = false;
    for (const auto& s : solve_args) has_out |= s == "--out";
    if (has_out) throw InputError("option --out", "", "is not for --teach: teaching mode writes no result files");
    solve.insert(solve.end(), {"--out", "(teaching mode)"});
    const cli::Parsed parsed = cli::parseArguments(solve);
    if (parsed.action != cli::Action::Solve) throw InputError("option --teach", "", "takes dayflux solve's options only");
    o.solve = parsed.solve;
  } else if (o.result.empty()) {
    throw InputError("no RESULT given (dayflux-view OUT_DIR|mesh.glb [options]; --help)");
  }
  if (!o.teach && (o.shots > 0 || o.click || o.sun)) {
    throw InputError(o.shots > 0 ? "option --shots" : o.click ? "option --click" : "option --sun", "",
                     "is for teaching mode (--teach SCENE)");
  }
  if (o.benchmark_seconds > 0 && !o.screenshot.empty()) {
    throw InputError("option --benchmark", "", "cannot be combined with --screenshot");
  }
  return o;
}

std::vector<std::string> keyHelp(bool teaching) {
  std::vector<std::string> k = {
      "mouse drag      look around (left or right button)",
      "W A S D         walk;  R / F  up / down;  Shift  4x faster",
      "scroll          walking speed",
      "V               luminance / false-colour illuminance",
      "+ / -           exposure (luminance) or scale maximum (false colour)",
      "0               automatic exposure and scale again",
      "L               linear / log false-colour scale",
      "G               sensor values on / off",
      "P               print the camera as a --camera value",
      "H               this help;  Esc  quit",
  };
  if (teaching) {
    const std::vector<std::string> t = {
        "click           a surface: its hemicube; the sky: that patch's projection",
        "Shift-click     through the glass (a sky patch seen through a window)",
        "U               the sun's parallel projection",
        "Tab             hemicube of the element / of its patch (the shooter)",
        "N / M / B       one shot / ten shots / solve to the tolerance",
        "X               clear the selection;  C  colour by form factor / by the solve",
        "Y               unshot flux per patch",
    };
    k.insert(k.end(), t.begin(), t.end());
  }
  return k;
}

std::string viewerHelp() {
  std::string s = R"(dayflux-view - walk through a solved room, or watch the solver at work

usage:
  dayflux-view RESULT [options]            RESULT: a dayflux solve --out directory or its mesh.glb
  dayflux-view --teach SCENE.gltf [dayflux solve options] [options]
                                           teaching mode: solve SCENE here, step by step
  dayflux-view --help | --version

options:
  --camera x,y,z:dx,dy,dz:fov  start here (position, view direction, vertical field of view)
  --screenshot FILE.png        render one frame at the window's size, write it and exit
  --false-colour               start in false-colour illuminance
  --size WxH                   window size in pixels (default 1280x800)
  --exposure E                 display value per cd/m2 (default: automatic)
  --max-lux E                  top of the false-colour scale (default: automatic)
  --no-sensors                 do not draw the sensor values
  --benchmark SECONDS          turn round for SECONDS with vsync off, print frames per second

teaching mode, scripted (for --screenshot):
  --shots N                    take N shots of the interior's solve first
  --click X,Y                  then click at pixel X,Y: a surface's hemicube, a sky patch's projection
  --sun                        then show the sun's projection

keys:
)";
  const auto all = keyHelp(true), walk = keyHelp(false);
  for (size_t i = 0; i < all.size(); ++i) {
    if (i == walk.size()) s += "teaching mode (--teach) adds:\n";
    s += "  " + all[i] + "\n";
  }
  return s;
}

}  // namespace dayflux::viewer
