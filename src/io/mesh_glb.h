#pragma once
// mesh.glb (README.md, Results): the solved mesh as a glTF 2.0 binary that any viewer shows
// as it is, with the photometric values per vertex for tools that want the numbers.
//
// Layout (what a reader may rely on):
//  - One node "dayflux result" with one mesh, one primitive per role present (interior,
//    exterior, window, opening, in that order; exterior left out unless include_exterior), each
//    mode TRIANGLES with UNSIGNED_INT indices and its own tightly packed buffer views.
//  - A primitive's vertices are the mesh's display vertices (Mesh::vertices) used by the role's
//    elements, in order of first use (element order, corners 0..corners-1); its triangles follow
//    the element order, a triangle element as 0 1 2, a parallelogram as 0 1 2 and 0 2 3.
//  - Attributes, all FLOAT: POSITION (m, with min/max), NORMAL (Mesh::vertex_normals),
//    _ILLUMINANCE (SCALAR, photopic lux), _EXITANCE (SCALAR, photopic lm/m2), and on the
//    opaque roles COLOR_0 (VEC3, linear) = clamp(exposure * exitance / pi, 0, 1) per channel.
//    Vertex values are the area-weighted means of the elements using the vertex
//    (interpolateToVertices); the photopic value is taken of the interpolated RGB.
//  - Materials, one per role present, are KHR_materials_unlit with a white base colour (so the
//    colour seen is COLOR_0) and extras.dayflux.role, so loading the file back gives the same
//    roles. The transition roles have no COLOR_0 (they receive no light of their own) and a
//    translucent blue-grey material (alphaMode BLEND, double-sided) so the room shows through.
//  - asset.extras.dayflux: version, exposure, units, sky and sun, element counts.
// The bytes depend only on the result and the options.
#include <cstddef>
#include <string>

#include "daylight/pipeline.h"

namespace dayflux {

struct GlbOptions {
  double exposure = 0;  // display value per cd/m2; 0 (or not positive and finite): automatic
  bool include_exterior = true;
};

struct GlbInfo {
  double exposure = 0;  // the one used
  size_t vertices = 0, triangles = 0;
};

// Automatic exposure: 0.9 / L95, where L95 is the area-weighted 95th percentile of the photopic
// luminance (exitance / pi, cd/m2) of the interior elements, so that all but the brightest 5 %
// of the interior's area shows unclamped and the bulk of the room spans most of the display
// range. When there is no interior element, or every interior element is black, the percentile
// is taken over all opaque elements (interior and exterior); when that is zero too (an empty or
// black scene) the exposure is 1. Never 0, infinite or NaN.
double automaticExposure(const Mesh& mesh, const std::vector<glm::dvec3>& exitance);

std::string meshGlb(const SolveResult& result, const GlbOptions& options,
                    GlbInfo* info = nullptr);

}  // namespace dayflux
