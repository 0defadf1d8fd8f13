#pragma once
// Exterior direct: the sun and each sky and ground patch shine on the exterior elements as one
// parallel projection each (the paper's "parallel projection approach"). Elements covering
// fewer cells than a threshold are settled by a ray through their centre (the hybrid step).
#include "core/progress.h"
#include "radiosity/item_workers.h"
#include "radiosity/solver.h"
#include "scene/orientation.h"
#include "sky/daylight_conditions.h"

namespace dayflux {

struct ProjectionOptions {
  double cells_per_element = 10;  // cells along an element edge
  int max_tile = 2048;            // cells along a tile edge
  HybridOptions hybrid{true, 32};
};

// Adds the direct flux to `exterior` (whose receivers are the exterior elements), drawing the
// projections on `workers`. Returns the number of projections drawn.
size_t shineOnExterior(ItemWorkers& workers, const sky::DaylightConditions& daylight,
                       const Orientation& orientation, RadiositySolver& exterior,
                       const ProjectionOptions& options, Progress* progress);

// One directional source on the elements in `receivers` (facing it), drawing `draw` as
// occluders. `to_source`: unit direction towards the source; `normal_illuminance`: lux on a
// plane facing it. Calls deliver(element, photopic flux) for each lit element.
void projectDirectional(ItemScene& items, const glm::dvec3& to_source, double normal_illuminance,
                        RoleMask receivers, DrawSet draw, double cell_size,
                        const ProjectionOptions& options,
                        const std::function<void(uint32_t, double)>& deliver);
// The same, as the list of (element, photopic flux) in delivery order: for projections drawn
// on several workers and delivered afterwards in a fixed order.
std::vector<std::pair<uint32_t, double>> projectedFlux(ItemScene& items, const glm::dvec3& to_source,
                                                       double normal_illuminance, RoleMask receivers, DrawSet draw,
                                                       double cell_size, const ProjectionOptions& options);

}  // namespace dayflux
