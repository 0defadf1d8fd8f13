#pragma once
// Teaching mode's parallel projection: how the sun, one sky patch or one patch of the virtual
// ground shines on the exterior (daylight/exterior_direct). The light is one parallel beam; a
// plane normal to it is placed in front of the whole scene and divided into square cells; an
// orthographic item buffer drawn from it shows which element each cell's ray meets first, and
// each exterior element facing the source receives the beam on the cells it covers (or exactly,
// when fully lit; by its centre, when too small for the cells). Shown here: the plane (the
// solver's, with its cell size and tiles), its item buffer at a viewable resolution, and what
// each exterior element gets from this one source (projectDirectional's own numbers).
#include <string>
#include <vector>

#include "daylight/exterior_direct.h"
#include "daylight/projection_tiles.h"
#include "io/images.h"
#include "radiosity/item_scene.h"

namespace dayflux::viewer {

struct ProjectionProbe {
  std::string what;
  glm::dvec3 to_source{0, 1, 0};
  double normal_illuminance = 0;  // lux on a plane facing the source
  // The plane as exterior_direct builds it: origin, axes, cells and the covered rectangle.
  glm::dvec3 origin{0}, right{1, 0, 0}, up{0, 1, 0}, forward{0, 0, -1};
  double depth = 0, cell = 0;
  double u0 = 0, u1 = 0, v0 = 0, v1 = 0;
  size_t tiles = 0, solver_cells = 0;
  std::vector<uint32_t> ids;  // the item buffer at display resolution, rows from the bottom
  int width = 0, height = 0;
  std::vector<float> irradiance;  // per element: lux from this source (-1: not a receiver)
  size_t lit = 0;                 // elements it lights
  glm::dvec3 corner(double u, double v) const { return origin + u * right + v * up; }
};

// Nothing is drawn when no exterior element faces the source (the probe then lights nothing).
ProjectionProbe probeProjection(ItemScene& items, const std::string& what, const glm::dvec3& to_source,
                                double normal_illuminance, double cell, const ProjectionOptions& options,
                                int display_size);

RgbaImage projectionPicture(const ProjectionProbe& probe, const ItemScene& items);

}  // namespace dayflux::viewer
