#pragma once
// First-person camera: position, heading (yaw from -Z towards +X, i.e. a compass bearing with
// the default --north) and pitch, moved by the keys and turned by the mouse; gives the
// library's ViewCamera for cameraViewProjection.
#include <string>

#include <glm/glm.hpp>

#include "render/scene_renderer.h"

namespace dayflux::viewer {

class WalkCamera {
 public:
  WalkCamera() = default;
  WalkCamera(const glm::dvec3& position, const glm::dvec3& direction, double yfov_degrees);

  // Mouse look: pixels of cursor travel.
  void look(double dx, double dy);
  void turn(double yaw_radians) { yaw_ += yaw_radians; }
  // Moves along the heading (forward), sideways (right) and vertically (up), in metres per
  // second times dt at the current speed.
  void move(double forward, double right, double up, double dt);
  // Scroll: each step multiplies the walking speed by 1.25.
  void scaleSpeed(double steps);

  const glm::dvec3& position() const { return position_; }
  glm::dvec3 direction() const;
  double speed() const { return speed_; }
  double fov() const { return yfov_; }
  ViewCamera camera(int width, int height) const;
  // x,y,z:dx,dy,dz:fov, the form of --camera (and of the solver's --view).
  std::string spec() const;

 private:
  glm::dvec3 position_{0, 1.6, 0};
  double yaw_ = 0, pitch_ = 0;  // radians
  double yfov_ = 60;
  double speed_ = 1.5;  // m/s
};

}  // namespace dayflux::viewer
