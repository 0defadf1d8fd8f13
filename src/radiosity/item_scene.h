#pragma once
// The mesh as the item buffers see it. The GL layer draws patches, not elements: each patch is
// one or two triangles in ID E + 1 + p (E elements, p the patch index), carrying each corner's
// grid coordinates within the patch. Where a pass wants a role at element level, the fragment
// shader resolves the element under each cell from the interpolated grid coordinates (exact,
// since the elements partition the patch on a grid) and writes ID e + 1; roles drawn only as
// occluders keep the patch's ID. So what a pass draws costs per patch, not per element, while
// every consumer still sees element IDs: llvmpipe's time goes with triangles, and an office has
// a hundred times more elements than patches.
#include <memory>
#include <vector>

#include "gl/item_buffer.h"
#include "radiosity/hemicube.h"
#include "scene/mesh.h"

namespace dayflux {

using RoleMask = uint32_t;
inline constexpr RoleMask roleBit(Role r) { return 1u << uint32_t(r); }
inline constexpr RoleMask kAllRoles = 0xF;

// What a pass draws: roles resolved to elements, and roles drawn only as occluders (their cells
// keep the patch ID). Where two surfaces lie in one plane facing the same way, a role in
// `preferred` is seen rather than one that is not (by default the elements beat the proxies).
struct DrawSet {
  RoleMask elements = kAllRoles;
  RoleMask proxies = 0;
  RoleMask preferred = 0;  // 0: the elements
};

// Plane of any item (element or patch): enough for the hybrid step's depth tests.
struct ItemPlane {
  glm::dvec3 point{0};
  glm::dvec3 normal{0, 1, 0};
};

class ItemScene {
 public:
  ItemScene(gl::Context& context, const Scene& scene, const Mesh& mesh);

  void renderHemicube(const HemicubeLayout& layout, const glm::dvec3& eye, const Frame& frame,
                      DrawSet draw, std::vector<uint32_t>& ids);
  // Any perspective views into one width x height item buffer (a hemicube's refined regions).
  void renderViews(const std::vector<gl::View>& views, int width, int height, DrawSet draw,
                   std::vector<uint32_t>& ids);
  // Parallel projection looking along `forward` from the plane through `origin` spanned by
  // right/up, covering [u0,u1]x[v0,v1] of it and depths [0, depth].
  void renderParallel(const glm::dvec3& origin, const glm::dvec3& right, const glm::dvec3& up,
                      const glm::dvec3& forward, double u0, double u1, double v0, double v1,
                      double depth, int width, int height, DrawSet draw,
                      std::vector<uint32_t>& ids);

  const Mesh& mesh() const { return mesh_; }
  size_t elementCount() const { return mesh_.elements.size(); }
  bool isElement(uint32_t id) const { return id >= 1 && id <= element_count_; }
  bool isPatch(uint32_t id) const { return id > element_count_ && id <= element_count_ + patch_count_; }
  uint32_t patchOf(uint32_t id) const { return id - 1 - element_count_; }
  const ItemPlane& plane(uint32_t id) const { return planes_[id - 1]; }
  // Role of any item.
  Role roleOf(uint32_t id) const;
  gl::ItemBufferRenderer& renderer() { return *renderer_; }

  // How far a hemicube's eye is lifted off its surface: enough that the surface's own plane
  // falls below the horizon despite float rounding of the vertices, too little to matter for
  // any form factor.
  double eyeOffset() const { return eye_offset_; }
  double nearPlane() const { return near_; }
  double extent() const { return extent_; }
  glm::dvec3 boundsLow() const { return lo_; }
  glm::dvec3 boundsHigh() const { return hi_; }

 private:
  static uint32_t groupMask(DrawSet draw);
  static RoleMask yielding(DrawSet draw);
  const Mesh& mesh_;
  size_t element_count_, patch_count_;
  std::unique_ptr<gl::ItemBufferRenderer> renderer_;
  std::vector<ItemPlane> planes_;
  glm::dvec3 lo_{0}, hi_{0};
  double extent_ = 1, eye_offset_ = 1e-5, near_ = 1e-4;
};

}  // namespace dayflux
