#include "cmd/solve_command.h"

#include <cstdio>

#include "io/output_files.h"
#include "io/results.h"

namespace dayflux::cli {

int runSolveCommand(const SolveCommand& command) {
  Progress progress(command.quiet);
  // The output directory is checked first: a typo there should not cost a whole solve.
  OutputFiles out(command.out_dir);
  const SolveResult result = runSolve(command.request, progress);
  if (!result.sensors.empty()) out.write("sensors.csv", sensorsCsv(result));
  out.write("summary.json", summaryJson(command.request, result).dump(2) + "\n");
  out.commit();
  for (const auto& w : result.warnings) {
    if (!command.quiet) std::fprintf(stderr, "warning: %s\n", w.c_str());
  }
  if (!command.quiet) {
    std::fprintf(stderr, "done in %.2fs: %zu elements, %zu sensors -> %s\n", result.total_seconds,
                 result.mesh.elements.size(), result.sensors.size(), command.out_dir.c_str());
  }
  return 0;
}

}  // namespace dayflux::cli
