#pragma once
// What a transition element does to light crossing it: an opening passes everything; a window
// passes T(theta) of its glazing, tinted. Per-cell transmittance tables are cached per material,
// because every element of a window shares them (the cell's angle to the glass depends only on
// the cell).
#include <map>
#include <vector>

#include <glm/glm.hpp>

#include "daylight/glazing.h"
#include "radiosity/hemicube.h"
#include "scene/mesh.h"
#include "scene/scene.h"

namespace dayflux {

class TransitionOptics {
 public:
  TransitionOptics(const Scene& scene, FresnelModel model);

  // RGB transmittance of transition element `e` for light crossing at cos_theta to its normal.
  glm::dvec3 transmittance(const Element& e, double cos_theta) const;
  // Table of transmittance per hemicube cell (cos theta = the cell direction's z).
  const std::vector<glm::dvec3>& cellTable(const Element& e, const HemicubeLayout& layout);

 private:
  const Scene& scene_;
  std::map<int, GlazingTransmittance> glazing_;  // by material
  std::map<int, std::vector<glm::dvec3>> tables_;
  std::vector<glm::dvec3> opening_table_;
};

}  // namespace dayflux
