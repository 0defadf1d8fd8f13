#pragma once
// dayflux-view's program: loads the RESULT (or solves the SCENE for teaching mode), opens the
// window and runs the walkthrough, or renders one --screenshot, or times a --benchmark. Returns
// the exit status; bad input throws InputError (exit 2), failures InternalError (exit 1).
#include "viewer/view_options.h"

namespace dayflux::viewer {

int runViewer(const ViewerOptions& options);

}  // namespace dayflux::viewer
