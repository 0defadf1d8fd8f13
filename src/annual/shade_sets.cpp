#include "annual/shade_sets.h"

#include "core/error.h"

namespace dayflux::annual {

std::string setLabel(const Scene& scene, const CoefficientSet& set) {
  if (set.group < 0) return "unshaded windows";
  return "group '" + scene.shade_groups[size_t(set.group)].identifier + (set.closed ? "' closed" : "' open");
}

std::vector<CoefficientSet> computeCoefficientSets(const Scene& scene, const std::vector<Sensor>& sensors,
                                                   const CoefficientRequest& request, Progress& progress) {
  std::vector<CoefficientSet> sets;
  if (scene.shade_groups.empty()) {
    sets.push_back({-1, false, computeCoefficients(scene, sensors, request, progress)});
    return sets;
  }
  bool unshaded = false;
  for (const Surface& s : scene.surfaces) unshaded = unshaded || (isTransition(s.role) && s.shade_group < 0);
  std::vector<std::pair<int, bool>> wanted;
  if (unshaded) wanted.push_back({-1, false});
  for (size_t g = 0; g < scene.shade_groups.size(); ++g) {
    if (scene.shade_groups[g].operable) wanted.push_back({int(g), false});
    wanted.push_back({int(g), true});
  }
  // The exterior does not depend on the windows' states: solved once, for every set.
  auto exterior = request.exterior ? request.exterior : std::make_shared<ExteriorSolution>();
  for (const auto& [group, closed] : wanted) {
    CoefficientSet set{group, closed, {}};
    progress.message("coefficients for " + setLabel(scene, set));
    CoefficientRequest r = request;
    r.exterior = exterior;
    // This set's group passes light (through its shade when closed); every other window is blocked.
    r.surface_states = surfaceStates(scene, [&, group = group, closed = closed](int g) {
      return g != group ? TransitionState::Blocked
             : closed   ? closedState(scene.shade_groups[size_t(g)])
                        : TransitionState::Clear;
    });
    r.outdoor_view = unshaded ? group < 0 : group == 0;
    // A closed switched glazing is its windows' closed glass, in this set alone.
    if (closed && !scene.shade_groups[size_t(group)].diffusing()) {
      Scene switched = scene;
      switchGlazing(switched, [group = group](int g) { return g == group; });
      set.coefficients = computeCoefficients(switched, sensors, r, progress);
    } else {
      set.coefficients = computeCoefficients(scene, sensors, r, progress);
    }
    sets.push_back(std::move(set));
  }
  return sets;
}

}  // namespace dayflux::annual
