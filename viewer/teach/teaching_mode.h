#pragma once
// Teaching mode: the walkthrough over a live solve (TeachingSolve) where a click on a surface
// shows the hemicube at that element (or at its patch, where the solver's shots start), a click
// on the sky the parallel projection of that sky patch (U: the sun), and keys step the
// progressive refinement one shot at a time while the room fills with light. What is shown is
// always the solver's own data: its item buffers, its delta form factors, its form-factor rows,
// its unshot flux.
#include <optional>
#include <string>
#include <vector>

#include "viewer/scene_view.h"
#include "viewer/teach/hemicube_probe.h"
#include "viewer/teach/projection_probe.h"
#include "viewer/teach/teaching_solve.h"

namespace dayflux::viewer {

class TeachingMode {
 public:
  enum class Colouring { Solve, FormFactors, Unshot, Projection };

  TeachingMode(TeachingSolve& solve, SceneView& view);
  ~TeachingMode();
  TeachingMode(const TeachingMode&) = delete;
  TeachingMode& operator=(const TeachingMode&) = delete;

  // A key (GLFW key code); true when teaching mode used it.
  bool key(int key, int mods);
  // A click: the triangle under it (or -1) and the ray's direction.
  void click(long triangle, const glm::dvec3& ray);
  // Uploads what changed since the last frame.
  void update();
  // Panels, outlines and the hemicube or plane in the scene.
  void decorate(Overlay& overlay, const ViewCamera& camera);
  std::vector<std::string> status() const;

  void selectElement(uint32_t element, bool at_patch);
  void selectPatch(uint32_t patch);  // the hemicube the solver shoots this patch through
  void selectSky(const glm::dvec3& direction);
  void selectSun();
  void clearSelection();
  // Takes up to `shots` shots (0: until converged); returns how many were taken.
  size_t shoot(size_t shots);
  void setColouring(Colouring c);
  Colouring colouring() const { return colouring_; }

  const std::optional<HemicubeProbe>& hemicube() const { return hemicube_; }
  const std::optional<ProjectionProbe>& projection() const { return projection_; }

 private:
  void probeAt(const glm::dvec3& point, const glm::dvec3& normal, const std::string& what);
  void refreshColouring();
  std::vector<std::string> hemicubeLines() const;
  std::vector<std::string> projectionLines() const;
  std::string elementLabel(uint32_t element) const;

  TeachingSolve& solve_;
  SceneView& view_;
  Colouring colouring_ = Colouring::Solve;
  std::optional<HemicubeProbe> hemicube_;
  std::string hemicube_what_;
  std::optional<uint32_t> element_;  // the picked element
  bool at_patch_ = false;            // hemicube at the element's patch instead
  std::optional<uint32_t> patch_;    // the patch whose outline is drawn
  std::optional<ProjectionProbe> projection_;
  bool values_stale_ = false, colours_stale_ = false;
  unsigned item_texture_ = 0, dff_texture_ = 0, projection_texture_ = 0;
  int cross_size_ = 240;
  std::string message_;
};

}  // namespace dayflux::viewer
