#pragma once
// The mesh as the GL layer sees it: each element one triangle in ID element + 1, grouped by role
// (and by whether it is one face of a double-sided pair, which must be culled), so a pass can
// draw any subset of roles.
#include <memory>
#include <vector>

#include "gl/item_buffer.h"
#include "radiosity/hemicube.h"
#include "scene/mesh.h"

namespace dayflux {

// Bit masks of roles, for "which elements does this pass draw / receive".
using RoleMask = uint32_t;
inline constexpr RoleMask roleBit(Role r) { return 1u << uint32_t(r); }
inline constexpr RoleMask kAllRoles = 0xF;

class ItemScene {
 public:
  ItemScene(gl::Context& context, const Mesh& mesh);

  // Item buffer of a hemicube at `eye` (local axes `frame`), drawing the roles in `draw`.
  void renderHemicube(const HemicubeLayout& layout, const glm::dvec3& eye, const Frame& frame,
                      RoleMask draw, std::vector<uint32_t>& ids);
  // Item buffer of a parallel projection looking along `forward`, covering [u0,u1]x[v0,v1] of
  // the plane spanned by right/up through `origin` (eye plane), depth range [0, depth].
  void renderParallel(const glm::dvec3& origin, const glm::dvec3& right, const glm::dvec3& up,
                      const glm::dvec3& forward, double u0, double u1, double v0, double v1,
                      double depth, int width, int height, RoleMask draw,
                      std::vector<uint32_t>& ids);

  const Mesh& mesh() const { return mesh_; }
  gl::ItemBufferRenderer& renderer() { return *renderer_; }
  // Distance the eye of a hemicube is lifted off its surface: enough that the surface's own
  // plane falls below the horizon despite float rounding of the vertices, too little to
  // matter for any form factor.
  double eyeOffset() const { return eye_offset_; }
  double nearPlane() const { return near_; }
  double extent() const { return extent_; }
  glm::dvec3 boundsLow() const { return lo_; }
  glm::dvec3 boundsHigh() const { return hi_; }

 private:
  static uint32_t groupMask(RoleMask roles);
  const Mesh& mesh_;
  std::unique_ptr<gl::ItemBufferRenderer> renderer_;
  glm::dvec3 lo_{0}, hi_{0};
  double extent_ = 1, eye_offset_ = 1e-5, near_ = 1e-4;
};

}  // namespace dayflux
