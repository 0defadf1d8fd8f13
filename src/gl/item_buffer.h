#pragma once
// Item-buffer rendering: triangles drawn in their 32-bit IDs into an R32UI colour attachment
// with a 32-bit float depth buffer (reversed Z, so depth keeps its precision from a millimetre
// to kilometres), several views into one framebuffer, read back once.
#include <glm/glm.hpp>
#include <cstdint>
#include <vector>

#include "gl/context.h"

namespace dayflux::gl {

// Triangles to draw. `group` (< 32) lets a render pick a subset with a bit mask; groups whose
// bit is set in `cull_groups` are drawn front faces only (the two sides of a double-sided
// surface are two coincident, oppositely wound triangles: only the one facing the viewer may
// win), all others both sides (a single-sided wall still occludes from behind).
struct ItemGeometry {
  std::vector<glm::dvec3> corners;  // 3 per triangle, world coordinates
  std::vector<uint32_t> ids;        // per triangle, written as is (0 is reserved for "empty")
  std::vector<uint8_t> groups;      // per triangle
  uint32_t cull_groups = 0;
};

struct View {
  int x = 0, y = 0, width = 0, height = 0;  // viewport in the framebuffer
  glm::dmat4 view_projection{1.0};           // world -> clip, reversed-Z depth in [0, 1]
};

class ItemBufferRenderer {
 public:
  ItemBufferRenderer(Context& context, const ItemGeometry& geometry);
  ~ItemBufferRenderer();
  ItemBufferRenderer(const ItemBufferRenderer&) = delete;
  ItemBufferRenderer& operator=(const ItemBufferRenderer&) = delete;

  // Clears a width x height framebuffer, draws the groups in `group_mask` into each view and
  // reads the IDs back row by row from the bottom (GL order) into `ids`.
  void render(const std::vector<View>& views, int width, int height, uint32_t group_mask,
              std::vector<uint32_t>& ids);

  size_t triangleCount() const { return triangle_count_; }
  Context& context() { return context_; }

 private:
  void ensureFramebuffer(int width, int height);

  Context& context_;
  glm::dvec3 origin_;
  unsigned program_ = 0, vao_ = 0, vbo_ = 0;
  int view_projection_location_ = -1;
  unsigned fbo_ = 0, colour_rb_ = 0, depth_rb_ = 0;
  int fb_width_ = 0, fb_height_ = 0;
  struct Range {
    uint8_t group;
    int first, count;  // in vertices
  };
  std::vector<Range> ranges_;
  uint32_t cull_groups_ = 0;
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
