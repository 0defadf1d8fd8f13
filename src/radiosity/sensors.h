#pragma once
// The virtual photometer: illuminance at a point by a gathering hemicube there. Each cell sees
// an element (whose exitance it collects), a transition surface (through which the outside is
// seen: supplied by the daylight stage) or nothing.
#include <vector>

#include <glm/glm.hpp>

#include "radiosity/hemicube_integrator.h"
#include "radiosity/item_scene.h"
#include "radiosity/refinement.h"

namespace dayflux {

struct Sensor {
  glm::dvec3 position{0};
  glm::dvec3 direction{0, 1, 0};  // unit
};

// What is seen beyond the transition surfaces (and, for a sensor outdoors, in empty cells).
class OutsideView {
 public:
  virtual ~OutsideView() = default;
  // Sets weights[c] (exitance-equivalent: pi times the luminance seen, RGB lm/m2) for every cell
  // of a sensor hemicube at `eye` whose item buffer `ids` shows a transition element or
  // nothing; `outdoors` says whether empty cells see the sky (a sensor with no room around it)
  // or nothing (inside, a crack in the model must not let light in).
  virtual void fillCells(const glm::dvec3& eye, const Frame& frame, const HemicubeLayout& layout,
                         const std::vector<uint32_t>& ids, bool outdoors,
                         std::vector<glm::dvec3>& weights) = 0;
  // The same for the fine cells where the hemicube was refined (after fillCells, which has
  // looked beyond the transition surfaces along the coarse cells).
  virtual void fillFineCells(const Frame& frame, const HemicubeLayout& layout,
                             const RefinedCells& fine, bool outdoors,
                             std::vector<glm::dvec3>& weights) = 0;
  // Direct sun illuminance (RGB lux) on a receiver at `eye` facing `normal`, given what the
  // sensor's hemicube sees in the sun's direction.
  virtual glm::dvec3 directSun(const glm::dvec3& eye, const glm::dvec3& normal,
                               const Frame& frame, const HemicubeLayout& layout,
                               const std::vector<uint32_t>& ids, bool outdoors) = 0;
};

// What a sensor's reading is worth. A flagged sensor is flagged the same way in every output
// (sensors.csv's status column, "no data" in the pictures, NaN in the EXR maps) and left out of
// every statistic (summary.json, the pictures' legends, the annual metrics).
enum class SensorStatus {
  Ok,
  InsideGeometry,      // most of its view is the back of surfaces (in a cabinet, below a floor)
  OutsideRooms,        // no room around it: most of its view is the sky or exterior surfaces
  SeesSkyThroughGap,   // in a room, but it sees the sky other than through a window or opening
  FarFromModel,        // farther from the model's bounds than the model is large
};
// "ok", or the reason, as sensors.csv writes it.
const char* sensorStatusText(SensorStatus s);

// Where a sensor stands, from its hemicube's item buffer.
struct SensorSurroundings {
  double back = 0;      // share of the view (by form factor) that is the back of a surface
  double enclosed = 0;  // share that is inside a room (anything but exterior and empty cells)
  double open = 0;      // share that is nothing (the sky) or the front of an exterior surface
  int back_surface = -1;  // the surface whose back fills most of the view, if any is seen
  bool insideGeometry() const { return back > 0.5; }
  bool outdoors() const { return enclosed < 0.5; }
};

struct SensorReading {
  glm::dvec3 rgb{0};          // lux per channel
  double illuminance = 0;     // photopic lux
  double sun = 0;             // photopic lux of it from the direct sun
  bool inside_geometry = false;  // most of its view is the back of surfaces
  bool outdoors = false;
  SensorSurroundings where;      // what its hemicube showed of its surroundings
  SensorStatus status = SensorStatus::Ok;
  bool flagged() const { return status != SensorStatus::Ok; }
};

// What a sensor's hemicube draws: every surface as elements; where an exterior surface lies on a
// room's surface facing the same way, the room's is the one seen.
DrawSet sensorDrawSet();
// The roles whose elements a sensor's reading takes light from: indoors, the outside reaches it
// only through transition surfaces (an exterior surface seen directly is seen through a crack).
RoleMask sensorSources(bool outdoors);
// The hybrid options of a measurement: with `exact_in_view` (the default), elements in full view
// are credited with their exact form factors; without it the reading is the hemicube's cells and
// the hybrid step's rays alone (for validating the hemicube itself).
HybridOptions measuringOptions(HybridOptions hybrid, bool exact_in_view);

// How many times finer a sensor's cells are drawn where something lies in front of a window.
inline constexpr int kSensorRefinement = 4;

SensorSurroundings surroundingsOf(const ItemScene& scene, const HemicubeLayout& layout,
                                  const std::vector<uint32_t>& ids, const glm::dvec3& position);

class SensorMeter {
 public:
  SensorMeter(ItemScene& scene, int resolution, HybridOptions hybrid, bool exact_in_view = true);

  // `exitance`: per element, lm/m2 leaving its front side (Lambertian).
  SensorReading measure(const Sensor& sensor, const std::vector<glm::dvec3>& exitance,
                        OutsideView* outside);
  const HemicubeLayout& layout() const { return layout_; }

 private:
  ItemScene& scene_;
  HemicubeLayout layout_;
  HemicubeIntegrator integrator_;
  std::vector<uint32_t> ids_;
  std::vector<glm::dvec3> weights_;
  RefinedCells fine_;
  std::vector<glm::dvec3> fine_weights_;
};

}  // namespace dayflux
