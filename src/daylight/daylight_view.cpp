#include "daylight/daylight_view.h"

namespace dayflux {

glm::dvec3 DaylightView::seen(const glm::dvec3& eye, const Frame& frame,
                              const HemicubeLayout& layout, size_t cell) const {
  const uint32_t id = beyond_[cell];
  const glm::dvec3 d = frame.toWorld(layout.localDirection(cell));
  if (id == 0) return glm::dvec3(kPiValue * outside_.luminance(d));
  if (!items_.isElement(id)) return glm::dvec3(0);
  const Element& k = items_.mesh().elements[id - 1];
  if (k.role != Role::Exterior || glm::dot(k.normal, eye - k.centroid) <= 0) return glm::dvec3(0);
  return exitance_[id - 1];
}

void DaylightView::fillCells(const glm::dvec3& eye, const Frame& frame,
                             const HemicubeLayout& layout, const std::vector<uint32_t>& ids,
                             bool outdoors, std::vector<glm::dvec3>& weights) {
  const Mesh& mesh = items_.mesh();
  bool through = false;
  for (uint32_t id : ids) {
    if (items_.isElement(id) && isTransition(mesh.elements[id - 1].role)) {
      through = true;
      break;
    }
  }
  if (through) {
    const DrawSet beyond{roleBit(Role::Exterior), roleBit(Role::Interior)};
    items_.renderHemicube(layout, eye, frame, beyond, beyond_);
  }
  for (size_t c = 0; c < ids.size(); ++c) {
    const uint32_t id = ids[c];
    if (id == 0) {
      if (outdoors) {
        weights[c] = glm::dvec3(kPiValue *
                                outside_.luminance(frame.toWorld(layout.localDirection(c))));
      }
      continue;
    }
    if (!items_.isElement(id)) continue;
    const Element& w = mesh.elements[id - 1];
    if (!isTransition(w.role)) continue;
    const glm::dvec3 d = frame.toWorld(layout.localDirection(c));
    const double cos_w = std::abs(glm::dot(d, w.normal));
    weights[c] = seen(eye, frame, layout, c) * optics_.transmittance(w, cos_w);
  }
}

glm::dvec3 DaylightView::directSun(const glm::dvec3& eye, const glm::dvec3& normal, const Frame&,
                                   const HemicubeLayout&, const std::vector<uint32_t>&,
                                   bool outdoors) {
  return sun_ ? sun_->at(eye, normal, outdoors) : glm::dvec3(0);
}

}  // namespace dayflux
