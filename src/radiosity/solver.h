#pragma once
// Progressive-refinement (shooting) radiosity in RGB: the patch with the most unshot flux
// shoots it through a hemicube item buffer to every element it sees, until what is left unshot
// falls below a tolerance of the flux put in. Light sources are meshed into small patches (see
// mesh.h), so their direct light is right near them. A patch shoots many times in a solve but always along the same form factors, so the
// row its hemicube gave is kept (within a memory budget) and later shots reuse it instead of
// drawing the scene again: the item buffers are drawn once per patch.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/progress.h"
#include "radiosity/hemicube_integrator.h"
#include "radiosity/item_scene.h"
#include "radiosity/item_workers.h"

namespace dayflux {

struct SolverOptions {
  int hemicube = 256;          // full-face resolution of the shooting hemicubes
  double tolerance = 0.01;     // stop when unshot flux <= tolerance * flux put in
  size_t max_shots = 10'000'000;
  size_t row_cache_bytes = size_t(2) << 30;  // memory for kept form-factor rows
  HybridOptions hybrid;
};

struct SolverStats {
  size_t shots = 0;        // shots taken (each patch or source shooting once)
  size_t hemicubes = 0;    // hemicube item buffers drawn for them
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
  // `draw`: what the shooting hemicubes draw (receivers as elements, the rest as proxies or
  // elements: whatever occludes).
  RadiositySolver(ItemScene& scene, RoleMask receivers, DrawSet draw, const SolverOptions& options,
                  Progress* progress = nullptr);

  // Luminous elements among the receivers: their emitted flux becomes unshot flux.
  void addEmission();
  // Flux delivered to element j from outside this solve (sun, sky, a window): absorbed in part,
  // reflected in part (becoming unshot).
  void addIncident(uint32_t j, const glm::dvec3& flux);
  // Flux element j emits as a Lambertian source (a closed shade's diffused daylight): shot from
  // it like its own emission, and part of its exitance.
  void addEmitted(uint32_t j, const glm::dvec3& flux);
  // Shoots from a point source whose flux per unit delta form factor in each hemicube cell is
  // `weights` (for a window element: its directional luminance). Counts as injected flux.
  void shootDirectional(const glm::dvec3& eye, const Frame& frame,
                        const std::vector<glm::dvec3>& weights);
  // The same shot in two halves, so that many can be drawn at once (ItemWorkers) and taken in
  // a fixed order: measuring draws with any copy of the item scene and changes nothing here;
  // taking it delivers the flux. `integrator` must be made for `scene` and layout().
  struct DirectionalShot {
    glm::dvec3 total{0};  // the flux sent, delivered or not
    std::vector<std::pair<uint32_t, glm::dvec3>> received;
  };
  DirectionalShot measureDirectional(ItemScene& scene, HemicubeIntegrator& integrator, std::vector<uint32_t>& ids,
                                     const glm::dvec3& eye, const Frame& frame,
                                     const std::vector<glm::dvec3>& weights) const;
  void takeDirectional(const DirectionalShot& shot);
  // Draws, on the workers, the form-factor rows of every patch that may shoot (a receiver that
  // reflects or emits), within the row memory budget, so that solve() draws none itself.
  void prepareRows(ItemWorkers& workers);

  // Shoots until converged; returns the statistics of the whole solve.
  SolverStats solve();

  bool receives(uint32_t j) const { return (receivers_ >> uint32_t(elements_[j].role)) & 1u; }
  const std::vector<glm::dvec3>& incident() const { return incident_; }  // lm per element
  // Exitance (lm/m2) of element j: emitted plus reflected.
  glm::dvec3 exitance(uint32_t j) const;
  // Irradiance (lm/m2) of element j.
  glm::dvec3 irradiance(uint32_t j) const { return incident_[j] / elements_[j].area; }
  const SolverStats& stats() const { return stats_; }
  // Photopic lm put in so far (emission plus flux delivered from outside).
  double injectedFlux() const { return photopic(injected_); }
  // The ambient term of Cohen et al. (1988): the flux still unshot when the solve stops, spread
  // as if it had been interreflected over all receivers evenly, each reflecting its share: the
  // irradiance (RGB lm/m2) it adds to every receiver. Elements of the `sinks` roles (windows
  // and openings, where light leaves a room) take their share by area and reflect nothing. So
  // what is put back is exactly what was left unshot, absorbed or let out.
  glm::dvec3 ambientIrradiance(RoleMask sinks) const;
  const HemicubeLayout& layout() const { return layout_; }
  const SolverOptions& options() const { return options_; }

  // Form factors from a point on a surface (lifted off it like a shooter) to every receiving
  // element, as the solver uses them (tests, the viewer's teaching mode).
  std::vector<HemicubeShare> formFactorsFrom(const glm::dvec3& eye, const Frame& frame);
  // Takes a single shot (the patch with the most unshot flux); false when nothing is left.
  // The viewer steps the solve with it.
  bool step();
  // Photopic lm each patch has received and not yet shot (what step() picks the largest of).
  const std::vector<double>& patchUnshot() const { return patch_unshot_; }

 private:
  struct RowEntry {
    uint32_t element;
    float factor;
  };
  void beginSolve();
  void shootPatch(uint32_t p);
  std::vector<RowEntry> rowOf(uint32_t p, ItemScene& scene, HemicubeIntegrator& integrator,
                              std::vector<uint32_t>& ids) const;
  // Keeps patch p's row (taking it) if the budget allows; false, and the row untouched, if not.
  bool keepRow(uint32_t p, std::vector<RowEntry>& row);
  // One shot of `flux` along a row.
  void deliverRow(const std::vector<RowEntry>& row, const glm::dvec3& flux);
  void receive(uint32_t j, const glm::dvec3& flux);

  ItemScene& scene_;
  const std::vector<Element>& elements_;
  const std::vector<Patch>& patches_;
  RoleMask receivers_;
  DrawSet draw_;
  SolverOptions options_;
  Progress* progress_;
  HemicubeLayout layout_;
  HemicubeIntegrator integrator_;
  std::vector<uint32_t> ids_;
  std::vector<glm::dvec3> incident_, unshot_, emitted_;
  std::vector<double> patch_unshot_;    // photopic, kept up to date as flux arrives
  std::vector<std::vector<RowEntry>> rows_;  // kept form-factor rows by patch
  std::vector<uint8_t> row_kept_;
  size_t row_bytes_ = 0;
  bool solving_ = false;
  glm::dvec3 injected_{0}, escaped_{0};
  SolverStats stats_;
};

}  // namespace dayflux
