#pragma once
// Item-buffer rendering: triangles drawn in their 32-bit IDs into an R32UI colour attachment
// with a 32-bit float depth buffer (reversed Z, so depth keeps its precision from a millimetre
// to kilometres), several views into one framebuffer, read back once.
#include <glm/glm.hpp>
#include <cstdint>
#include <vector>

#include "gl/context.h"
#include "gl/framebuffer.h"

namespace dayflux::gl {

// Triangles to draw. `group` (< 32) lets a render pick a subset with a bit mask; groups whose
// bit is set in `cull_groups` are drawn front faces only (the two sides of a double-sided
// surface are two coincident, oppositely wound triangles: only the one facing the viewer may
// win), all others both sides (a single-sided wall still occludes from behind).
//
// Each triangle belongs to an item (ID written as is; 0 is reserved for "empty") which may be
// divided into sub-items on a grid: a quad grid (du x dv, sub-item base + i dv + j) or a
// triangle grid (n x n, sub-item table[base + (i n + j) 2 + down]). `locate` gives each corner's
// grid coordinates. A render resolves the items whose role bit is in its resolve mask to
// sub-items (written as sub-item + 1), the others keep their item ID.
struct ItemGeometry {
  std::vector<glm::dvec3> corners;  // 3 per triangle, world coordinates
  std::vector<glm::vec2> locate;    // 3 per triangle
  std::vector<uint32_t> ids;        // per triangle
  std::vector<uint8_t> groups;      // per triangle
  std::vector<uint32_t> base;       // per triangle
  std::vector<uint32_t> divisions;  // per triangle: du | dv << 16 (triangle grid: n | n << 16)
  std::vector<uint8_t> flags;       // per triangle: role (0..15) | 16 for a triangle grid
  std::vector<uint32_t> table;      // sub-items of triangle grids
  uint32_t cull_groups = 0;
  // How far (metres) a back face is pushed away from the eye, so that of two coincident faces
  // the one whose front faces the eye is seen. More than the float rounding of the vertices,
  // much less than any gap between real surfaces.
  double back_face_push = 0;
};

struct View {
  int x = 0, y = 0, width = 0, height = 0;  // viewport in the framebuffer
  glm::dmat4 view_projection{1.0};           // world -> clip, reversed-Z depth in [0, 1]
  // A parallel view's depth change per metre, 1 / (far - near); 0 for a perspective view.
  double ortho_depth_per_metre = 0;
};

class ItemBufferRenderer {
 public:
  ItemBufferRenderer(Context& context, const ItemGeometry& geometry);
  ~ItemBufferRenderer();
  ItemBufferRenderer(const ItemBufferRenderer&) = delete;
  ItemBufferRenderer& operator=(const ItemBufferRenderer&) = delete;

  // Clears a width x height framebuffer, draws the groups in `group_mask` into each view and
  // reads the IDs back row by row from the bottom (GL order) into `ids`. Where a front face of a
  // role in `yielding_roles` lies on a front face of another role, the other one is seen.
  void render(const std::vector<View>& views, int width, int height, uint32_t group_mask,
              uint32_t resolve_roles, uint32_t yielding_roles, std::vector<uint32_t>& ids);

  size_t triangleCount() const { return triangle_count_; }
  Context& context() { return context_; }

 private:
  Context& context_;
  glm::dvec3 origin_;
  unsigned program_ = 0, vao_ = 0, vbo_ = 0, table_buffer_ = 0, table_texture_ = 0;
  int view_projection_location_ = -1, resolve_location_ = -1, table_location_ = -1;
  int back_push_location_ = -1, ortho_depth_location_ = -1, yielding_location_ = -1;
  Framebuffer target_;
  struct Range {
    uint8_t group;
    int first, count;  // in vertices
    size_t first_cluster, cluster_count;
  };
  // Runs of consecutive triangles (spatially close: the mesh orders elements by patch) with
  // their bounds, so each view submits only what can fall inside it. Vertex work dominates on
  // llvmpipe; a hemicube face sees about a fifth of a room.
  struct Cluster {
    int first, count;  // in vertices
    glm::vec3 lo, hi;  // relative to origin_
  };
  std::vector<Range> ranges_;
  std::vector<Cluster> clusters_;
  std::vector<GLint> draw_first_;
  std::vector<GLsizei> draw_count_;
  uint32_t cull_groups_ = 0;
  double back_face_push_ = 0;
  size_t triangle_count_ = 0;
};

// Reversed-Z perspective projection of the view frustum through the rectangle [u0,u1]x[v0,v1]
// of the plane at unit distance in front of the eye (camera looking down -Z), infinite far
// plane; depth 1 at `near`, falling towards 0 far away.
glm::dmat4 reversedPerspective(double u0, double u1, double v0, double v1, double near);
// Reversed-Z parallel projection of the box [u0,u1]x[v0,v1]x[near,far] in front of the camera.
glm::dmat4 reversedOrtho(double u0, double u1, double v0, double v1, double near, double far);
// World -> camera matrix for a camera at `eye` with right/up/forward axes (orthonormal,
// right x up = -forward).
glm::dmat4 cameraMatrix(const glm::dvec3& eye, const glm::dvec3& right, const glm::dvec3& up,
                        const glm::dvec3& forward);

// Compiles and links a program from vertex and fragment source; throws InternalError with the
// driver's log.
unsigned buildProgram(const Api& gl, const char* vertex_source, const char* fragment_source);

}  // namespace dayflux::gl
