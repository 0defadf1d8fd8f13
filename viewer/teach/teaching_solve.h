#pragma once
// Teaching mode's solve: the stages of daylight/pipeline.cpp's solveScene, run here on the
// viewer's own GL context so that the item buffers, the hemicubes and the solver stay alive to
// be looked at. The exterior is solved at once (sun, sky and ground projections, exterior
// interreflection), daylight is brought in through the windows and the sun beam, and then the
// interior's progressive refinement waits to be stepped one shot at a time.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/progress.h"
#include "daylight/exterior_direct.h"
#include "daylight/outside_luminance.h"
#include "daylight/pipeline.h"
#include "daylight/transition_optics.h"
#include "radiosity/item_scene.h"
#include "radiosity/solver.h"
#include "scene/orientation.h"
#include "sky/tregenza.h"
#include "viewer/display_mesh.h"
#include "viewer/result_files.h"

namespace dayflux::viewer {

struct ShotRecord {
  size_t shot = 0;      // 1 for the interior's first shot
  uint32_t patch = 0;   // the patch that shot
  double flux = 0;      // photopic lm it shot
};

class TeachingSolve {
 public:
  // Loads, checks and meshes the scene: throws InputError for bad input (as solveScene does),
  // before any window opens.
  TeachingSolve(const SolveRequest& request, Progress& progress);
  // The GL stages on `context`: item buffers, exterior, window transfer and sun. Throws
  // InternalError.
  void start(gl::Context& context, Progress& progress);
  // Both at once.
  TeachingSolve(gl::Context& context, const SolveRequest& request, Progress& progress)
      : TeachingSolve(request, progress) {
    start(context, progress);
  }

  const SolveRequest& request() const { return request_; }
  const Scene& scene() const { return scene_; }
  const Mesh& mesh() const { return mesh_; }
  ItemScene& items() { return *items_; }
  RadiositySolver& interior() { return *interior_; }
  RadiositySolver& exterior() { return *exterior_; }
  const sky::DaylightConditions& daylight() const { return daylight_; }
  const Orientation& orientation() const { return orientation_; }
  const ProjectionOptions& projection() const { return projection_; }

  // What the interior's shooting hemicubes draw and who receives (as the pipeline sets them).
  static DrawSet interiorDraw();
  static RoleMask interiorReceivers() { return roleBit(Role::Interior); }
  // What the exterior's parallel projections and its shooting hemicubes draw (as
  // shineOnExterior and the pipeline set them); its receivers are the exterior elements.
  static DrawSet exteriorDraw();

  // Takes one shot of the interior's progressive refinement; nullopt when nothing is left.
  std::optional<ShotRecord> step();
  const std::optional<ShotRecord>& lastShot() const { return last_; }
  size_t shots() const { return shots_; }
  // Photopic lm still unshot in the interior, and what was put in (sources and daylight).
  double unshot() const;
  double injected() const { return interior_->injectedFlux(); }
  bool converged() const { return unshot() <= request_.solver.tolerance * injected(); }

  // The luminance (cd/m2) the interior will settle at on average, before it is solved: the flux
  // put in spread over the interior's area and multiplied up by interreflection, rho / (1 - rho)
  // with rho the area-weighted reflectance (the "ambient term" of progressive refinement). Gives
  // the stepped solve a fixed exposure, so the room brightens shot by shot. 0 when nothing is lit.
  double ambientLuminance() const;

  // The live solution per element: the exterior as solved, the interior as it stands.
  std::vector<glm::dvec3> exitance() const;
  std::vector<glm::dvec3> irradiance() const;
  DisplayMesh displayMesh() const { return displayMeshOf(scene_, mesh_, request_.fresnel); }
  VertexValues vertexValues() const { return vertexValuesOf(mesh_, exitance(), irradiance()); }
  Background background() const;

  // The sky's Tregenza patches and each one's integrated luminance (the beams shineOnExterior
  // shines), and the virtual ground's mirrored patches (unit luminance).
  const std::vector<sky::PatchLuminance>& skyBeams() const { return sky_beams_; }
  const std::vector<sky::PatchLuminance>& groundBeams() const { return ground_beams_; }
  // The exterior projections' cell size (m).
  double projectionCell() const { return mesh_.exterior_element_size / projection_.cells_per_element; }

 private:
  SolveRequest request_;
  sky::DaylightConditions daylight_;
  Orientation orientation_;
  Scene scene_;
  Mesh mesh_;
  std::unique_ptr<ItemScene> items_;
  std::unique_ptr<RadiositySolver> exterior_, interior_;
  std::unique_ptr<TransitionOptics> optics_;
  std::unique_ptr<OutsideLuminance> outside_;
  ProjectionOptions projection_;
  std::vector<glm::dvec3> exterior_exitance_, exterior_irradiance_;
  std::vector<sky::PatchLuminance> sky_beams_, ground_beams_;
  std::optional<ShotRecord> last_;
  size_t shots_ = 0;
};

}  // namespace dayflux::viewer
