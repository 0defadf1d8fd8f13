#pragma once
// sensors.csv and summary.json (INTERFACE.md section 3).
#include <string>

#include <nlohmann/json.hpp>

#include "daylight/pipeline.h"

namespace dayflux {

// Header x,y,z,dx,dy,dz,illuminance_lux,daylight_factor_pct; one row per sensor in input order.
// The daylight factor is empty without a daylight sky (or a zero reference illuminance).
std::string sensorsCsv(const SolveResult& result);

// The documented summary (docs/summary-schema.md): sky and sun, element counts, per-group
// illuminance statistics, daylight factor statistics, solver residuals, GL renderer, timings.
nlohmann::ordered_json summaryJson(const SolveRequest& request, const SolveResult& result);

}  // namespace dayflux
