#pragma once
// Meshing: surfaces are subdivided into patches (the shooters of the radiosity solve) and each
// patch into elements (the receivers), so that elements nest exactly in their patch. Two
// coplanar triangles that form a parallelogram (every rectangle a modeller writes) are meshed
// as one parallelogram: a grid of parallelogram elements, fewer and better shaped than
// triangles of the same size. Other triangles get a regular barycentric grid of triangles. A
// display mesh shares vertices between elements of the same surface so exitance can be
// interpolated across them.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace dayflux {

struct MeshOptions {
  double element_size = 0;           // target edge length, m; 0: chosen from the scene
  double exterior_element_size = 0;  // 0: chosen (coarser than the interior)
  double transition_element_size = 0;  // windows and openings; 0: chosen (about 600 in all)
  double patch_size = 0;             // 0: about a metre (indirect light is smooth)
  size_t max_elements = 5'000'000;   // an absurd request fails with a message
};

struct Element {
  glm::dvec3 centroid{0};
  glm::dvec3 normal{0, 1, 0};  // unit, the lit (front) side
  double area = 0;
  glm::dvec3 reflectance{0};
  glm::dvec3 exitance_emitted{0};  // lm/m2 emitted (pi * luminance), RGB
  Role role = Role::Interior;
  bool two_sided = false;  // one of the two coincident faces of a double-sided surface
  bool back_side = false;  // the reverse face of a double-sided surface
  uint32_t surface = 0;    // index into Scene::surfaces
  uint32_t patch = 0;      // index into Mesh::patches
  // Display vertices, counter-clockwise seen from the front: a triangle, or a parallelogram
  // (drawn as the triangles 0 1 2 and 0 2 3).
  uint32_t vertex[4] = {0, 0, 0, 0};
  uint8_t corners = 3;
};

// A patch is what the item buffers draw: a parallelogram or triangle whose elements partition
// it on a regular grid, so the element under any point of the patch is found by arithmetic
// from the point's grid coordinates (the item buffer's fragment shader does it) instead of by
// drawing every element.
struct Patch {
  glm::dvec3 centroid{0};
  glm::dvec3 normal{0, 1, 0};
  double area = 0;
  uint32_t first_element = 0, element_count = 0;
  bool quad = false;
  glm::dvec3 corner[4];  // counter-clockwise from the front; corner[3] unused for a triangle
  // Locating the element: a point q = origin + a axis_u + b axis_v.
  //  quad: origin/axes span the patch; its elements are div_u x div_v, index a-major.
  //  triangle: origin/axes span the parent triangle, meshed div_u x div_u; `table` is the
  //  offset in Mesh::triangle_tables of the parent's element index per (I, J, down) cell.
  glm::dvec3 origin{0}, axis_u{0}, axis_v{0};
  int div_u = 1, div_v = 1;
  uint32_t table = 0;
};

// The patch's least width: its extent across the direction of one of its edges. A bar, a slat
// or a mullion is thin however long it is.
double leastWidth(const Patch& patch);

struct Mesh {
  std::vector<glm::dvec3> vertices;      // display vertices
  std::vector<glm::dvec3> vertex_normals;
  std::vector<Element> elements;
  std::vector<Patch> patches;
  double element_size = 0;           // what was used
  double exterior_element_size = 0;
  double transition_element_size = 0;
  double patch_size = 0;
  // Exterior surfaces that no window, opening or viewpoint outside the rooms sees, meshed one
  // element per patch.
  size_t exterior_surfaces_unseen = 0;

  std::vector<uint32_t> triangle_tables;

  glm::dvec3 corner(const Element& e, int k) const { return vertices[e.vertex[k]]; }
  size_t count(Role r) const;
};

// Where a sensor or a camera looks from (its front hemisphere, `direction` unit or 0 for none).
struct Viewpoint {
  glm::dvec3 position{0};
  glm::dvec3 direction{0};
};

// `viewpoints`: the run's sensors and cameras. Those outside the rooms see the exterior directly,
// so what they see is meshed at the exterior size even where no window sees it.
Mesh buildMesh(const Scene& scene, const MeshOptions& options = {}, const std::vector<Viewpoint>& viewpoints = {});

// Per-vertex value as the area-weighted mean of the elements using the vertex.
std::vector<glm::dvec3> interpolateToVertices(const Mesh& mesh,
                                              const std::vector<glm::dvec3>& per_element);

}  // namespace dayflux
