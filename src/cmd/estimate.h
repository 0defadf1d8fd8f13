#pragma once
// A rough forecast of a run's time, so that a run of many minutes says so before it starts.
// From the model's areas and the options alone (no meshing, no GL): the element count the mesher
// would aim at, the sensor count, the hemicube resolutions, with constants measured on the
// 2-core llvmpipe machine. It is meant to tell seconds from minutes from hours, not more.
#include <optional>
#include <string>

#include "annual/annual_run.h"
#include "daylight/pipeline.h"

namespace dayflux::cli {

struct RunEstimate {
  double elements = 0;
  double sensors = 0;
  double seconds = 0;
};

// Runs taking longer than this are announced.
inline constexpr double kAnnounceSeconds = 180;

// nullopt when the model or the sensors cannot be read: the run itself will say why.
std::optional<RunEstimate> estimateSolve(const SolveRequest& request);
std::optional<RunEstimate> estimateAnnual(const annual::AnnualRequest& request);

// "this run may take about 15 minutes (a rough estimate for about 560 000 elements and 9 936
// sensors: ...)", one line.
std::string describeEstimate(const RunEstimate& e);

}  // namespace dayflux::cli
