#pragma once
// What the viewer's tests share: running dayflux and dayflux-view as a user would, the solved
// office they look at, PNG pictures, and where scene points land in a picture.
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "io/images.h"
#include "render/scene_renderer.h"
#include "support.h"

namespace dayflux::test {

// examples/office.gltf solved with a work-plane grid (--grid 0.85:0.5 --no-images): the
// directory ctest's fixture wrote (DAYFLUX_VIEWER_OFFICE), or else solved here once per process.
const std::string& officeResult();

// Ends the test with status 77 (skipped) when no X display can be opened (not under Xvfb), or
// with status 1 where DAYFLUX_GL_REQUIRED is set.
void requireDisplay();

struct Picture {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;
  Rgb8 at(int x, int y) const {
    const uint8_t* p = &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4];
    return {p[0], p[1], p[2]};
  }
};
Picture readPng(const std::string& path);

// The camera of --camera SPEC at a picture's size.
ViewCamera cameraOf(const std::string& spec, int width, int height);
// Pixel (x from the left, y from the top) where p lands; false when behind the camera.
bool pixelOf(const ViewCamera& camera, const glm::dvec3& p, glm::dvec2& pixel);

// sRGB 8-bit -> linear [0, 1], and the mean linear photopic display value of a quadrilateral of
// scene points (corners in order), sampled at 12 x 12 points of its inner 80 % where they land.
double srgbToLinear(uint8_t v);
double meanLuminance(const Picture& picture, const ViewCamera& camera, const glm::dvec3 corners[4]);

}  // namespace dayflux::test
