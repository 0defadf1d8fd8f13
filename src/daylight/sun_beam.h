#pragma once
// Direct sun into the interior: a parallel beam through the sunlit transition elements. Two
// parallel projections along the sun's rays share one plane of cells: the first draws what the
// sun meets from outside (transition elements, and everything else as occluders), the second
// only the interior elements. A cell whose first surface is a transition element hit from
// outside lights the interior element the second shows behind it, through the glazing at the
// sun's angle. Interior elements never see the sun any other way: no light leaks.
//
// The plane is drawn tile by tile and each tile forgotten once read, so memory stays bounded
// while the cells can be fine (a twentieth of an element): the edge of a sun patch is only
// as sharp as the cells. Elements in full sun (every cell inside their outline lit) get the exact beam on their
// projected area; elements too small for the cells are settled by the ray through their centre.
#include <unordered_map>
#include <vector>

#include "daylight/exterior_direct.h"
#include "daylight/projection_tiles.h"
#include "daylight/transition_optics.h"
#include "radiosity/solver.h"

namespace dayflux {

// The sun beam's cell size for this mesh.
double beamCellSize(const Mesh& mesh, const ProjectionOptions& options);

class SunBeam {
 public:
  // `to_sun`: scene direction towards the sun; `normal_illuminance`: its direct normal lux.
  // `points`: where direct sun will be asked for (sensors).
  SunBeam(ItemScene& items, TransitionOptics& optics, const glm::dvec3& to_sun,
          double normal_illuminance, const std::vector<glm::dvec3>& points,
          const ProjectionOptions& options, RoleMask receivers);

  // Delivers the beam to the interior elements (receivers of `interior`); returns photopic lm.
  double deliver(RadiositySolver& interior) const;
  // The beam's RGB flux (lm) on each receiving element it lights.
  template <class Fn>
  void forEachFlux(const Fn& fn) const {
    for (size_t r = 0; r < receivers_.size(); ++r) {
      if (photopic(element_flux_[r]) > 0) fn(receivers_[r], element_flux_[r]);
    }
  }
  // Direct sun (RGB lux) at one of the points given at construction, facing `normal`. Indoors
  // only through a transition surface; `outdoors`: the point may also see the sun directly.
  glm::dvec3 at(const glm::dvec3& p, const glm::dvec3& normal, bool outdoors) const;
  size_t projections() const { return projections_; }
  // The beam's cells' edge on the plane normal to the sun (m).
  double cellSize() const { return cell_; }

 private:
  struct PointSun {
    bool clear = false;            // nothing between the point and the sun
    glm::dvec3 through{0};         // transmittance when the sun reaches it through a transition
  };
  struct PointKey {
    double x, y, z;
    bool operator==(const PointKey&) const = default;
  };
  struct PointKeyHash {
    size_t operator()(const PointKey& k) const {
      return std::hash<double>()(k.x) ^ (std::hash<double>()(k.y) << 1) ^ (std::hash<double>()(k.z) << 2);
    }
  };

  glm::dvec3 to_sun_;
  double normal_illuminance_;
  double cell_ = 0;
  size_t projections_ = 0;
  std::vector<uint32_t> receivers_;       // interior elements facing the sun
  std::vector<glm::dvec3> element_flux_;  // per receiver
  std::unordered_map<PointKey, PointSun, PointKeyHash> points_;
};

}  // namespace dayflux
