#include "io/sensor_status.h"

#include <algorithm>

namespace dayflux {

namespace {
// The reasons in the order summary.json lists them.
constexpr SensorStatus kReasons[] = {SensorStatus::InsideGeometry, SensorStatus::OutsideRooms,
                                     SensorStatus::SeesSkyThroughGap, SensorStatus::FarFromModel};
}  // namespace

SensorStatus statusOf(const SensorReading& reading) {
  if (reading.flagged()) return reading.status;
  return reading.inside_geometry ? SensorStatus::InsideGeometry : SensorStatus::Ok;
}

std::string statusText(const SensorReading& reading) { return sensorStatusText(statusOf(reading)); }

std::vector<SensorStatus> sensorStatus(const SolveResult& result) {
  std::vector<SensorStatus> out;
  out.reserve(result.readings.size());
  for (const SensorReading& r : result.readings) out.push_back(statusOf(r));
  return out;
}

std::vector<SensorStatus> sensorStatus(const annual::Coefficients& c, size_t sensors) {
  std::vector<SensorStatus> out(sensors, SensorStatus::Ok);
  // A short list is one the coefficients did not classify: all of it or none is trusted, so a
  // partial list does not flag some sensors and silently pass the rest.
  if (c.status.size() >= sensors) std::copy_n(c.status.begin(), sensors, out.begin());
  return out;
}

std::vector<bool> countedSensors(const std::vector<SensorStatus>& status) {
  std::vector<bool> out(status.size());
  for (size_t i = 0; i < status.size(); ++i) out[i] = status[i] == SensorStatus::Ok;
  return out;
}

nlohmann::ordered_json flaggedJson(const std::vector<SensorStatus>& status) {
  nlohmann::ordered_json by_reason = nlohmann::ordered_json::object();
  for (SensorStatus s : kReasons) by_reason[sensorStatusText(s)] = 0;
  std::vector<size_t> indices;
  for (size_t i = 0; i < status.size(); ++i) {
    if (status[i] == SensorStatus::Ok) continue;
    indices.push_back(i);
    // A reason added to the enum later still gets counted, under its own text.
    auto& n = by_reason[sensorStatusText(status[i])];
    n = (n.is_number() ? n.get<size_t>() : 0) + 1;
  }
  nlohmann::ordered_json j;
  j["count"] = indices.size();
  j["by_reason"] = by_reason;
  j["indices"] = indices;
  return j;
}

std::vector<size_t> insideGeometryIndices(const std::vector<SensorStatus>& status) {
  std::vector<size_t> out;
  for (size_t i = 0; i < status.size(); ++i)
    if (status[i] == SensorStatus::InsideGeometry) out.push_back(i);
  return out;
}

}  // namespace dayflux
