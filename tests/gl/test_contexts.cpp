// Context lifetimes: several contexts of the back-end under test in one process, one after
// another and at once. EGL hands every context of a process the same display, so a context that
// terminated it on destruction broke every other one.
#include <doctest/doctest.h>

#include <memory>
#include <vector>

#include "gl/item_buffer.h"
#include "gl_fixture.h"

using namespace dayflux;

namespace {

// A square of item 7 covering the left half of a parallel view of [-1,1]^2 looking down -z.
gl::ItemGeometry leftHalf() {
  gl::ItemGeometry g;
  const glm::dvec3 a(-1, -1, -1), b(0, -1, -1), c(0, 1, -1), d(-1, 1, -1);
  for (const glm::dvec3& p : {a, b, c, a, c, d}) g.corners.push_back(p);
  g.ids = {7, 7};
  g.groups = {0, 0};
  return g;
}

// Draws the square in a 16 x 16 item buffer and checks each cell.
void checkDraws(gl::ItemBufferRenderer& renderer) {
  gl::View view;
  view.width = view.height = 16;
  view.view_projection = gl::reversedOrtho(-1, 1, -1, 1, 0, 10) *
                         gl::cameraMatrix({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, -1});
  view.ortho_depth_per_metre = 1.0 / 10;
  std::vector<uint32_t> ids;
  renderer.render({view}, 16, 16, 1u, 0u, 0u, ids);
  REQUIRE(ids.size() == 256);
  int wrong = 0;
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x) wrong += ids[size_t(y * 16 + x)] != (x < 8 ? 7u : 0u);
  }
  CHECK(wrong == 0);
}

}  // namespace

TEST_CASE("gl contexts: destroying one context leaves another working") {
  auto first = test::makeTestContext();
  gl::ItemBufferRenderer renderer(*first, leftHalf());
  checkDraws(renderer);
  {
    auto second = test::makeTestContext();
    gl::ItemBufferRenderer other(*second, leftHalf());
    checkDraws(other);
  }
  // The second context (and, with EGL, its reference to the shared display) is gone.
  checkDraws(renderer);
  auto third = test::makeTestContext();
  third.reset();
  checkDraws(renderer);
}

TEST_CASE("gl contexts: two contexts at once, drawn in turn") {
  auto a = test::makeTestContext();
  auto b = test::makeTestContext();
  auto ra = std::make_unique<gl::ItemBufferRenderer>(*a, leftHalf());
  gl::ItemBufferRenderer rb(*b, leftHalf());
  for (int k = 0; k < 3; ++k) {
    CAPTURE(k);
    checkDraws(*ra);
    checkDraws(rb);
  }
  // The first-made one goes while the second is current.
  ra.reset();
  a.reset();
  checkDraws(rb);
}

TEST_CASE("gl contexts: one after another, many times, beside the suite's own") {
  gl::ItemBufferRenderer suite(test::testContext(), leftHalf());
  for (int k = 0; k < 6; ++k) {
    CAPTURE(k);
    auto c = test::makeTestContext();
    gl::ItemBufferRenderer r(*c, leftHalf());
    checkDraws(r);
  }
  checkDraws(suite);
}
