#pragma once
// Meshing: every surface triangle is subdivided into patches (the shooters of the radiosity
// solve) and each patch into elements (the receivers), by a regular barycentric grid so that
// elements nest exactly in their patch. A display mesh shares vertices between elements of the
// same surface so exitance can be interpolated across them.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace dayflux {

struct MeshOptions {
  double element_size = 0;           // target edge length, m; 0: chosen from the scene
  double exterior_element_size = 0;  // 0: chosen (coarser than the interior)
  double patch_size = 0;             // 0: a few elements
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
  uint32_t vertex[3] = {0, 0, 0};  // display vertices, counter-clockwise seen from the front
};

struct Patch {
  glm::dvec3 centroid{0};
  glm::dvec3 normal{0, 1, 0};
  double area = 0;
  uint32_t first_element = 0, element_count = 0;
};

struct Mesh {
  std::vector<glm::dvec3> vertices;      // display vertices
  std::vector<glm::dvec3> vertex_normals;
  std::vector<Element> elements;
  std::vector<Patch> patches;
  double element_size = 0;           // what was used
  double exterior_element_size = 0;
  double patch_size = 0;

  glm::dvec3 corner(const Element& e, int k) const { return vertices[e.vertex[k]]; }
  size_t count(Role r) const;
};

Mesh buildMesh(const Scene& scene, const MeshOptions& options = {});

// Per-vertex value as the area-weighted mean of the elements using the vertex.
std::vector<glm::dvec3> interpolateToVertices(const Mesh& mesh,
                                              const std::vector<glm::dvec3>& per_element);

}  // namespace dayflux
