#pragma once
// Progressive-refinement (shooting) radiosity in RGB: the element group with the most unshot
// flux shoots it through a hemicube item buffer to every element it sees, until what is left
// unshot falls below a tolerance of the flux put in. Light sources (luminous elements) shoot
// element by element the first time, so the direct light near them is right; reflected light
// is shot patch by patch (a few elements together), which is where the time goes.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/progress.h"
#include "radiosity/hemicube_integrator.h"
#include "radiosity/item_scene.h"

namespace dayflux {

struct SolverOptions {
  int hemicube = 256;          // full-face resolution of the shooting hemicubes
  double tolerance = 0.01;     // stop when unshot flux <= tolerance * flux put in
  size_t max_shots = 1'000'000;
  HybridOptions hybrid;
};

struct SolverStats {
  size_t shots = 0;        // hemicubes shot
  double injected = 0;     // photopic lm put in: emission plus flux delivered from outside
  double absorbed = 0;     // photopic lm absorbed by receivers
  double unshot = 0;       // photopic lm reflected but not yet shot (the residual)
  double escaped = 0;      // photopic lm that reached no receiver (openings, sky, back faces)
  double seconds = 0;
  bool converged = false;
};

// The radiosity state of one solve: which elements receive (by role) and how much flux each has
// received and has still to shoot.
class RadiositySolver {
 public:
  RadiositySolver(ItemScene& scene, RoleMask receivers, const SolverOptions& options,
                  Progress* progress = nullptr);

  // Luminous elements among the receivers: their emitted flux becomes unshot flux.
  void addEmission();
  // Flux delivered to element j from outside this solve (sun, sky, a window): absorbed in part,
  // reflected in part (becoming unshot).
  void addIncident(uint32_t j, const glm::dvec3& flux);
  // Shoots from a point source whose flux per unit delta form factor in each hemicube cell is
  // `weights` (for a window element: its directional luminance). Counts as injected flux.
  void shootDirectional(const glm::dvec3& eye, const Frame& frame,
                        const std::vector<glm::dvec3>& weights);

  // Shoots until converged; returns the statistics of the whole solve.
  SolverStats solve();

  bool receives(uint32_t j) const { return (receivers_ >> uint32_t(elements_[j].role)) & 1u; }
  const std::vector<glm::dvec3>& incident() const { return incident_; }  // lm per element
  // Exitance (lm/m2) of element j: emitted plus reflected.
  glm::dvec3 exitance(uint32_t j) const;
  // Irradiance (lm/m2) of element j.
  glm::dvec3 irradiance(uint32_t j) const { return incident_[j] / elements_[j].area; }
  const SolverStats& stats() const { return stats_; }
  const HemicubeLayout& layout() const { return layout_; }
  HemicubeIntegrator& integrator() { return integrator_; }

  // Form factors from patch/element j's hemicube as the solver would use them (for the tests
  // and the viewer's teaching mode): element -> form factor.
  std::vector<HemicubeShare> formFactorsFrom(const glm::dvec3& eye, const Frame& frame);

 private:
  void shoot(const glm::dvec3& eye, const glm::dvec3& normal, const glm::dvec3& flux);
  void deliver(const std::vector<HemicubeShare>& shares, const glm::dvec3& flux_per_unit,
               bool directional, const glm::dvec3& total);

  ItemScene& scene_;
  const std::vector<Element>& elements_;
  const std::vector<Patch>& patches_;
  RoleMask receivers_;
  SolverOptions options_;
  Progress* progress_;
  HemicubeLayout layout_;
  HemicubeIntegrator integrator_;
  std::vector<uint32_t> ids_;
  std::vector<glm::dvec3> incident_, unshot_, emitted_;
  std::vector<uint8_t> emitter_patch_;  // patch still holds first-shot emission
  glm::dvec3 injected_{0}, escaped_{0};
  SolverStats stats_;
};

}  // namespace dayflux
