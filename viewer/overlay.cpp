#include "viewer/overlay.h"

#include <algorithm>
#include <cstring>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#include <stb/stb_easy_font.h>
#pragma GCC diagnostic pop

#include "gl/item_buffer.h"
#include "viewer_shaders.h"

namespace dayflux::viewer {

namespace {
std::string printableText(const std::string& s) {
  std::string out = s;
  for (char& c : out) {
    if (c < 32 || c > 126) c = '?';
  }
  return out;
}
}  // namespace

float textWidth(const std::string& text, float scale) {
  std::string t = printableText(text);
  return float(stb_easy_font_width(t.data())) * scale;
}

Overlay::Overlay(gl::Context& context) : context_(context) {
  const gl::Api& gl = context_.api();
  program_ = gl::buildProgram(gl, shaders::overlay_vert, shaders::overlay_frag);
  gl.GenVertexArrays(1, &vao_);
  gl.GenBuffers(1, &vbo_);
  gl.BindVertexArray(vao_);
  gl.BindBuffer(GL_ARRAY_BUFFER, vbo_);
  gl.VertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<const void*>(0));
  gl.VertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<const void*>(16));
  gl.VertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<const void*>(32));
  for (GLuint a = 0; a < 3; ++a) gl.EnableVertexAttribArray(a);
  gl.BindVertexArray(0);
  gl.BindBuffer(GL_ARRAY_BUFFER, 0);
}

Overlay::~Overlay() {
  const gl::Api& gl = context_.api();
  gl.DeleteProgram(program_);
  gl.DeleteVertexArrays(1, &vao_);
  gl.DeleteBuffers(1, &vbo_);
}

void Overlay::begin(int width, int height, const glm::dmat4& view_projection) {
  width_ = std::max(1, width);
  height_ = std::max(1, height);
  view_projection_ = view_projection;
  scene_triangles_.clear();
  scene_lines_.clear();
  triangles_.clear();
  picture_vertices_.clear();
  pictures_.clear();
}

glm::vec4 Overlay::pixelToClip(float x, float y) const {
  return {2.0f * x / float(width_) - 1.0f, 1.0f - 2.0f * y / float(height_), 0.0f, 1.0f};
}

void Overlay::quad(std::vector<Vertex>& out, const glm::vec4 c[4], Rgba colour) {
  const float uv[4][2] = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
  for (int k : {0, 1, 2, 0, 2, 3}) {
    Vertex v{};
    std::memcpy(v.clip, &c[k][0], sizeof v.clip);
    v.rgba[0] = colour.r;
    v.rgba[1] = colour.g;
    v.rgba[2] = colour.b;
    v.rgba[3] = colour.a;
    v.uv[0] = uv[k][0];
    v.uv[1] = uv[k][1];
    out.push_back(v);
  }
}

void Overlay::rect(float x, float y, float w, float h, Rgba colour) {
  if (w <= 0 || h <= 0) return;
  const glm::vec4 c[4] = {pixelToClip(x, y + h), pixelToClip(x + w, y + h), pixelToClip(x + w, y),
                          pixelToClip(x, y)};
  quad(triangles_, c, colour);
}

void Overlay::frameRect(float x, float y, float w, float h, Rgba colour) {
  rect(x - 1, y - 1, w + 2, 1, colour);
  rect(x - 1, y + h, w + 2, 1, colour);
  rect(x - 1, y, 1, h, colour);
  rect(x + w, y, 1, h, colour);
}

namespace {
// stb_easy_font's quads for `text` at the origin, in font units: (x0, y0, x1, y1) each.
std::vector<glm::vec4> glyphQuads(const std::string& text) {
  std::string t = printableText(text);
  std::vector<glm::vec4> out;
  std::vector<char> buffer(t.size() * 1024 + 64);  // up to 16 quads of 64 bytes a glyph
  const int quads = stb_easy_font_print(0, 0, t.data(), nullptr, buffer.data(), int(buffer.size()));
  for (int q = 0; q < quads; ++q) {
    float v0[2], v2[2];  // vertices 0 and 2 are opposite corners of the axis-aligned quad
    std::memcpy(v0, buffer.data() + q * 64, sizeof v0);
    std::memcpy(v2, buffer.data() + q * 64 + 32, sizeof v2);
    out.push_back({v0[0], v0[1], v2[0], v2[1]});
  }
  return out;
}
}  // namespace

float Overlay::text(float x, float y, const std::string& s, float scale, Rgba colour) {
  for (const glm::vec4& q : glyphQuads(s)) {
    rect(x + q.x * scale, y + q.y * scale, (q.z - q.x) * scale, (q.w - q.y) * scale, colour);
  }
  return textWidth(s, scale);
}

void Overlay::image(unsigned texture, float x, float y, float w, float h) {
  const glm::vec4 c[4] = {pixelToClip(x, y + h), pixelToClip(x + w, y + h), pixelToClip(x + w, y),
                          pixelToClip(x, y)};
  pictures_.push_back({texture, picture_vertices_.size(), triangles_.size()});
  quad(picture_vertices_, c, Rgba{1, 1, 1, 1});
}

bool Overlay::projects(const glm::dvec3& p, glm::dvec2& pixel) const {
  const glm::dvec4 c = view_projection_ * glm::dvec4(p, 1.0);
  if (c.w <= 1e-9) return false;
  const glm::dvec3 ndc = glm::dvec3(c) / c.w;
  if (ndc.x < -1 || ndc.x > 1 || ndc.y < -1 || ndc.y > 1) return false;
  pixel = {(ndc.x + 1) * 0.5 * width_, (1 - ndc.y) * 0.5 * height_};
  return true;
}

