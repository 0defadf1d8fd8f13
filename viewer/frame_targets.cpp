#include "viewer/frame_targets.h"

#include <algorithm>
#include <string>
#include <vector>

#include "core/error.h"

namespace dayflux::viewer {

FrameTargets::FrameTargets(gl::Context& context) : context_(context) {
  const gl::Api& gl = context_.api();
  gl.GenFramebuffers(1, &hdr_fbo_);
  gl.GenFramebuffers(1, &frame_fbo_);
  gl.GenFramebuffers(1, &pick_fbo_);
  gl.GenTextures(1, &hdr_texture_);
  gl.GenTextures(1, &frame_texture_);
  gl.GenRenderbuffers(1, &depth_rb_);
  gl.GenRenderbuffers(1, &pick_rb_);
  gl.GenRenderbuffers(1, &pick_depth_rb_);
}

FrameTargets::~FrameTargets() {
  const gl::Api& gl = context_.api();
  for (unsigned f : {hdr_fbo_, frame_fbo_, pick_fbo_}) gl.DeleteFramebuffers(1, &f);
  for (unsigned t : {hdr_texture_, frame_texture_}) gl.DeleteTextures(1, &t);
  for (unsigned r : {depth_rb_, pick_rb_, pick_depth_rb_}) gl.DeleteRenderbuffers(1, &r);
}

void FrameTargets::resize(int width, int height) {
  if (width == width_ && height == height_) return;
  if (width < 1 || height < 1 || width > 16384 || height > 16384) {
    throw InternalError("frame size " + std::to_string(width) + "x" + std::to_string(height) +
                        " out of range");
  }
  const gl::Api& gl = context_.api();
  auto texture = [&](unsigned t, GLenum internal, GLenum format, GLenum type) {
    gl.BindTexture(GL_TEXTURE_2D, t);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GLint(internal), width, height, 0, format, type, nullptr);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  };
  texture(hdr_texture_, GL_RGBA32F, GL_RGBA, GL_FLOAT);
  texture(frame_texture_, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE);
  gl.BindTexture(GL_TEXTURE_2D, 0);
  auto storage = [&](unsigned rb, GLenum format) {
    gl.BindRenderbuffer(GL_RENDERBUFFER, rb);
    gl.RenderbufferStorage(GL_RENDERBUFFER, format, width, height);
  };
  storage(depth_rb_, GL_DEPTH_COMPONENT32F);
  storage(pick_rb_, GL_R32UI);
  storage(pick_depth_rb_, GL_DEPTH_COMPONENT32F);
  auto complete = [&](const char* what) {
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw InternalError(std::string("viewer ") + what + " framebuffer " + std::to_string(width) +
                          "x" + std::to_string(height) + " incomplete");
    }
  };
  gl.BindFramebuffer(GL_FRAMEBUFFER, hdr_fbo_);
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, hdr_texture_, 0);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb_);
  complete("HDR");
  gl.BindFramebuffer(GL_FRAMEBUFFER, frame_fbo_);
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, frame_texture_, 0);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb_);
  complete("frame");
  gl.BindFramebuffer(GL_FRAMEBUFFER, pick_fbo_);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, pick_rb_);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, pick_depth_rb_);
  complete("picking");
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  width_ = width;
  height_ = height;
}

glm::vec4 FrameTargets::hdrPixel(int x, int y) const {
  glm::vec4 p(0, 0, 0, -1);
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return p;
  const gl::Api& gl = context_.api();
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, hdr_fbo_);
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
  gl.ReadPixels(x, height_ - 1 - y, 1, 1, GL_RGBA, GL_FLOAT, &p[0]);
  return p;
}

uint32_t FrameTargets::pickPixel(int x, int y) const {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return 0;
  const gl::Api& gl = context_.api();
  uint32_t id = 0;
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, pick_fbo_);
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
  gl.ReadPixels(x, height_ - 1 - y, 1, 1, GL_RED_INTEGER, GL_UNSIGNED_INT, &id);
  return id;
}

std::vector<float> FrameTargets::readHdr() const {
  const gl::Api& gl = context_.api();
  std::vector<float> rgba(size_t(width_) * height_ * 4);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, hdr_fbo_);
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
  gl.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, rgba.data());
  return rgba;
}

FloatImage FrameTargets::hdrLuminance() const {
  const std::vector<float> rgba = readHdr();
  FloatImage image;
  image.width = width_;
  image.height = height_;
  image.channels = 3;
  image.pixels.resize(size_t(width_) * height_ * 3);
  for (int y = 0; y < height_; ++y) {
    const float* row = &rgba[size_t(height_ - 1 - y) * width_ * 4];
    for (int x = 0; x < width_; ++x) {
      for (int c = 0; c < 3; ++c) image.pixels[(size_t(y) * width_ + x) * 3 + c] = row[x * 4 + c];
    }
  }
  return image;
}

FloatImage FrameTargets::hdrScalar() const {
  const std::vector<float> rgba = readHdr();
  FloatImage image;
  image.width = width_;
  image.height = height_;
  image.channels = 1;
  image.pixels.resize(size_t(width_) * height_);
  image.valid.resize(size_t(width_) * height_);
  for (int y = 0; y < height_; ++y) {
    const float* row = &rgba[size_t(height_ - 1 - y) * width_ * 4];
    for (int x = 0; x < width_; ++x) {
      const float a = row[x * 4 + 3];
      image.pixels[size_t(y) * width_ + x] = a;
      image.valid[size_t(y) * width_ + x] = a >= 0 ? 1 : 0;
    }
  }
  return image;
}

RgbaImage FrameTargets::frame() const {
  const gl::Api& gl = context_.api();
  RgbaImage image;
  image.width = width_;
  image.height = height_;
  std::vector<uint8_t> rgba(size_t(width_) * height_ * 4);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, frame_fbo_);
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  image.rgba.resize(rgba.size());
  for (int y = 0; y < height_; ++y) {
    std::copy_n(&rgba[size_t(height_ - 1 - y) * width_ * 4], size_t(width_) * 4,
                &image.rgba[size_t(y) * width_ * 4]);
  }
  for (size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
  return image;
}

}  // namespace dayflux::viewer
