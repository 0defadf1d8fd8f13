#pragma once
// Which sensors are flagged, and why: the one place every output (sensors.csv, summary.json, the
// grid pictures and EXR maps, annual.csv and the annual metrics) asks, so a flagged sensor is
// flagged, and counted, the same way in all of them.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "annual/coefficients.h"
#include "daylight/pipeline.h"
#include "radiosity/sensors.h"

namespace dayflux {

// The reading's status. Until every classification is made by the pipeline, a reading whose
// older `inside_geometry` bool alone is set counts as InsideGeometry.
SensorStatus statusOf(const SensorReading& reading);
// "ok" or the reason, as sensors.csv writes it.
std::string statusText(const SensorReading& reading);

// Per sensor of a point-in-time solve, in sensors.csv order.
std::vector<SensorStatus> sensorStatus(const SolveResult& result);
// Per sensor of an annual run; a missing or short Coefficients::status counts as ok.
std::vector<SensorStatus> sensorStatus(const annual::Coefficients& coefficients, size_t sensors);

// Per sensor: whether a statistic counts it (it is not flagged).
std::vector<bool> countedSensors(const std::vector<SensorStatus>& status);

// summary.json's `sensors.flagged`: {count, by_reason: {reason: count} (every reason, zeros
// included, so the keys do not depend on the scene), indices: [...] (0-based, sensors.csv order)}.
nlohmann::ordered_json flaggedJson(const std::vector<SensorStatus>& status);
// summary.json's `sensors.inside_geometry` (kept from before `flagged`): the indices of the
// sensors flagged as inside geometry.
std::vector<size_t> insideGeometryIndices(const std::vector<SensorStatus>& status);

}  // namespace dayflux
