#pragma once
// Teaching mode's hemicube: the item buffer a shooter's hemicube draws at a point (the five
// faces packed as HemicubeLayout packs them), the delta form factor of every cell, and what the
// two make: each receiving element's share, the sum of the delta form factors of the cells it
// covers. Next to it, the form-factor row the solver takes from the same hemicube
// (RadiositySolver::formFactorsFrom), which differs only where the hybrid step settles small
// elements by a ray through their centre instead of by their few cells, rescaled so that the row
// still sums to the cells' total. Pictures unfold the five faces into a cross.
#include <cstdint>
#include <string>
#include <vector>

#include "io/images.h"
#include "radiosity/solver.h"

namespace dayflux::viewer {

struct HemicubeProbe {
  glm::dvec3 point{0};  // on the surface
  glm::dvec3 eye{0};    // lifted off it as the solver lifts a shooter's eye
  Frame frame;
  std::vector<uint32_t> ids;  // the item buffer: layout.width() x layout.height() cells
  // Per receiving element seen: the sum of its cells' delta form factors. Sorted by element.
  std::vector<std::pair<uint32_t, double>> cells;
  std::vector<HemicubeShare> row;  // the solver's form factors from the same point
  double cells_total = 0;          // sum of `cells`
  double row_total = 0;            // sum of `row`
  double empty = 0;                // delta form factor of cells that see nothing
  double transitions = 0;          // of cells that see a window or opening (the way out)
  double occluders = 0;            // of cells that see a non-receiver or a back face
  size_t cell_count[4] = {0, 0, 0, 0};  // receiver, empty, transition, occluder cells
};

// Renders the hemicube of `solver` (its layout, drawing `draw`, receivers `receivers`) at
// `point` with surface normal `normal`, and integrates it both ways.
HemicubeProbe probeHemicube(ItemScene& items, RadiositySolver& solver, DrawSet draw,
                            RoleMask receivers, const glm::dvec3& point, const glm::dvec3& normal);

// The cell a pixel of the unfolded cross shows: the full face in the middle (picture right =
// the frame's t1, up = t2) and the four half faces folded out around it; -1 outside the cross.
// (u, v) in [-2, 2]^2, v up.
int crossCell(const HemicubeLayout& layout, double u, double v);

// A colour per item for item-buffer pictures: receivers in distinct colours, `highlight` white,
// transition surfaces pale blue, occluders (proxies, non-receivers) dark grey, empty black.
Rgb8 itemColour(const ItemScene& items, uint32_t id, RoleMask receivers, uint32_t highlight);

// The item buffer unfolded into a size x size cross.
RgbaImage unfoldedItemBuffer(const HemicubeLayout& layout, const std::vector<uint32_t>& ids,
                             const ItemScene& items, RoleMask receivers, uint32_t highlight, int size);
// The delta form factors unfolded, as a heat map (colourMap, 0 to the largest cell's).
RgbaImage unfoldedDeltaFormFactors(const HemicubeLayout& layout, int size);

}  // namespace dayflux::viewer
