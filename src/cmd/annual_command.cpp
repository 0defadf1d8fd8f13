#include "cmd/annual_command.h"

#include <cstdio>

#include "cmd/estimate.h"
#include "cmd/solve_command.h"
#include "io/annual_glare_outputs.h"
#include "io/annual_outputs.h"
#include "io/output_files.h"

namespace dayflux::cli {

int runAnnualCommand(const AnnualCommand& command) {
  Progress progress(command.quiet);
  OutputFiles out(command.out_dir);
  if (!command.quiet) announceLongRun(estimateAnnual(command.request), progress);
  const annual::AnnualResult result = annual::runAnnual(command.request, progress);
  out.write("annual.csv", annualCsv(result));
  if (command.request.hourly) out.write("hourly.csv", hourlyCsv(result));
  auto files = writeAnnualImages(result, command.images, out);
  if (!result.glare.empty()) {
    out.write("glare.csv", glareCsv(command.request, result));
    const auto pictures = writeGlareYearImages(result, command.images, out);
    files.insert(files.begin(), "glare.csv");
    files.insert(files.end(), pictures.begin(), pictures.end());
  }
  auto summary = annualSummary(command.request, result);
  files.insert(files.begin(), "annual.csv");
  summary["files"] = files;
  out.write("summary.json", summary.dump(2) + "\n");
  out.commit();
  printWarnings(result.warnings);
  for (const std::string& line : complianceTable(command.request, result)) std::printf("%s\n", line.c_str());
  if (!command.quiet) {
    std::fprintf(stderr,
                 "done in %.2fs (coefficients %.2fs, %lld daylit hours %.2fs): sDA300/50%% %.1f %%, "
                 "ASE1000,250h %.1f %% -> %s\n",
                 result.total_seconds, result.coefficient_seconds, (long long)result.daylit_hours,
                 result.hourly_seconds, result.sda, result.ase, command.out_dir.c_str());
  }
  return 0;
}

}  // namespace dayflux::cli
