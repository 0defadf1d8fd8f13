#pragma once
// An offscreen render target: one colour renderbuffer of a given format and a 32-bit float
// depth buffer, resized on demand. The item buffers (R32UI) and the renderings (RGBA32F) both
// draw into one.
#include "gl/context.h"

namespace dayflux::gl {

class Framebuffer {
 public:
  Framebuffer(Context& context, GLenum colour_format) : context_(context), format_(colour_format) {}
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  // Makes it width x height (reallocating only when the size changes) and binds it, drawing
  // into its colour attachment. Throws InternalError when the driver refuses it.
  void bind(int width, int height);

 private:
  Context& context_;
  GLenum format_;
  unsigned fbo_ = 0, colour_ = 0, depth_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace dayflux::gl
