#include "radiosity/item_scene.h"

#include <algorithm>

namespace dayflux {

namespace {
// Groups 0..3: patches by role; 4..7: patches of double-sided pairs (culled).
uint8_t groupOf(const Element& e) { return uint8_t(uint32_t(e.role) + (e.two_sided ? 4 : 0)); }
}  // namespace

uint32_t ItemScene::groupMask(DrawSet draw) {
  const RoleMask roles = draw.elements | draw.proxies;
  return roles | (roles << 4);
}

RoleMask ItemScene::yielding(DrawSet draw) {
  const RoleMask preferred = draw.preferred ? draw.preferred : draw.elements;
  return (draw.elements | draw.proxies) & ~preferred;
}

Role ItemScene::roleOf(uint32_t id) const {
  if (isElement(id)) return mesh_.elements[id - 1].role;
  return mesh_.elements[mesh_.patches[patchOf(id)].first_element].role;
}

namespace {
// Grid coordinates (in element units) of a point of patch p's plane.
glm::vec2 gridCoordinates(const Patch& patch, const glm::dvec3& q) {
  const glm::dvec3 d = q - patch.origin;
  const double uu = glm::dot(patch.axis_u, patch.axis_u), uv = glm::dot(patch.axis_u, patch.axis_v),
               vv = glm::dot(patch.axis_v, patch.axis_v);
  const double du = glm::dot(d, patch.axis_u), dv = glm::dot(d, patch.axis_v);
  const double det = uu * vv - uv * uv;
  return {float((du * vv - dv * uv) / det * patch.div_u), float((dv * uu - du * uv) / det * patch.div_v)};
}
}  // namespace

ItemScene::ItemScene(gl::Context& context, const Scene&, const Mesh& mesh)
    : mesh_(mesh), element_count_(mesh.elements.size()), patch_count_(mesh.patches.size()) {
  gl::ItemGeometry g;
  lo_ = glm::dvec3(1e300);
  hi_ = glm::dvec3(-1e300);
  for (const Element& e : mesh.elements) planes_.push_back({e.centroid, e.normal});
  for (uint32_t p = 0; p < mesh.patches.size(); ++p) {
    const Patch& patch = mesh.patches[p];
    const Element& first = mesh.elements[patch.first_element];
    const int corners = patch.quad ? 4 : 3;
    for (int t = 0; t + 2 < corners; ++t) {
      for (int k : {0, t + 1, t + 2}) {
        g.corners.push_back(patch.corner[k]);
        g.locate.push_back(gridCoordinates(patch, patch.corner[k]));
        lo_ = glm::min(lo_, patch.corner[k]);
        hi_ = glm::max(hi_, patch.corner[k]);
      }
      g.ids.push_back(uint32_t(element_count_ + 1 + p));
      g.groups.push_back(groupOf(first));
      g.base.push_back(patch.quad ? patch.first_element : patch.table);
      g.divisions.push_back(uint32_t(patch.div_u) | uint32_t(patch.div_v) << 16);
      g.flags.push_back(uint8_t(uint32_t(first.role) | (patch.quad ? 0u : 16u)));
    }
    planes_.push_back({patch.centroid, patch.normal});
  }
  g.table = mesh.triangle_tables;
  g.cull_groups = 0xF0;
  if (mesh.patches.empty()) lo_ = hi_ = glm::dvec3(0);
  extent_ = std::max(1e-3, glm::length(hi_ - lo_));
  // Vertices reach the GPU as floats relative to the scene's middle: rounding there is about
  // 6e-8 of the half-extent, and the offset stays well above it.
  eye_offset_ = std::max(1e-5, 4e-7 * extent_);
  near_ = std::max(1e-4, 1e-6 * extent_);
  // Float vertices relative to the middle are within ~3e-8 of the extent; the push is ten times
  // that at least and a tenth of a millimetre at the least, far below any real gap.
  g.back_face_push = std::max(1e-4, 4e-6 * extent_);
  renderer_ = std::make_unique<gl::ItemBufferRenderer>(context, g);
}

void ItemScene::renderHemicube(const HemicubeLayout& layout, const glm::dvec3& eye,
                               const Frame& frame, DrawSet draw, std::vector<uint32_t>& ids) {
  renderer_->render(layout.views(eye, frame, near_), layout.width(), layout.height(),
                    groupMask(draw), draw.elements, yielding(draw), ids);
}

void ItemScene::renderViews(const std::vector<gl::View>& views, int width, int height,
                            DrawSet draw, std::vector<uint32_t>& ids) {
  renderer_->render(views, width, height, groupMask(draw), draw.elements, yielding(draw), ids);
}

void ItemScene::renderParallel(const glm::dvec3& origin, const glm::dvec3& right,
                               const glm::dvec3& up, const glm::dvec3& forward, double u0,
                               double u1, double v0, double v1, double depth, int width,
                               int height, DrawSet draw, std::vector<uint32_t>& ids) {
  gl::View v;
  v.width = width;
  v.height = height;
  v.view_projection = gl::reversedOrtho(u0, u1, v0, v1, 0.0, depth) *
                      gl::cameraMatrix(origin, right, up, forward);
  v.ortho_depth_per_metre = 1.0 / depth;
  renderer_->render({v}, width, height, groupMask(draw), draw.elements, yielding(draw), ids);
}

}  // namespace dayflux
