#pragma once
// The walkthrough's scene pass: the display mesh in one vertex buffer (positions relative to the
// scene's middle, luminance and illuminance per vertex) drawn into the HDR frame, with the
// background behind it and glazing multiplying what lies beyond (the library's view_glass.frag,
// as SceneRenderer draws it). Triangles are kept in runs of one plane (elements come patch by
// patch), and each frame draws only the runs inside the view and facing the eye: vertex work is
// what llvmpipe spends its time on, and a room's camera sees a fraction of a model's faces.
// Per-element values (teaching mode) are looked up through gl_PrimitiveID.
#include <cstdint>
#include <vector>

#include "gl/context.h"
#include "render/scene_renderer.h"
#include "viewer/display_mesh.h"
#include "viewer/frame_targets.h"
#include "viewer/result_files.h"

namespace dayflux::viewer {

class WalkthroughRenderer {
 public:
  WalkthroughRenderer(gl::Context& context, const DisplayMesh& mesh);
  ~WalkthroughRenderer();
  WalkthroughRenderer(const WalkthroughRenderer&) = delete;
  WalkthroughRenderer& operator=(const WalkthroughRenderer&) = delete;

  void setValues(const VertexValues& values);
  // One value per element (DisplayMesh::triangle_element indexes it); negative: no data.
  void setElementValues(const std::vector<float>& values);
  void setBackground(const Background& background);

  // Draws into targets' HDR frame: RGB luminance; A the vertex illuminance, or the element
  // value when `per_element`; A = -1 where no surface is seen.
  void draw(FrameTargets& targets, const ViewCamera& camera, bool per_element);
  // The triangle (index into the mesh's triangles) seen at pixel (x, y) from the top-left, or
  // -1 for none. Windows are picked too, unless `through_glass`.
  long pick(FrameTargets& targets, const ViewCamera& camera, int x, int y, bool through_glass = false);

  size_t triangleCount() const { return triangle_count_; }
  // Triangles the last draw() submitted (after culling).
  size_t drawnTriangles() const { return drawn_triangles_; }

 private:
  // A run of consecutive triangles, in one plane where `planar`.
  struct Cluster {
    uint32_t first = 0, count = 0;  // indices
    glm::vec3 lo{0}, hi{0};         // relative to origin_
    glm::vec3 normal{0};
    float offset = 0;  // normal . p for p on the plane
    bool planar = false;
  };
  // Runs of indices (first, count) to draw: the clusters in view, and facing the eye when
  // `facing_only`, merged where consecutive.
  using Runs = std::vector<std::pair<uint32_t, uint32_t>>;
  void visibleRuns(const std::vector<Cluster>& clusters, const glm::mat4& view_projection,
                   const glm::vec3& eye, bool facing_only, Runs& runs) const;
  // first_triangle: the location of the shader's uniform of that name, or -1.
  void drawRuns(const Runs& runs, int first_triangle);
  void drawRange(uint32_t first_index, uint32_t count, int first_triangle);
  glm::mat4 viewProjection(const ViewCamera& camera) const;

  gl::Context& context_;
  glm::dvec3 origin_{0};
  size_t vertex_count_ = 0, triangle_count_ = 0, element_count_ = 0;
  DisplayMesh layout_;  // index ranges and glass tables (positions dropped after upload)
  unsigned surface_program_ = 0, element_program_ = 0, glass_program_ = 0, sky_program_ = 0,
           pick_program_ = 0;
  unsigned vao_ = 0, position_vbo_ = 0, luminance_vbo_ = 0, illuminance_vbo_ = 0, index_buffer_ = 0;
  unsigned sky_vao_ = 0, sky_texture_ = 0;
  unsigned triangle_element_buffer_ = 0, triangle_element_texture_ = 0;
  unsigned element_value_buffer_ = 0, element_value_texture_ = 0;
  bool has_background_ = false;
  std::vector<Cluster> opaque_clusters_, culled_clusters_;
  Runs opaque_runs_, culled_runs_;
  size_t drawn_triangles_ = 0;
};

}  // namespace dayflux::viewer
