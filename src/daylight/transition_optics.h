#pragma once
// What a transition element does to light crossing it: an opening passes everything; a window
// passes T(theta) of its glazing, tinted. Per-cell transmittance tables are cached per material,
// because every element of a window shares them (the cell's angle to the glass depends only on
// the cell).
#include <functional>
#include <map>
#include <vector>

#include <glm/glm.hpp>

#include "daylight/glazing.h"
#include "radiosity/hemicube.h"
#include "scene/mesh.h"
#include "scene/scene.h"

namespace dayflux {

// What a transition surface does in one set of daylight coefficients: passes light as its
// glazing does, passes none (another group's windows, solved in their own set), or is a closed
// diffusing shade (scene.h's ShadeGroup).
enum class TransitionState : uint8_t { Clear, Blocked, Shaded };

// Per scene surface: the state `of_group` gives each transition surface's shade group (-1 for a
// window without a shade); every other surface is Clear.
std::vector<TransitionState> surfaceStates(const Scene& scene,
                                           const std::function<TransitionState(int group)>& of_group);

// What a closed group's windows are in a set of coefficients or a solve: a diffusing shade is
// Shaded; switched glazing is Clear, its windows given the closed glazing (switchGlazing).
TransitionState closedState(const ShadeGroup& group);
// Gives the windows of every switched-glazing group for which `closed(group)` holds that
// group's closed glazing; nothing changes where there are none.
void switchGlazing(Scene& scene, const std::function<bool(int group)>& closed);

class TransitionOptics {
 public:
  // `surface_states`: per scene surface (empty: every transition Clear). Only Clear elements
  // transmit along a direction; a Shaded one's light is diffuse, which its caller spreads.
  TransitionOptics(const Scene& scene, FresnelModel model,
                   std::vector<TransitionState> surface_states = {});

  TransitionState state(const Element& e) const {
    return states_.empty() ? TransitionState::Clear : states_[e.surface];
  }
  // The closed shade of element e, or nullptr unless it is Shaded.
  const ShadeGroup* closedShade(const Element& e) const {
    if (state(e) != TransitionState::Shaded) return nullptr;
    return &scene_.shade_groups[size_t(scene_.surfaces[e.surface].shade_group)];
  }
  // RGB transmittance of the glazing alone, whatever the state (a shade lies behind it).
  glm::dvec3 glazingTransmittance(const Element& e, double cos_theta) const;

  // RGB transmittance of transition element `e` for light crossing at cos_theta to its normal
  // along that direction: 0 unless Clear.
  glm::dvec3 transmittance(const Element& e, double cos_theta) const;
  // Table of transmittance per hemicube cell (cos theta = the cell direction's z).
  const std::vector<glm::dvec3>& cellTable(const Element& e, const HemicubeLayout& layout);

 private:
  const Scene& scene_;
  std::vector<TransitionState> states_;
  std::map<int, GlazingTransmittance> glazing_;  // by material
  std::map<int, std::vector<glm::dvec3>> tables_;
  std::vector<glm::dvec3> opening_table_;
};

}  // namespace dayflux
