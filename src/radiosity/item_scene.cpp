#include "radiosity/item_scene.h"

#include <algorithm>

namespace dayflux {

namespace {
// Group = role, plus 4 for a face of a double-sided pair.
uint8_t groupOf(const Element& e) { return uint8_t(uint32_t(e.role) + (e.two_sided ? 4 : 0)); }
}  // namespace

uint32_t ItemScene::groupMask(RoleMask roles) { return roles | (roles << 4); }

ItemScene::ItemScene(gl::Context& context, const Mesh& mesh) : mesh_(mesh) {
  gl::ItemGeometry g;
  g.corners.reserve(3 * mesh.elements.size());
  g.ids.reserve(mesh.elements.size());
  g.groups.reserve(mesh.elements.size());
  lo_ = glm::dvec3(1e300);
  hi_ = glm::dvec3(-1e300);
  for (uint32_t i = 0; i < mesh.elements.size(); ++i) {
    const Element& e = mesh.elements[i];
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 p = mesh.corner(e, k);
      g.corners.push_back(p);
      lo_ = glm::min(lo_, p);
      hi_ = glm::max(hi_, p);
    }
    g.ids.push_back(i + 1);
    g.groups.push_back(groupOf(e));
  }
  g.cull_groups = 0xF0;
  if (mesh.elements.empty()) lo_ = hi_ = glm::dvec3(0);
  extent_ = std::max(1e-3, glm::length(hi_ - lo_));
  // Vertices reach the GPU as floats relative to the scene's middle: rounding there is about
  // 6e-8 of the half-extent, and the offset stays well above it.
  eye_offset_ = std::max(1e-5, 4e-7 * extent_);
  near_ = std::max(1e-4, 1e-6 * extent_);
  renderer_ = std::make_unique<gl::ItemBufferRenderer>(context, g);
}

void ItemScene::renderHemicube(const HemicubeLayout& layout, const glm::dvec3& eye,
                               const Frame& frame, RoleMask draw, std::vector<uint32_t>& ids) {
  renderer_->render(layout.views(eye, frame, near_), layout.width(), layout.height(),
                    groupMask(draw), ids);
}

void ItemScene::renderParallel(const glm::dvec3& origin, const glm::dvec3& right,
                               const glm::dvec3& up, const glm::dvec3& forward, double u0,
                               double u1, double v0, double v1, double depth, int width,
                               int height, RoleMask draw, std::vector<uint32_t>& ids) {
  gl::View v;
  v.width = width;
  v.height = height;
  v.view_projection = gl::reversedOrtho(u0, u1, v0, v1, 0.0, depth) *
                      gl::cameraMatrix(origin, right, up, forward);
  renderer_->render({v}, width, height, groupMask(draw), ids);
}

}  // namespace dayflux
