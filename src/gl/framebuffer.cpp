#include "gl/framebuffer.h"

#include <string>

#include "core/error.h"

namespace dayflux::gl {

Framebuffer::~Framebuffer() {
  const Api& gl = context_.api();
  if (fbo_) gl.DeleteFramebuffers(1, &fbo_);
  if (colour_) gl.DeleteRenderbuffers(1, &colour_);
  if (depth_) gl.DeleteRenderbuffers(1, &depth_);
}

void Framebuffer::bind(int width, int height) {
  const Api& gl = context_.api();
  if (!fbo_ || width != width_ || height != height_) {
    if (!fbo_) {
      gl.GenFramebuffers(1, &fbo_);
      gl.GenRenderbuffers(1, &colour_);
      gl.GenRenderbuffers(1, &depth_);
    }
    gl.BindRenderbuffer(GL_RENDERBUFFER, colour_);
    gl.RenderbufferStorage(GL_RENDERBUFFER, format_, width, height);
    gl.BindRenderbuffer(GL_RENDERBUFFER, depth_);
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
    const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      throw InternalError("framebuffer " + std::to_string(width) + "x" + std::to_string(height) +
                          " incomplete (status " + std::to_string(status) + ")");
    }
    width_ = width;
    height_ = height;
  }
  gl.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  const GLenum draw_buffer = GL_COLOR_ATTACHMENT0;
  gl.DrawBuffers(1, &draw_buffer);
  gl.Viewport(0, 0, width, height);
}

}  // namespace dayflux::gl
