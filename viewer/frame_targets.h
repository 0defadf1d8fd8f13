#pragma once
// The viewer's framebuffers, all the window's size: the HDR frame (RGBA32F texture: RGB
// luminance, A the scalar shown in false colour and read under the cursor; 32-bit float depth,
// reversed Z), the finished frame (RGBA8 texture sharing that depth, so overlays of scene points
// are hidden behind surfaces) and the picking buffer (R32UI triangle numbers, its own depth).
#include <cstdint>

#include <glm/glm.hpp>

#include "gl/context.h"
#include "io/images.h"

namespace dayflux::viewer {

class FrameTargets {
 public:
  explicit FrameTargets(gl::Context& context);
  ~FrameTargets();
  FrameTargets(const FrameTargets&) = delete;
  FrameTargets& operator=(const FrameTargets&) = delete;

  // Makes every buffer width x height (a no-op when it already is). Throws InternalError.
  void resize(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }

  unsigned hdrFramebuffer() const { return hdr_fbo_; }
  unsigned hdrTexture() const { return hdr_texture_; }
  unsigned frameFramebuffer() const { return frame_fbo_; }
  unsigned frameTexture() const { return frame_texture_; }
  unsigned pickFramebuffer() const { return pick_fbo_; }

  // Pixels are addressed from the top-left, as pictures are.
  glm::vec4 hdrPixel(int x, int y) const;
  uint32_t pickPixel(int x, int y) const;
  // The HDR frame's RGB (luminance) and its scalar, row 0 at the top.
  FloatImage hdrLuminance() const;
  FloatImage hdrScalar() const;  // invalid where the scalar is negative (no surface)
  RgbaImage frame() const;       // opaque

  gl::Context& context() { return context_; }

 private:
  std::vector<float> readHdr() const;
  gl::Context& context_;
  int width_ = 0, height_ = 0;
  unsigned hdr_fbo_ = 0, hdr_texture_ = 0, depth_rb_ = 0;
  unsigned frame_fbo_ = 0, frame_texture_ = 0;
  unsigned pick_fbo_ = 0, pick_rb_ = 0, pick_depth_rb_ = 0;
};

}  // namespace dayflux::viewer
