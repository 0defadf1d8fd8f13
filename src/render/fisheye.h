#pragma once
// The 180-degree angular fisheye luminance image that glare is judged from (glare/glare.h): five
// 90-degree views (ahead, right, left, up, down) drawn by the scene renderer, resampled per
// fisheye pixel, and the sun's disc painted where it is seen, through the glazing's transmittance
// at its angle. Reading the sun from the renderings would blur it over a cell: the disc is drawn
// at its true size instead (0.533 degrees across), so the glare source keeps its luminance.
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "glare/glare.h"
#include "render/scene_renderer.h"

namespace dayflux {

struct SunInView {
  glm::dvec3 to_sun{0, 1, 0};     // scene frame, unit
  double normal_illuminance = 0;  // lux
};

// A view's axes, as the fisheye reads them: x right, y up, z forward. Throws InputError naming
// the view when its up vector is parallel to its direction.
struct FisheyeFrame {
  glm::dvec3 right{1, 0, 0}, up{0, 1, 0}, forward{0, 0, 1};
  glm::dvec3 toWorld(const glm::dvec3& d) const { return d.x * right + d.y * up + d.z * forward; }
  glm::dvec3 toLocal(const glm::dvec3& w) const {
    return {glm::dot(w, right), glm::dot(w, up), glm::dot(w, forward)};
  }
};
FisheyeFrame fisheyeFrame(const ViewCamera& view);

// The sun's angular radius (rad) and solid angle (sr).
inline constexpr double kSunRadius = 0.533 / 2 * 3.14159265358979323846 / 180;
double sunSolidAngle();

// The photopic fisheye (size x size) from `view` (its position, direction and up; its size and
// field are ignored). `vertex_luminance` and `sky` are what the renderer draws (surfaces and the
// equirectangular outside table). `sun_seen`: whether the sun's disc is in the picture (ahead
// of the eye and not behind anything opaque).
glare::FisheyeImage renderFisheye(SceneRenderer& renderer, const std::vector<glm::dvec3>& vertex_luminance,
                                  const std::vector<float>& sky, int sky_width, int sky_height,
                                  const ViewCamera& view, int size, const std::optional<SunInView>& sun,
                                  bool* sun_seen = nullptr);

}  // namespace dayflux
