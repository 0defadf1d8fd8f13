#pragma once
// What a sensor sees of the outside: through each transition element in its hemicube, a second
// hemicube from the same point (drawing only what lies outside: exterior elements, and the
// interior as occluders) continues the ray to the exterior element, sky or ground behind it,
// and the glazing's transmittance at that angle applies. Direct sun comes from the sun beam.
#include <memory>

#include "daylight/outside_luminance.h"
#include "daylight/sun_beam.h"
#include "daylight/transition_optics.h"
#include "radiosity/sensors.h"

namespace dayflux {

class DaylightView final : public OutsideView {
 public:
  DaylightView(ItemScene& items, OutsideLuminance& outside, TransitionOptics& optics,
               const std::vector<glm::dvec3>& exitance, const SunBeam* sun)
      : items_(items), outside_(outside), optics_(optics), exitance_(exitance), sun_(sun) {}

  void fillCells(const glm::dvec3& eye, const Frame& frame, const HemicubeLayout& layout,
                 const std::vector<uint32_t>& ids, bool outdoors,
                 std::vector<glm::dvec3>& weights) override;
  void fillFineCells(const Frame& frame, const HemicubeLayout& layout, const RefinedCells& fine,
                     bool outdoors, std::vector<glm::dvec3>& weights) override;
  glm::dvec3 directSun(const glm::dvec3& eye, const glm::dvec3& normal, const Frame& frame,
                       const HemicubeLayout& layout, const std::vector<uint32_t>& ids,
                       bool outdoors) override;

 private:
  // pi times the luminance seen from `eye` along world direction `d`, where the item buffer
  // looking past the transition surfaces (the second hemicube, or its refined cells) shows
  // `beyond`.
  glm::dvec3 seen(const glm::dvec3& eye, const glm::dvec3& d, uint32_t beyond) const;
  glm::dvec3 throughTransition(uint32_t id, const glm::dvec3& d, uint32_t beyond) const;

  ItemScene& items_;
  OutsideLuminance& outside_;
  TransitionOptics& optics_;
  const std::vector<glm::dvec3>& exitance_;
  const SunBeam* sun_;
  std::vector<uint32_t> beyond_, fine_beyond_;
  glm::dvec3 eye_{0};
};

}  // namespace dayflux
