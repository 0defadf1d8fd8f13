#pragma once
// From a hemicube item buffer to what each element receives, with the paper's hybrid step:
// an element that covers fewer cells than a threshold is not credited with its few cells (which
// over- or under-count it by whole cells: mottling) but with the analytic point-to-element form
// factor along a ray through its centre, when the item buffer shows nothing nearer than the
// element in that direction. The rays' total over those elements is scaled to the total of their
// cells, so a hemicube still hands out exactly what it covers (energy is conserved) while the
// share of each small element follows the smooth analytic value.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/math.h"
#include "radiosity/hemicube.h"
#include "radiosity/item_scene.h"

namespace dayflux {

struct HybridOptions {
  bool enabled = true;
  int threshold_cells = 128;
  // For a measurement (a sensor), large elements too are credited analytically when they are in
  // full view: rays to their centre and to points near each corner all reach them. Their cells
  // then only give the mean of the weights over the element, and the edge cells' in-or-out
  // quantisation (up to a percent or two) disappears; small elements keep their rays' values
  // unscaled. Off for shooting, where the cells' exact total (energy conservation) matters more.
  bool exact_unoccluded = false;
};

// One element's share of a hemicube.
struct HemicubeShare {
  uint32_t element;
  glm::dvec3 value;  // sum over its cells of weight * delta form factor, or the ray's value
  // How it was settled, for callers that weight the cells their own way (daylight
  // coefficients): by its cells (ray_cell < 0), their weighted sum times `scalar`; or by the
  // ray through its centre, which meets hemicube cell `ray_cell` with form factor `scalar`.
  int32_t ray_cell = -1;
  double scalar = 1;
};

class HemicubeIntegrator {
 public:
  HemicubeIntegrator(const HemicubeLayout& layout, const ItemScene& items, HybridOptions hybrid);

  // `ids`: the hemicube's item buffer rendered at `eye` with axes `frame`.
  // `accepts`: the roles that can receive; elements seen from behind never receive (the back of
  //   a single-sided surface absorbs), proxies never do.
  // `weights`: per-cell RGB weight (flux or luminance per unit delta form factor), or nullptr for
  //   weight 1 in every cell.
  // Returns the shares; `empty` receives the weighted sum over cells where nothing was drawn.
  const std::vector<HemicubeShare>& integrate(const std::vector<uint32_t>& ids,
                                              const glm::dvec3& eye, const Frame& frame,
                                              RoleMask accepts,
                                              const std::vector<glm::dvec3>* weights,
                                              glm::dvec3* empty = nullptr);

  // How many elements the last integrate() settled by rays (for tests and statistics).
  size_t lastRayCount() const { return last_ray_count_; }

 private:
  bool rayReaches(const std::vector<uint32_t>& ids, const glm::dvec3& eye, const glm::dvec3& dir,
                  double distance, uint32_t element, int cell) const;
  // The exact form factor from the eye to element j if the element is wholly in view, else a
  // negative value.
  double exactIfUnoccluded(const std::vector<uint32_t>& ids, const glm::dvec3& eye,
                           const Frame& frame, uint32_t j) const;

  const HemicubeLayout& layout_;
  const ItemScene& items_;
  const Mesh& mesh_;
  HybridOptions hybrid_;
  std::vector<uint32_t> cells_;      // per element: cells covered in this hemicube
  std::vector<glm::dvec3> sum_;      // per element: weighted delta form factor
  std::vector<double> sum_ff_;       // per element: plain delta form factor
  std::vector<uint32_t> touched_;
  std::vector<HemicubeShare> shares_;
  std::vector<HemicubeShare> fallback_;
  std::vector<HemicubeShare> ray_shares_;
  size_t last_ray_count_ = 0;
};

}  // namespace dayflux
