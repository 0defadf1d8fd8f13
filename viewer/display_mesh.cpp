#include "viewer/display_mesh.h"

#include "core/math.h"

namespace dayflux::viewer {

glm::dvec3 DisplayMesh::boundsLow() const {
  glm::dvec3 lo(1e300);
  for (const auto& p : positions) lo = glm::min(lo, p);
  return positions.empty() ? glm::dvec3(0) : lo;
}

glm::dvec3 DisplayMesh::boundsHigh() const {
  glm::dvec3 hi(-1e300);
  for (const auto& p : positions) hi = glm::max(hi, p);
  return positions.empty() ? glm::dvec3(0) : hi;
}

std::vector<float> glassTable(const Glazing& glazing, bool glazed) {
  const GlazingTransmittance t(glazing);
  std::vector<float> table;
  for (int i = 0; i <= 32; ++i) table.push_back(glazed ? float(t(i / 32.0)) : 1.0f);
  return table;
}

DisplayMesh displayMeshOf(const Scene& scene, const Mesh& mesh, FresnelModel fresnel) {
  DisplayMesh d;
  d.positions = mesh.vertices;
  auto add = [&](uint32_t j) {
    const Element& e = mesh.elements[j];
    for (int t = 0; t + 2 < e.corners; ++t) {
      d.indices.insert(d.indices.end(), {e.vertex[0], e.vertex[t + 1], e.vertex[t + 2]});
      d.triangle_element.push_back(j);
      d.triangle_role.push_back(e.role);
    }
  };
  const uint32_t n = uint32_t(mesh.elements.size());
  for (uint32_t j = 0; j < n; ++j) {
    if (!isTransition(mesh.elements[j].role) && !mesh.elements[j].two_sided) add(j);
  }
  d.opaque_count = uint32_t(d.indices.size());
  d.culled_first = d.opaque_count;
  for (uint32_t j = 0; j < n; ++j) {
    if (!isTransition(mesh.elements[j].role) && mesh.elements[j].two_sided) add(j);
  }
  d.culled_count = uint32_t(d.indices.size()) - d.culled_first;
  for (size_t m = 0; m < scene.materials.size(); ++m) {
    GlassRange range;
    range.first = uint32_t(d.indices.size());
    for (uint32_t j = 0; j < n; ++j) {
      const Element& e = mesh.elements[j];
      if (e.role == Role::Window && size_t(scene.surfaces[e.surface].material) == m) add(j);
    }
    range.count = uint32_t(d.indices.size()) - range.first;
    if (range.count == 0) continue;
    Glazing g = scene.materials[m].glazing;
    g.model = fresnel;
    const bool glazed = scene.materials[m].glazed;
    range.transmittance = glassTable(g, glazed);
    range.tint = glazed ? glm::vec3(g.tint) : glm::vec3(1);
    d.glass.push_back(std::move(range));
  }
  return d;
}

VertexValues vertexValuesOf(const Mesh& mesh, const std::vector<glm::dvec3>& exitance,
                            const std::vector<glm::dvec3>& irradiance) {
  const auto m = interpolateToVertices(mesh, exitance);
  const auto e = interpolateToVertices(mesh, irradiance);
  VertexValues v;
  v.luminance.reserve(m.size());
  v.illuminance.reserve(e.size());
  for (const auto& x : m) v.luminance.push_back(glm::vec3(x / kPiValue));
  for (const auto& x : e) v.illuminance.push_back(float(photopic(x)));
  return v;
}

}  // namespace dayflux::viewer
