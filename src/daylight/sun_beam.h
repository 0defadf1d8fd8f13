#pragma once
// Direct sun into the interior: a parallel beam through the sunlit transition elements. Two
// parallel projections along the sun's rays share one plane of cells: the first draws what the
// sun meets from outside (transition elements, and everything else as occluders), the second
// only the interior elements. A cell whose first surface is a transition element hit from
// outside lights the interior element the second shows behind it, through the glazing at the
// sun's angle. Interior elements never see the sun any other way: no light leaks.
#include <vector>

#include "daylight/exterior_direct.h"
#include "daylight/projection_tiles.h"
#include "daylight/transition_optics.h"
#include "radiosity/solver.h"

namespace dayflux {

class SunBeam {
 public:
  // `to_sun`: scene direction towards the sun; `normal_illuminance`: its direct normal lux.
  // `extra_points`: further points the beam must cover (sensors).
  SunBeam(ItemScene& items, TransitionOptics& optics, const glm::dvec3& to_sun,
          double normal_illuminance, const std::vector<glm::dvec3>& extra_points,
          const ProjectionOptions& options);

  // Delivers the beam to the interior elements (receivers of `interior`); returns photopic lm.
  double deliver(RadiositySolver& interior);
  // Direct sun (RGB lux) on a point facing `normal`. Indoors only through a transition surface;
  // `outdoors`: the point may also see the sun directly.
  glm::dvec3 at(const glm::dvec3& p, const glm::dvec3& normal, bool outdoors) const;
  size_t projections() const { return 2 * plane_.tiles().size(); }

 private:
  // Distance along the beam to item `id`'s plane at plane coordinates (u, v).
  double depthOf(uint32_t id, double u, double v) const;

  ItemScene& items_;
  TransitionOptics& optics_;
  glm::dvec3 to_sun_;
  double normal_illuminance_;
  ProjectionOptions options_;
  ProjectionPlane plane_;
  std::vector<std::vector<uint32_t>> outside_, inside_;  // per tile: pass 1 and pass 2
};

}  // namespace dayflux
