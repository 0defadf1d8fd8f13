#include "viewer/walk_camera.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/math.h"

namespace dayflux::viewer {

namespace {
constexpr double kMaxPitch = 89.5 * kPiValue / 180;
constexpr double kRadiansPerPixel = 0.15 * kPiValue / 180;
}  // namespace

WalkCamera::WalkCamera(const glm::dvec3& position, const glm::dvec3& direction, double yfov_degrees)
    : position_(position), yfov_(yfov_degrees) {
  const glm::dvec3 d = glm::normalize(direction);
  pitch_ = std::clamp(std::asin(std::clamp(d.y, -1.0, 1.0)), -kMaxPitch, kMaxPitch);
  yaw_ = std::atan2(d.x, -d.z);
}

glm::dvec3 WalkCamera::direction() const {
  return {std::cos(pitch_) * std::sin(yaw_), std::sin(pitch_), -std::cos(pitch_) * std::cos(yaw_)};
}

void WalkCamera::look(double dx, double dy) {
  yaw_ += dx * kRadiansPerPixel;
  pitch_ = std::clamp(pitch_ - dy * kRadiansPerPixel, -kMaxPitch, kMaxPitch);
}

void WalkCamera::move(double forward, double right, double up, double dt) {
  const glm::dvec3 heading(std::sin(yaw_), 0, -std::cos(yaw_));
  const glm::dvec3 side(std::cos(yaw_), 0, std::sin(yaw_));
  position_ += (forward * heading + right * side + up * glm::dvec3(0, 1, 0)) * (speed_ * dt);
}

void WalkCamera::scaleSpeed(double steps) { speed_ = std::clamp(speed_ * std::pow(1.25, steps), 0.05, 500.0); }

ViewCamera WalkCamera::camera(int width, int height) const {
  ViewCamera c;
  c.name = "walkthrough";
  c.position = position_;
  c.direction = direction();
  c.yfov_degrees = yfov_;
  c.width = width;
  c.height = height;
  return c;
}

std::string WalkCamera::spec() const {
  const glm::dvec3 d = direction();
  char s[200];
  std::snprintf(s, sizeof s, "%.3f,%.3f,%.3f:%.4f,%.4f,%.4f:%g", position_.x, position_.y,
                position_.z, d.x, d.y, d.z, yfov_);
  return s;
}

}  // namespace dayflux::viewer
