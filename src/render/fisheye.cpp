#include "render/fisheye.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.h"
#include "core/math.h"

namespace dayflux {

namespace {

// One 90-degree face of the cube around the eye, rendered.
struct CubeFace {
  glm::dvec3 direction, up, right;
  FloatImage image;
  // The face's value along world direction d (which must point into it), nearest pixel.
  double at(const glm::dvec3& d) const {
    const glm::dvec3 p = d / glm::dot(d, direction);
    const double sx = glm::dot(p, right), sy = glm::dot(p, up);
    const int col = std::clamp(int((sx + 1) / 2 * image.width), 0, image.width - 1);
    const int row = std::clamp(int((1 - sy) / 2 * image.height), 0, image.height - 1);
    const size_t i = (size_t(row) * size_t(image.width) + size_t(col)) * size_t(image.channels);
    return image.channels == 3 ? photopic(glm::dvec3(image.pixels[i], image.pixels[i + 1], image.pixels[i + 2]))
                               : double(image.pixels[i]);
  }
};

std::array<CubeFace, 5> renderCube(SceneRenderer& renderer, const ViewCamera& view, const FisheyeFrame& f, int face_size) {
  std::array<CubeFace, 5> faces{{{f.forward, f.up, {}, {}},
                                 {f.right, f.up, {}, {}},
                                 {-f.right, f.up, {}, {}},
                                 {f.up, -f.forward, {}, {}},
                                 {-f.up, f.forward, {}, {}}}};
  for (CubeFace& face : faces) {
    face.right = glm::cross(face.direction, face.up);
    ViewCamera camera = view;
    camera.direction = face.direction;
    camera.up = face.up;
    camera.yfov_degrees = 90;
    camera.width = camera.height = face_size;
    face.image = renderer.render(camera, SceneRenderer::Transitions::Glass);
  }
  return faces;
}

double lookUp(const std::array<CubeFace, 5>& faces, const glm::dvec3& d) {
  const CubeFace* best = &faces[0];
  double most = -2;
  for (const CubeFace& face : faces) {
    const double c = glm::dot(d, face.direction);
    if (c > most) most = c, best = &face;
  }
  return best->at(d);
}

// The share of the sun's light that reaches the eye: 1 outdoors in the open, T(theta) through a
// window, 0 behind anything opaque; read from a narrow view of a white outside and black surfaces.
double sunThrough(SceneRenderer& renderer, const ViewCamera& view, const glm::dvec3& to_sun,
                  const std::vector<glm::dvec3>& vertex_count_zeros) {
  renderer.setVertexValues(vertex_count_zeros);
  const std::vector<float> white(size_t(8) * 4 * 3, 1.0f);
  renderer.setBackground(white, 8, 4);
  ViewCamera probe = view;
  probe.direction = to_sun;
  probe.up = std::abs(to_sun.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
  probe.yfov_degrees = 0.2;  // inside the disc
  probe.width = probe.height = 3;
  const FloatImage image = renderer.render(probe, SceneRenderer::Transitions::Glass);
  const size_t centre = (size_t(1) * 3 + 1) * size_t(image.channels);
  if (image.channels == 3) {
    return photopic(glm::dvec3(image.pixels[centre], image.pixels[centre + 1], image.pixels[centre + 2]));
  }
  return image.pixels[centre];
}

// The disc is the pixels whose centres lie within the sun's radius. Their luminance carries the
// sun's illuminance exactly (E_dn T over the pixels' solid angle, which differs from the disc's
// by the pixels' quantisation), so the view's vertical illuminance is right at any size.
bool paintSun(glare::FisheyeImage& image, const FisheyeFrame& f, const SunInView& sun, double through) {
  const glm::dvec3 local = f.toLocal(sun.to_sun);
  if (local.z <= 0 || through <= 0) return false;
  const double cos_radius = std::cos(kSunRadius);
  std::vector<size_t> disc;
  size_t nearest = 0;
  double nearest_cos = -2, solid_angle = 0;
  for (int row = 0; row < image.size; ++row) {
    for (int col = 0; col < image.size; ++col) {
      const double c = glm::dot(glare::fisheyeDirection(image.size, row, col), local);
      const size_t i = size_t(row) * size_t(image.size) + size_t(col);
      if (c > nearest_cos) nearest_cos = c, nearest = i;
      if (c < cos_radius) continue;
      disc.push_back(i);
      solid_angle += glare::fisheyePixelSolidAngle(image.size, row, col);
    }
  }
  if (disc.empty()) {  // a disc smaller than a pixel: the nearest pixel carries it
    disc.push_back(nearest);
    solid_angle = glare::fisheyePixelSolidAngle(image.size, int(nearest) / image.size, int(nearest) % image.size);
  }
  const double luminance = through * sun.normal_illuminance / solid_angle;
  for (size_t i : disc) image.luminance[i] = float(luminance);
  return true;
}

}  // namespace

FisheyeFrame fisheyeFrame(const ViewCamera& view) {
  FisheyeFrame f;
  f.forward = glm::normalize(view.direction);
  f.right = glm::cross(f.forward, view.up);
  if (glm::length(f.right) < 1e-9) throw InputError("view " + view.name, "", "its up vector is parallel to its direction");
  f.right = glm::normalize(f.right);
  f.up = glm::cross(f.right, f.forward);
  return f;
}

double sunSolidAngle() { return 2 * kPiValue * (1 - std::cos(kSunRadius)); }

glare::FisheyeImage renderFisheye(SceneRenderer& renderer, const std::vector<glm::dvec3>& vertex_luminance,
                                  const std::vector<float>& sky, int sky_width, int sky_height,
                                  const ViewCamera& view, int size, const std::optional<SunInView>& sun,
                                  bool* sun_seen) {
  DAYFLUX_CHECK_GT(size, 1);
  const FisheyeFrame f = fisheyeFrame(view);
  renderer.setVertexValues(vertex_luminance);
  renderer.setBackground(sky, sky_width, sky_height);
  // Faces at about the fisheye's resolution in its centre (a quarter circle of it per face).
  const auto faces = renderCube(renderer, view, f, std::max(16, size / 2));
  glare::FisheyeImage image;
  image.size = size;
  image.luminance.assign(size_t(size) * size_t(size), 0.0f);
  for (int row = 0; row < size; ++row) {
    for (int col = 0; col < size; ++col) {
      const glm::dvec3 local = glare::fisheyeDirection(size, row, col);
      if (local.z < -1e-9) continue;  // outside the circle
      image.luminance[size_t(row) * size_t(size) + size_t(col)] = float(lookUp(faces, f.toWorld(local)));
    }
  }
  if (sun && sun->normal_illuminance > 0) {
    const double through = sunThrough(renderer, view, sun->to_sun, std::vector<glm::dvec3>(vertex_luminance.size()));
    const bool seen = paintSun(image, f, *sun, through);
    if (sun_seen) *sun_seen = seen;
  } else if (sun_seen) {
    *sun_seen = false;
  }
  return image;
}

}  // namespace dayflux
