#pragma once
// Window transfer (the paper's "Windows and Openings"): at each transition element a hemicube
// looks outward and gathers the luminance of what it sees (exterior elements with their solved
// exitance, the sky per cell direction, the virtual ground); per cell the glazing's angular
// transmittance is applied; the hemicube is then reversed and the gathered flux shot into the
// interior, the element acting as a directional point source. Nothing else carries light from
// outside in, so cracks in the model leak none.
#include <vector>

#include "core/progress.h"
#include "daylight/outside_luminance.h"
#include "daylight/transition_optics.h"
#include "radiosity/item_workers.h"
#include "radiosity/solver.h"

namespace dayflux {

struct WindowTransferStats {
  size_t elements = 0;
  size_t hemicubes = 0;
  double transmitted = 0;  // photopic lm shot into the interior
};

// The sun, for the windows whose shade is closed: they take its beam in with the rest of what
// they see and diffuse it.
struct SunOnShades {
  glm::dvec3 to_sun{0, 1, 0};  // scene frame, unit
  double normal_illuminance = 0;
};

// `exterior_exitance`: per element, lm/m2 of the exterior solve (0 where not exterior). A
// transition element whose shade is closed (optics.state(e) == Shaded, scene.h's ShadeGroup)
// emits tau of everything its glazing lets through, the sun's beam included, as a Lambertian
// source of the interior instead of shooting it along directions.
// The elements' hemicubes are drawn on `workers`; the result does not depend on how many.
WindowTransferStats transferThroughWindows(ItemWorkers& workers, const OutsideLuminance& outside,
                                           const TransitionOptics& optics,
                                           const std::vector<glm::dvec3>& exterior_exitance,
                                           RadiositySolver& interior, int resolution,
                                           Progress* progress, const SunOnShades* sun = nullptr);

// The outward frame of a transition element whose front (normal) faces the interior: its cell
// (x, y, z) looks out along the reverse of the inward frame's cell (-x, y, z)
// (HemicubeLayout::mirroredCell).
Frame outwardFrame(const Frame& inward);

}  // namespace dayflux
