#include "radiosity/sensors.h"

namespace dayflux {

namespace {
HybridOptions measuring(HybridOptions h) {
  h.exact_unoccluded = h.enabled;
  return h;
}
}  // namespace

SensorMeter::SensorMeter(ItemScene& scene, int resolution, HybridOptions hybrid)
    : scene_(scene), layout_(resolution), integrator_(layout_, scene, measuring(hybrid)) {}

SensorReading SensorMeter::measure(const Sensor& sensor, const std::vector<glm::dvec3>& exitance,
                                   OutsideView* outside) {
  const auto& elements = scene_.mesh().elements;
  const Frame frame = Frame::fromNormal(sensor.direction);
  scene_.renderHemicube(layout_, sensor.position, frame, DrawSet{}, ids_);

  // What the sensor stands in: the share of its view that is the back of a surface (inside a
  // solid), and the share that is inside a room at all (anything but empty sky).
  double back = 0, enclosed = 0;
  weights_.assign(ids_.size(), glm::dvec3(0));
  for (size_t c = 0; c < ids_.size(); ++c) {
    if (ids_[c] == 0 || !scene_.isElement(ids_[c])) continue;
    const uint32_t k = ids_[c] - 1;
    const Element& e = elements[k];
    const double dff = layout_.deltaFormFactor(c);
    if (e.role != Role::Exterior) enclosed += dff;
    if (glm::dot(e.normal, sensor.position - e.centroid) <= 0) {
      back += dff;
      continue;
    }
    if (!isTransition(e.role)) weights_[c] = exitance[k];
  }
  SensorReading r;
  r.inside_geometry = back > 0.5;
  r.outdoors = enclosed < 0.5;
  if (!r.outdoors) {
    // Indoors, the outside reaches a sensor only through transition surfaces: an exterior
    // surface seen directly is seen through a crack in the model, and must not leak light.
    for (size_t c = 0; c < ids_.size(); ++c) {
      if (scene_.isElement(ids_[c]) && elements[ids_[c] - 1].role == Role::Exterior) {
        weights_[c] = glm::dvec3(0);
      }
    }
  }
  if (outside) outside->fillCells(sensor.position, frame, layout_, ids_, r.outdoors, weights_);

  glm::dvec3 empty(0);
  glm::dvec3 total(0);
  for (const auto& s : integrator_.integrate(ids_, sensor.position, frame,
                                             kAllRoles, &weights_, &empty)) {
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
