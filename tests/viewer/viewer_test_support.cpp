#include "viewer_test_support.h"

#include <unistd.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <stb/stb_image.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "cmd/options.h"
#include "support.h"

namespace dayflux::test {

const std::string& officeResult() {
  static std::unique_ptr<TempDir> own;
  static const std::string dir = [] {
    const char* env = std::getenv("DAYFLUX_VIEWER_OFFICE");
    if (env && std::filesystem::exists(std::filesystem::path(env) / "mesh.glb")) return std::string(env);
    own = std::make_unique<TempDir>("viewer-office");
    const std::string out = (own->path() / "out").string();
    const auto r = runProgram(DAYFLUX_EXE, {"solve", std::string(DAYFLUX_EXAMPLES) + "/office.gltf",
                                            "--grid", "0.85:0.5", "--no-images", "--quiet", "--out", out});
    if (r.status != 0) throw std::runtime_error("solving the office failed: " + r.err);
    return out;
  }();
  return dir;
}

void requireDisplay() {
  static const bool ok = [] {
    if (!glfwInit()) return false;
    glfwTerminate();
    return true;
  }();
  if (!ok) {
    // CI requires every back-end (DAYFLUX_GL_REQUIRED=1): there a missing display fails.
    const char* required = std::getenv("DAYFLUX_GL_REQUIRED");
    const bool fail = required && *required && std::string(required) != "0";
    std::fprintf(stderr, "%s: no X display (run under xvfb-run)\n",
                 fail ? "FAILED, the GLFW back-end is required" : "skipping");
    std::fflush(stderr);
    std::_Exit(fail ? 1 : 77);
  }
}

Picture readPng(const std::string& path) {
  Picture p;
  int channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &p.width, &p.height, &channels, 4);
  if (!data) throw std::runtime_error("cannot read " + path);
  p.rgba.assign(data, data + size_t(p.width) * p.height * 4);
  stbi_image_free(data);
  return p;
}

ViewCamera cameraOf(const std::string& spec, int width, int height) {
  const auto v = *cli::parseView(spec, "camera");
  ViewCamera c;
  c.position = v.position;
  c.direction = v.direction;
  c.yfov_degrees = v.fov_degrees;
  c.width = width;
  c.height = height;
  return c;
}

bool pixelOf(const ViewCamera& camera, const glm::dvec3& p, glm::dvec2& pixel) {
  const glm::dvec4 c = cameraViewProjection(camera) * glm::dvec4(p, 1.0);
  if (c.w <= 0) return false;
  pixel = {(c.x / c.w + 1) * 0.5 * camera.width, (1 - c.y / c.w) * 0.5 * camera.height};
  return true;
}

double srgbToLinear(uint8_t v) {
  const double c = v / 255.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

double meanLuminance(const Picture& picture, const ViewCamera& camera, const glm::dvec3 corners[4]) {
  double sum = 0;
  size_t n = 0;
  for (int i = 0; i < 12; ++i) {
    for (int j = 0; j < 12; ++j) {
      const double u = 0.1 + 0.8 * i / 11.0, v = 0.1 + 0.8 * j / 11.0;
      const glm::dvec3 p = (1 - u) * (1 - v) * corners[0] + u * (1 - v) * corners[1] + u * v * corners[2] +
                           (1 - u) * v * corners[3];
      glm::dvec2 px;
      if (!pixelOf(camera, p, px)) throw std::runtime_error("region behind the camera");
      const int x = int(px.x), y = int(px.y);
      if (x < 0 || y < 0 || x >= picture.width || y >= picture.height) throw std::runtime_error("region off the picture");
      const Rgb8 c = picture.at(x, y);
      sum += 0.2126 * srgbToLinear(c.r) + 0.7152 * srgbToLinear(c.g) + 0.0722 * srgbToLinear(c.b);
      ++n;
    }
  }
  return sum / double(n);
}

}  // namespace dayflux::test