void Overlay::line(const glm::dvec3& a, const glm::dvec3& b, Rgba colour) {
  for (const glm::dvec3& p : {a, b}) {
    glm::dvec4 c = view_projection_ * glm::dvec4(p, 1.0);
    c.z *= 1.002;  // just in front of the surface it lies on (reversed Z: larger is nearer)
    Vertex v{};
    v.clip[0] = float(c.x);
    v.clip[1] = float(c.y);
    v.clip[2] = float(c.z);
    v.clip[3] = float(c.w);
    v.rgba[0] = colour.r;
    v.rgba[1] = colour.g;
    v.rgba[2] = colour.b;
    v.rgba[3] = colour.a;
    scene_lines_.push_back(v);
  }
}

void Overlay::rectAt(const glm::dvec3& p, float dx, float dy, float w, float h, Rgba colour) {
  const glm::dvec4 c = view_projection_ * glm::dvec4(p, 1.0);
  if (c.w <= 1e-9) return;
  const float z = float(std::min(1.0, c.z / c.w * 1.002));
  const float x0 = float(c.x / c.w) + 2 * dx / float(width_), y0 = float(c.y / c.w) - 2 * dy / float(height_);
  const float x1 = x0 + 2 * w / float(width_), y1 = y0 - 2 * h / float(height_);
  const glm::vec4 q[4] = {{x0, y1, z, 1}, {x1, y1, z, 1}, {x1, y0, z, 1}, {x0, y0, z, 1}};
  quad(scene_triangles_, q, colour);
}

void Overlay::textAt(const glm::dvec3& p, float dx, float dy, const std::string& s, float scale,
                     Rgba colour) {
  for (const glm::vec4& q : glyphQuads(s)) {
    rectAt(p, dx + q.x * scale, dy + q.y * scale, (q.z - q.x) * scale, (q.w - q.y) * scale, colour);
  }
}

void Overlay::drawVertices(const std::vector<Vertex>& v, GLenum mode) {
  if (v.empty()) return;
  const gl::Api& gl = context_.api();
  gl.BindBuffer(GL_ARRAY_BUFFER, vbo_);
  gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(v.size() * sizeof(Vertex)), v.data(), GL_STREAM_DRAW);
  gl.DrawArrays(mode, 0, GLsizei(v.size()));
}

void Overlay::flush(FrameTargets& targets) {
  const gl::Api& gl = context_.api();
  gl.BindFramebuffer(GL_FRAMEBUFFER, targets.frameFramebuffer());
  gl.Viewport(0, 0, targets.width(), targets.height());
  gl.Disable(GL_SCISSOR_TEST);
  gl.Disable(GL_CULL_FACE);
  gl.ClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  gl.Enable(GL_BLEND);
  gl.BlendEquation(GL_FUNC_ADD);
  gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl.UseProgram(program_);
  gl.BindVertexArray(vao_);
  const GLint textured = gl.GetUniformLocation(program_, "textured");
  gl.Uniform1i(textured, 0);
  gl.Uniform1i(gl.GetUniformLocation(program_, "image"), 0);
  // Scene marks: tested against the scene's depth, not written into it.
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_GEQUAL);
  gl.DepthMask(GL_FALSE);
  drawVertices(scene_lines_, GL_LINES);
  drawVertices(scene_triangles_, GL_TRIANGLES);
  gl.Disable(GL_DEPTH_TEST);
  // Pixel marks and pictures in the order given.
  const GLsizeiptr picture_bytes = GLsizeiptr(picture_vertices_.size() * sizeof(Vertex));
  const GLsizeiptr mark_bytes = GLsizeiptr(triangles_.size() * sizeof(Vertex));
  gl.BindBuffer(GL_ARRAY_BUFFER, vbo_);
  gl.BufferData(GL_ARRAY_BUFFER, picture_bytes + mark_bytes, nullptr, GL_STREAM_DRAW);
  if (picture_bytes) gl.BufferSubData(GL_ARRAY_BUFFER, 0, picture_bytes, picture_vertices_.data());
  if (mark_bytes) gl.BufferSubData(GL_ARRAY_BUFFER, picture_bytes, mark_bytes, triangles_.data());
  const GLint marks_first = GLint(picture_vertices_.size());
  size_t drawn = 0;
  auto marksUpTo = [&](size_t end) {
    if (end > drawn) gl.DrawArrays(GL_TRIANGLES, marks_first + GLint(drawn), GLsizei(end - drawn));
    drawn = std::max(drawn, end);
  };
  gl.ActiveTexture(GL_TEXTURE0);
  for (const Picture& p : pictures_) {
    marksUpTo(p.before_marks);
    gl.Uniform1i(textured, 1);
    gl.BindTexture(GL_TEXTURE_2D, p.texture);
    gl.DrawArrays(GL_TRIANGLES, GLint(p.first), 6);
    gl.BindTexture(GL_TEXTURE_2D, 0);
    gl.Uniform1i(textured, 0);
  }
  marksUpTo(triangles_.size());
  gl.DepthMask(GL_TRUE);
  gl.Disable(GL_BLEND);
  gl.BindVertexArray(0);
  gl.BindBuffer(GL_ARRAY_BUFFER, 0);
}

unsigned Overlay::upload(const RgbaImage& image, unsigned texture) {
  const gl::Api& gl = context_.api();
  if (!texture) gl.GenTextures(1, &texture);
  gl.BindTexture(GL_TEXTURE_2D, texture);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                image.rgba.data());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl.BindTexture(GL_TEXTURE_2D, 0);
  return texture;
}

void Overlay::release(unsigned texture) {
  if (texture) context_.api().DeleteTextures(1, &texture);
}

}  // namespace dayflux::viewer
