#include "daylight/transition_optics.h"

#include "core/error.h"

namespace dayflux {

std::vector<TransitionState> surfaceStates(const Scene& scene,
                                           const std::function<TransitionState(int group)>& of_group) {
  std::vector<TransitionState> states(scene.surfaces.size(), TransitionState::Clear);
  for (size_t s = 0; s < scene.surfaces.size(); ++s) {
    if (isTransition(scene.surfaces[s].role)) states[s] = of_group(scene.surfaces[s].shade_group);
  }
  return states;
}

TransitionState closedState(const ShadeGroup& group) {
  return group.diffusing() ? TransitionState::Shaded : TransitionState::Clear;
}

void switchGlazing(Scene& scene, const std::function<bool(int group)>& closed) {
  for (Surface& s : scene.surfaces) {
    if (!isTransition(s.role) || s.shade_group < 0) continue;
    const ShadeGroup& g = scene.shade_groups[size_t(s.shade_group)];
    if (!g.diffusing() && closed(s.shade_group)) s.material = g.closed_glazing;
  }
}

TransitionOptics::TransitionOptics(const Scene& scene, FresnelModel model,
                                   std::vector<TransitionState> surface_states)
    : scene_(scene), states_(std::move(surface_states)) {
  DAYFLUX_CHECK(states_.empty() || states_.size() == scene.surfaces.size());
  for (size_t m = 0; m < scene.materials.size(); ++m) {
    if (!scene.materials[m].glazed) continue;
    Glazing g = scene.materials[m].glazing;
    g.model = model;
    glazing_.emplace(int(m), GlazingTransmittance(g));
  }
}

glm::dvec3 TransitionOptics::transmittance(const Element& e, double cos_theta) const {
  if (state(e) != TransitionState::Clear) return glm::dvec3(0);
  return glazingTransmittance(e, cos_theta);
}

glm::dvec3 TransitionOptics::glazingTransmittance(const Element& e, double cos_theta) const {
  if (e.role == Role::Opening) return glm::dvec3(1);
  const int m = scene_.surfaces[e.surface].material;
  const auto it = glazing_.find(m);
  if (it == glazing_.end()) return glm::dvec3(1);
  return it->second.rgb(cos_theta);
}

const std::vector<glm::dvec3>& TransitionOptics::cellTable(const Element& e,
                                                           const HemicubeLayout& layout) {
  const int m = scene_.surfaces[e.surface].material;
  const bool glazed = e.role == Role::Window && glazing_.count(m);
  std::vector<glm::dvec3>& table = glazed ? tables_[m] : opening_table_;
  if (table.size() != layout.cellCount()) {
    table.resize(layout.cellCount());
    for (size_t c = 0; c < table.size(); ++c) {
      table[c] = glazed ? glazing_.at(m).rgb(layout.localDirection(c).z) : glm::dvec3(1);
    }
  }
  return table;
}

}  // namespace dayflux
