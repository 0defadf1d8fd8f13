#pragma once
// The luminance of whatever lies in a direction outside, where no exterior element is seen: the
// sky above the horizon (evaluated for that very direction, never per patch) and the virtual
// ground below it. Per-cell tables are cached per hemicube frame, since every element of a
// planar window looks out through the same cell directions.
#include <map>
#include <tuple>
#include <vector>

#include "core/math.h"
#include "radiosity/hemicube.h"
#include "scene/orientation.h"
#include "sky/daylight_conditions.h"

namespace dayflux {

class OutsideLuminance {
 public:
  OutsideLuminance(const sky::DaylightConditions& daylight, const Orientation& orientation)
      : daylight_(daylight), orientation_(orientation) {}

  // cd/m2 towards scene direction d (unit).
  double luminance(const glm::dvec3& d) const {
    const sky::Enu e = orientation_.toEnu(d);
    if (e.z >= 0) return daylight_.sky ? daylight_.sky->luminance(e) : 0.0;
    return daylight_.ground_luminance;
  }
  // Per cell of `layout` in `frame`.
  const std::vector<float>& cellTable(const Frame& frame, const HemicubeLayout& layout);

 private:
  const sky::DaylightConditions& daylight_;
  const Orientation& orientation_;
  std::map<std::tuple<double, double, double, double, double, double>, std::vector<float>> cache_;
};

}  // namespace dayflux
