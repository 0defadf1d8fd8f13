#pragma once
// Where a measurement's hemicube is drawn again finer, the fine cells that take the place of
// each coarse cell of those regions. Sensors refine where something lies between them and a
// transition surface: a mullion, a glazing bar or a blind slat thinner than a cell is either
// missed by every cell centre or counted a whole cell wide, and the sky behind it is bright.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "gl/item_buffer.h"
#include "radiosity/hemicube.h"
#include "radiosity/item_scene.h"

namespace dayflux {

struct RefinedCells {
  static constexpr uint32_t kNone = 0xFFFFFFFFu;
  int k = 0;                    // fine cells along each edge of a coarse cell
  std::vector<uint32_t> first;  // per coarse cell: its first fine cell, or kNone
  // Per fine cell, k * k of them contiguous per refined coarse cell:
  std::vector<uint32_t> ids;     // item seen
  std::vector<double> dff;       // exact delta form factor
  std::vector<glm::dvec3> dir;   // local direction of its centre
  std::vector<uint32_t> parent;  // the coarse cell it lies in
  std::vector<uint32_t> pixel;   // where it is in the item buffer the views draw
  // How the fine cells were drawn: another pass (what lies beyond a window) draws the same.
  std::vector<gl::View> views;
  int width = 0, height = 0;

  bool refined(uint32_t coarse) const { return !first.empty() && first[coarse] != kNone; }
  size_t perCoarse() const { return size_t(k) * size_t(k); }
  bool empty() const { return ids.empty(); }
  void clear() {
    k = 0;
    first.clear();
    ids.clear();
    dff.clear();
    dir.clear();
    parent.clear();
    pixel.clear();
    views.clear();
    width = height = 0;
  }
};

// Draws the cells of the hemicube `layout` at `eye` (axes `frame`) again, k times finer, in tiles
// of 16 x 16 cells wherever a surface lies between the eye and a transition surface facing it
// (its silhouette is what the coarse cells cannot place), into `fine`: cleared where there is
// none. Fewer times finer where that would be more than four hemicubes of fine cells. The fine
// cells are drawn with `draw`.
void refineOverTransitions(ItemScene& scene, const HemicubeLayout& layout, const glm::dvec3& eye,
                           const Frame& frame, int k, DrawSet draw, RefinedCells& fine);

}  // namespace dayflux
