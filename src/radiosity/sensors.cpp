#include "radiosity/sensors.h"

#include <algorithm>
#include <map>

namespace dayflux {

const char* sensorStatusText(SensorStatus s) {
  switch (s) {
    case SensorStatus::Ok: return "ok";
    case SensorStatus::InsideGeometry: return "inside geometry";
    case SensorStatus::OutsideRooms: return "outside the rooms";
    case SensorStatus::SeesSkyThroughGap: return "sees the sky through a gap";
    case SensorStatus::FarFromModel: return "far from the model";
  }
  return "?";
}

DrawSet sensorDrawSet() {
  return DrawSet{kAllRoles, 0, roleBit(Role::Interior) | roleBit(Role::Window) | roleBit(Role::Opening)};
}

RoleMask sensorSources(bool outdoors) {
  return outdoors ? kAllRoles : kAllRoles & ~roleBit(Role::Exterior);
}

HybridOptions measuringOptions(HybridOptions h, bool exact_in_view) {
  h.measurement = true;
  h.exact_in_view = exact_in_view;
  return h;
}

SensorSurroundings surroundingsOf(const ItemScene& scene, const HemicubeLayout& layout,
                                  const std::vector<uint32_t>& ids, const glm::dvec3& position) {
  SensorSurroundings s;
  std::map<uint32_t, double> backs;  // surface -> share of the view that is its back
  for (size_t c = 0; c < ids.size(); ++c) {
    if (!scene.isElement(ids[c])) continue;
    const Element& e = scene.mesh().elements[ids[c] - 1];
    const double dff = layout.deltaFormFactor(c);
    const bool front = glm::dot(e.normal, position - e.centroid) > 0;
    if (e.role != Role::Exterior) s.enclosed += dff;
    if (!front) {
      s.back += dff;
      backs[e.surface] += dff;
    }
    if (front && e.role == Role::Exterior) s.open += dff;
  }
  for (size_t c = 0; c < ids.size(); ++c) {
    if (ids[c] == 0) s.open += layout.deltaFormFactor(c);
  }
  double most = 0;
  for (const auto& [surface, share] : backs) {
    if (share > most) {
      most = share;
      s.back_surface = int(surface);
    }
  }
  return s;
}

SensorMeter::SensorMeter(ItemScene& scene, int resolution, HybridOptions hybrid, bool exact_in_view)
    : scene_(scene), layout_(resolution), integrator_(layout_, scene, measuringOptions(hybrid, exact_in_view)) {}

SensorReading SensorMeter::measure(const Sensor& sensor, const std::vector<glm::dvec3>& exitance,
                                   OutsideView* outside) {
  const auto& elements = scene_.mesh().elements;
  const Frame frame = Frame::fromNormal(sensor.direction);
  scene_.renderHemicube(layout_, sensor.position, frame, sensorDrawSet(), ids_);

  const SensorSurroundings where = surroundingsOf(scene_, layout_, ids_, sensor.position);
  if (outside) {
    refineOverTransitions(scene_, layout_, sensor.position, frame, kSensorRefinement,
                          sensorDrawSet(), fine_);
  } else {
    fine_.clear();
  }
  // What a room surface seen in a cell gives: its exitance, from its front only. Indoors, the
  // outside reaches a sensor only through transition surfaces: an exterior surface seen
  // directly is seen through a crack in the model, and must not leak light.
  auto surfaceWeight = [&](uint32_t id) {
    if (!scene_.isElement(id)) return glm::dvec3(0);
    const Element& e = elements[id - 1];
    if (glm::dot(e.normal, sensor.position - e.centroid) <= 0) return glm::dvec3(0);
    if (e.role == Role::Exterior && !where.outdoors()) return glm::dvec3(0);
    return isTransition(e.role) ? glm::dvec3(0) : exitance[id - 1];
  };
  weights_.resize(ids_.size());
  for (size_t c = 0; c < ids_.size(); ++c) weights_[c] = surfaceWeight(ids_[c]);
  fine_weights_.resize(fine_.ids.size());
  for (size_t f = 0; f < fine_.ids.size(); ++f) fine_weights_[f] = surfaceWeight(fine_.ids[f]);
  SensorReading r;
  r.inside_geometry = where.insideGeometry();
  r.outdoors = where.outdoors();
  r.where = where;
  if (outside) {
    outside->fillCells(sensor.position, frame, layout_, ids_, r.outdoors, weights_);
    outside->fillFineCells(frame, layout_, fine_, r.outdoors, fine_weights_);
  }

  glm::dvec3 empty(0);
  glm::dvec3 total(0);
  for (const auto& s : integrator_.integrate(ids_, sensor.position, frame,
                                             sensorSources(r.outdoors), &weights_, &empty,
                                             &fine_, &fine_weights_)) {
    total += s.value;
  }
  total += empty;
  if (outside) {
    const glm::dvec3 sun = outside->directSun(sensor.position, frame.n, frame, layout_, ids_,
                                              r.outdoors);
    r.sun = photopic(sun);
    total += sun;
  }
  r.rgb = total;
  r.illuminance = photopic(total);
  return r;
}

}  // namespace dayflux
