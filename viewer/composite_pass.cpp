#include "viewer/composite_pass.h"

#include <cmath>
#include <vector>

#include "dayflux_shaders.h"
#include "gl/item_buffer.h"
#include "io/images.h"
#include "viewer_shaders.h"

namespace dayflux::viewer {

std::vector<float> toneTable() {
  std::vector<float> t(kToneSize);
  for (int i = 0; i < kToneSize; ++i) {
    const double u = double(i) / (kToneSize - 1), x = kToneTop * u * u;
    const double v = 1 - std::exp(-x);
    t[size_t(i)] = float(v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055);
  }
  return t;
}

CompositePass::CompositePass(gl::Context& context) : context_(context) {
  const gl::Api& gl = context_.api();
  tone_program_ = gl::buildProgram(gl, shaders::view_sky_vert, shaders::walk_tone_frag);
  false_colour_program_ = gl::buildProgram(gl, shaders::view_sky_vert, shaders::walk_composite_frag);
  gl.GenVertexArrays(1, &vao_);
  std::vector<uint8_t> table;
  for (int i = 0; i < 256; ++i) {
    const Rgb8 c = colourMap(i / 255.0);
    table.insert(table.end(), {c.r, c.g, c.b, 255});
  }
  gl.GenTextures(1, &colour_map_);
  gl.BindTexture(GL_TEXTURE_2D, colour_map_);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 256, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, table.data());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl.BindTexture(GL_TEXTURE_2D, 0);
  const std::vector<float> tone = toneTable();
  gl.GenBuffers(1, &tone_buffer_);
  gl.BindBuffer(GL_TEXTURE_BUFFER, tone_buffer_);
  gl.BufferData(GL_TEXTURE_BUFFER, GLsizeiptr(tone.size() * 4), tone.data(), GL_STATIC_DRAW);
  gl.GenTextures(1, &tone_texture_);
  gl.BindTexture(GL_TEXTURE_BUFFER, tone_texture_);
  gl.TexBuffer(GL_TEXTURE_BUFFER, GL_R32F, tone_buffer_);
  gl.BindTexture(GL_TEXTURE_BUFFER, 0);
  gl.BindBuffer(GL_TEXTURE_BUFFER, 0);
}

CompositePass::~CompositePass() {
  const gl::Api& gl = context_.api();
  for (unsigned p : {tone_program_, false_colour_program_}) gl.DeleteProgram(p);
  gl.DeleteVertexArrays(1, &vao_);
  gl.DeleteTextures(1, &colour_map_);
  gl.DeleteTextures(1, &tone_texture_);
  gl.DeleteBuffers(1, &tone_buffer_);
}

void CompositePass::composite(FrameTargets& targets, const DisplayScale& display) {
  const gl::Api& gl = context_.api();
  gl.BindFramebuffer(GL_FRAMEBUFFER, targets.frameFramebuffer());
  const GLenum draw_buffer = GL_COLOR_ATTACHMENT0;
  gl.DrawBuffers(1, &draw_buffer);
  gl.Viewport(0, 0, targets.width(), targets.height());
  gl.Disable(GL_SCISSOR_TEST);
  gl.Disable(GL_DEPTH_TEST);
  gl.Disable(GL_BLEND);
  gl.Disable(GL_CULL_FACE);
  // One program a view, each with only what it needs.
  const unsigned p = display.false_colour ? false_colour_program_ : tone_program_;
  gl.UseProgram(p);
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, targets.hdrTexture());
  gl.Uniform1i(gl.GetUniformLocation(p, "hdr"), 0);
  if (display.false_colour) {
    gl.Uniform1i(gl.GetUniformLocation(p, "log_scale"), display.scale.log ? 1 : 0);
    gl.Uniform1f(gl.GetUniformLocation(p, "range_min"), float(display.scale.min));
    gl.Uniform1f(gl.GetUniformLocation(p, "range_max"), float(display.scale.max));
    gl.Uniform1i(gl.GetUniformLocation(p, "frame_height"), targets.height());
    gl.ActiveTexture(GL_TEXTURE1);
    gl.BindTexture(GL_TEXTURE_2D, colour_map_);
    gl.Uniform1i(gl.GetUniformLocation(p, "colour_map"), 1);
  } else {
    gl.Uniform1f(gl.GetUniformLocation(p, "exposure"), float(display.exposure));
    gl.ActiveTexture(GL_TEXTURE2);
    gl.BindTexture(GL_TEXTURE_BUFFER, tone_texture_);
    gl.Uniform1i(gl.GetUniformLocation(p, "tone"), 2);
    gl.Uniform1i(gl.GetUniformLocation(p, "tone_size"), kToneSize);
    gl.Uniform1f(gl.GetUniformLocation(p, "tone_top"), float(kToneTop));
  }
  gl.BindVertexArray(vao_);
  gl.DrawArrays(GL_TRIANGLES, 0, 3);
  gl.BindVertexArray(0);
  gl.BindTexture(GL_TEXTURE_BUFFER, 0);
  gl.ActiveTexture(GL_TEXTURE1);
  gl.BindTexture(GL_TEXTURE_2D, 0);
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, 0);
}

}  // namespace dayflux::viewer
