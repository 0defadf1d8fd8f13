// dayflux-view: the walkthrough and teaching viewer. Exit status 0 when done, 2 for bad input
// (one line naming the file or option and what is wrong), 1 for an internal failure.
#include <cstdio>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "core/error.h"
#include "viewer/view_options.h"
#include "viewer/viewer_app.h"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    const auto options = dayflux::viewer::parseViewerArguments(args);
    switch (options.action) {
      case dayflux::viewer::ViewerOptions::Action::Help:
        std::fputs(dayflux::viewer::viewerHelp().c_str(), stdout);
        return 0;
      case dayflux::viewer::ViewerOptions::Action::Version:
        std::printf("dayflux-view %s\n", DAYFLUX_VERSION);
        return 0;
      case dayflux::viewer::ViewerOptions::Action::View:
        return dayflux::viewer::runViewer(options);
    }
  } catch (const dayflux::InputError& e) {
    std::fprintf(stderr, "dayflux-view: %s\n", e.what());
    return 2;
  } catch (const dayflux::InternalError& e) {
    std::fprintf(stderr, "dayflux-view: internal error: %s\n", e.what());
    return 1;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "dayflux-view: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dayflux-view: internal error: %s\n", e.what());
    return 1;
  }
  return 1;
}
