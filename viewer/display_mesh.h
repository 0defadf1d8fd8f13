#pragma once
// What the walkthrough draws: triangles over shared vertices with luminance and illuminance per
// vertex, grouped as the library's SceneRenderer groups them (opaque surfaces drawn on both
// sides, the faces of double-sided surfaces front only, glazing by material, openings not at
// all), and for each triangle the mesh element it belongs to where that is known (teaching
// mode, where the solver's own mesh is drawn; a mesh.glb does not say).
#include <cstdint>
#include <limits>
#include <vector>

#include <glm/glm.hpp>

#include "daylight/glazing.h"
#include "scene/mesh.h"
#include "scene/scene.h"

namespace dayflux::viewer {

inline constexpr uint32_t kNoElement = std::numeric_limits<uint32_t>::max();

struct GlassRange {
  uint32_t first = 0, count = 0;  // indices
  std::vector<float> transmittance;  // 33 samples of T over cos theta (view_glass.frag)
  glm::vec3 tint{1};
};

struct DisplayMesh {
  std::vector<glm::dvec3> positions;
  std::vector<uint32_t> indices;                // triangles
  uint32_t opaque_count = 0;                    // indices [0, opaque_count): both sides drawn
  uint32_t culled_first = 0, culled_count = 0;  // double-sided surfaces: front faces only
  std::vector<GlassRange> glass;
  std::vector<uint32_t> triangle_element;  // per triangle (index / 3); kNoElement if unknown
  std::vector<Role> triangle_role;         // per triangle

  size_t triangleCount() const { return indices.size() / 3; }
  glm::dvec3 boundsLow() const;
  glm::dvec3 boundsHigh() const;
};

// Per-vertex values of a DisplayMesh.
struct VertexValues {
  std::vector<glm::vec3> luminance;  // RGB cd/m2
  std::vector<float> illuminance;    // photopic lux
};

// The glazing table view_glass.frag takes: T(cos theta) at 33 points, as SceneRenderer builds it.
std::vector<float> glassTable(const Glazing& glazing, bool glazed);

// The solver's display mesh (Mesh::vertices, elements as triangles 0 1 2 and 0 2 3).
DisplayMesh displayMeshOf(const Scene& scene, const Mesh& mesh, FresnelModel fresnel);

// Per-vertex values from per-element exitance and irradiance (lm/m2), interpolated as mesh.glb
// interpolates them: luminance = exitance / pi, illuminance = photopic irradiance.
VertexValues vertexValuesOf(const Mesh& mesh, const std::vector<glm::dvec3>& exitance,
                            const std::vector<glm::dvec3>& irradiance);

}  // namespace dayflux::viewer
