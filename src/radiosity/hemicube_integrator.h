#pragma once
// From a hemicube item buffer to what each element receives, with the paper's hybrid step:
// an element that covers fewer cells than a threshold is not credited with its few cells (which
// over- or under-count it by whole cells: mottling) but with the analytic point-to-element form
// factor along a ray through its centre, when the item buffer shows nothing nearer than the
// element in that direction. Shooting, the rays' total over a patch's small elements is scaled to
// the total of their cells, so a hemicube still hands out exactly what it covers, where it covers
// it (energy is conserved), while the share of each small element follows the smooth analytic
// value.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/math.h"
#include "radiosity/hemicube.h"
#include "radiosity/item_scene.h"
#include "radiosity/refinement.h"
#include "scene/mesh.h"

namespace dayflux {

struct HybridOptions {
  bool enabled = true;
  int threshold_cells = 128;
  // A measurement (a sensor) rather than a shot: nothing needs conserving, so each element with
  // cells is credited with its own cells (not rescaled to its patch's total) and an element too
  // small for any cell with its centre ray's value, unscaled.
  bool measurement = false;
  // In a measurement, an element in full view (every cell inside its outline shows it) is
  // credited with its exact form factor, its cells giving only the mean of the weights over it,
  // so the edge cells' in-or-out quantisation (up to a percent or two) disappears; anything in
  // front of part of it sends it to its cells.
  bool exact_in_view = true;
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
  // `fine`, `fine_weights`: where the hemicube was drawn finer, the fine cells and their weights
  //   take the place of the coarse cells they divide (a measurement only).
  // Returns the shares; `empty` receives the weighted sum over cells where nothing was drawn.
  const std::vector<HemicubeShare>& integrate(const std::vector<uint32_t>& ids,
                                              const glm::dvec3& eye, const Frame& frame,
                                              RoleMask accepts,
                                              const std::vector<glm::dvec3>* weights,
                                              glm::dvec3* empty = nullptr,
                                              const RefinedCells* fine = nullptr,
                                              const std::vector<glm::dvec3>* fine_weights = nullptr);

  // How many elements the last integrate() settled by rays (for tests and statistics).
  size_t lastRayCount() const { return last_ray_count_; }

 private:
  struct CentreRay {
    bool in_view = false;  // centre above the horizon, element facing the eye
    bool small = false;    // expected to cover fewer cells than the threshold
    glm::dvec3 dir{0};
    double distance = 0, ff = 0;
    int cell = -1;
  };
  void accumulateCells(const std::vector<uint32_t>& ids, const std::vector<glm::dvec3>* weights,
                       glm::dvec3& empty_sum);
  void accumulateFineCells(const RefinedCells& fine, const std::vector<glm::dvec3>* weights,
                           glm::dvec3& empty_sum);
  // Whether the item `seen` in world direction `dir` lies at or beyond element j's plane.
  bool notInFront(uint32_t seen, const glm::dvec3& eye, const glm::dvec3& dir, uint32_t j) const;
  void measure(const std::vector<uint32_t>& ids, const glm::dvec3& eye, const Frame& frame,
               RoleMask accept_roles, const std::vector<glm::dvec3>* weights);
  void shoot(const std::vector<uint32_t>& ids, const glm::dvec3& eye, const Frame& frame,
             RoleMask accept_roles, const std::vector<glm::dvec3>* weights);
  void cellsOnly(uint32_t j);
  CentreRay centreRay(uint32_t j, const glm::dvec3& eye, const Frame& frame) const;
  bool facing(uint32_t j, const glm::dvec3& eye) const;
  bool patchFacing(const Patch& patch, const glm::dvec3& eye) const;
  bool accepts(RoleMask roles, uint32_t j) const {
    return (roles >> uint32_t(mesh_.elements[j].role)) & 1u;
  }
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
  std::vector<HemicubeShare> pooled_rays_;
  std::vector<uint32_t> pooled_cell_elements_;
  std::vector<uint32_t> small_;
  mutable std::vector<uint32_t> footprint_;
  const RefinedCells* fine_ = nullptr;  // of the integration under way
  static constexpr uint32_t kMasked = 0xFFFFFFFFu;  // a refined coarse cell: neither empty nor an item
  std::vector<uint32_t> masked_ids_;
  size_t last_ray_count_ = 0;
};

}  // namespace dayflux
