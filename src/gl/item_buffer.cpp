#include "gl/item_buffer.h"

#include <algorithm>
#include <numeric>
#include <string>

#include "core/error.h"
#include "dayflux_shaders.h"

namespace dayflux::gl {

namespace {
void compileStage(const Api& gl, unsigned shader, const char* source, const char* stage) {
  gl.ShaderSource(shader, 1, &source, nullptr);
  gl.CompileShader(shader);
  GLint ok = 0;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
    throw InternalError(std::string("GL ") + stage + " shader did not compile: " + log);
  }
}
}  // namespace

unsigned buildProgram(const Api& gl, const char* vertex_source, const char* fragment_source) {
  const unsigned vs = gl.CreateShader(GL_VERTEX_SHADER);
  const unsigned fs = gl.CreateShader(GL_FRAGMENT_SHADER);
  compileStage(gl, vs, vertex_source, "vertex");
  compileStage(gl, fs, fragment_source, "fragment");
  const unsigned program = gl.CreateProgram();
  gl.AttachShader(program, vs);
  gl.AttachShader(program, fs);
  gl.LinkProgram(program);
  gl.DeleteShader(vs);
  gl.DeleteShader(fs);
  GLint ok = 0;
  gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    gl.GetProgramInfoLog(program, sizeof log, nullptr, log);
    throw InternalError(std::string("GL program did not link: ") + log);
  }
  return program;
}

glm::dmat4 reversedPerspective(double u0, double u1, double v0, double v1, double near) {
  // x_ndc = (2 (x / -z) - (u1 + u0)) / (u1 - u0); depth = near / -z.
  glm::dmat4 m(0.0);
  m[0][0] = 2.0 / (u1 - u0);
  m[2][0] = (u1 + u0) / (u1 - u0);
  m[1][1] = 2.0 / (v1 - v0);
  m[2][1] = (v1 + v0) / (v1 - v0);
  m[3][2] = near;
  m[2][3] = -1.0;
  return m;
}

glm::dmat4 reversedOrtho(double u0, double u1, double v0, double v1, double near, double far) {
  glm::dmat4 m(1.0);
  m[0][0] = 2.0 / (u1 - u0);
  m[3][0] = -(u1 + u0) / (u1 - u0);
  m[1][1] = 2.0 / (v1 - v0);
  m[3][1] = -(v1 + v0) / (v1 - v0);
  // depth = (far - d) / (far - near) with d = -z.
  m[2][2] = 1.0 / (far - near);
  m[3][2] = far / (far - near);
  return m;
}

glm::dmat4 cameraMatrix(const glm::dvec3& eye, const glm::dvec3& right, const glm::dvec3& up,
                        const glm::dvec3& forward) {
  glm::dmat4 m(1.0);
  for (int i = 0; i < 3; ++i) {
    m[i][0] = right[i];
    m[i][1] = up[i];
    m[i][2] = -forward[i];
  }
  m[3][0] = -glm::dot(right, eye);
  m[3][1] = -glm::dot(up, eye);
  m[3][2] = glm::dot(forward, eye);
  return m;
}

ItemBufferRenderer::ItemBufferRenderer(Context& context, const ItemGeometry& geometry)
    : context_(context),
      target_(context, GL_R32UI),
      cull_groups_(geometry.cull_groups),
      back_face_push_(geometry.back_face_push) {
  const Api& gl = context_.api();
  const size_t tri_count = geometry.ids.size();
  DAYFLUX_CHECK_EQ(geometry.corners.size(), 3 * tri_count);
  DAYFLUX_CHECK_EQ(geometry.groups.size(), tri_count);
  triangle_count_ = tri_count;

  // Positions go to the GPU relative to the middle of the scene, so float keeps sub-millimetre
  // precision for any site a building sits on.
  glm::dvec3 lo(1e300), hi(-1e300);
  for (const auto& p : geometry.corners) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  origin_ = tri_count ? 0.5 * (lo + hi) : glm::dvec3(0.0);

  std::vector<uint32_t> order(tri_count);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](uint32_t a, uint32_t b) { return geometry.groups[a] < geometry.groups[b]; });
  struct Vertex {
    float x, y, z;
    float a, b;
    uint32_t id, base, divisions, flags;
  };
  std::vector<Vertex> vertices;
  vertices.reserve(3 * tri_count);
  for (size_t k = 0; k < tri_count; ++k) {
    const uint32_t t = order[k];
    const uint8_t g = geometry.groups[t];
    DAYFLUX_CHECK_LT(g, 32);
    if (ranges_.empty() || ranges_.back().group != g) ranges_.push_back({g, int(3 * k), 0, 0, 0});
    ranges_.back().count += 3;
    for (int c = 0; c < 3; ++c) {
      const glm::dvec3 p = geometry.corners[3 * t + c] - origin_;
      const glm::vec2 l = geometry.locate.empty() ? glm::vec2(0) : geometry.locate[3 * t + c];
      vertices.push_back({float(p.x), float(p.y), float(p.z), l.x, l.y, geometry.ids[t],
                          geometry.base.empty() ? 0u : geometry.base[t],
                          geometry.divisions.empty() ? (1u | 1u << 16) : geometry.divisions[t],
                          geometry.flags.empty() ? 0u : uint32_t(geometry.flags[t])});
    }
  }

  constexpr int kClusterTriangles = 96;
  for (Range& r : ranges_) {
    r.first_cluster = clusters_.size();
    for (int v = r.first; v < r.first + r.count; v += 3 * kClusterTriangles) {
      Cluster c{v, std::min(3 * kClusterTriangles, r.first + r.count - v), glm::vec3(1e30f),
                glm::vec3(-1e30f)};
      for (int k = c.first; k < c.first + c.count; ++k) {
        const glm::vec3 p(vertices[size_t(k)].x, vertices[size_t(k)].y, vertices[size_t(k)].z);
        c.lo = glm::min(c.lo, p);
        c.hi = glm::max(c.hi, p);
      }
      clusters_.push_back(c);
    }
    r.cluster_count = clusters_.size() - r.first_cluster;
  }

  program_ = buildProgram(gl, shaders::item_buffer_vert, shaders::item_buffer_frag);
  view_projection_location_ = gl.GetUniformLocation(program_, "view_projection");
  resolve_location_ = gl.GetUniformLocation(program_, "resolve_roles");
  table_location_ = gl.GetUniformLocation(program_, "triangle_table");
  back_push_location_ = gl.GetUniformLocation(program_, "back_push");
  ortho_depth_location_ = gl.GetUniformLocation(program_, "ortho_depth_per_metre");
  yielding_location_ = gl.GetUniformLocation(program_, "yielding_roles");
  // The triangle grids' sub-item table, as a buffer texture (one entry even when empty: a
  // zero-sized buffer texture is not allowed).
  std::vector<uint32_t> table = geometry.table;
  if (table.empty()) table.push_back(0);
  gl.GenBuffers(1, &table_buffer_);
  gl.BindBuffer(GL_TEXTURE_BUFFER, table_buffer_);
  gl.BufferData(GL_TEXTURE_BUFFER, GLsizeiptr(table.size() * sizeof(uint32_t)), table.data(),
                GL_STATIC_DRAW);
  gl.GenTextures(1, &table_texture_);
  gl.BindTexture(GL_TEXTURE_BUFFER, table_texture_);
  gl.TexBuffer(GL_TEXTURE_BUFFER, GL_R32UI, table_buffer_);
  gl.BindTexture(GL_TEXTURE_BUFFER, 0);
  gl.BindBuffer(GL_TEXTURE_BUFFER, 0);
  gl.GenVertexArrays(1, &vao_);
  gl.BindVertexArray(vao_);
  gl.GenBuffers(1, &vbo_);
  gl.BindBuffer(GL_ARRAY_BUFFER, vbo_);
  gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(Vertex)), vertices.data(),
                GL_STATIC_DRAW);
  auto offset = [](size_t o) { return reinterpret_cast<const void*>(o); };
  gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), nullptr);
  gl.VertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex), offset(offsetof(Vertex, a)));
  gl.VertexAttribIPointer(2, 1, GL_UNSIGNED_INT, sizeof(Vertex), offset(offsetof(Vertex, id)));
  gl.VertexAttribIPointer(3, 1, GL_UNSIGNED_INT, sizeof(Vertex), offset(offsetof(Vertex, base)));
  gl.VertexAttribIPointer(4, 1, GL_UNSIGNED_INT, sizeof(Vertex),
                          offset(offsetof(Vertex, divisions)));
  gl.VertexAttribIPointer(5, 1, GL_UNSIGNED_INT, sizeof(Vertex), offset(offsetof(Vertex, flags)));
  for (unsigned a = 0; a < 6; ++a) gl.EnableVertexAttribArray(a);
  gl.BindVertexArray(0);
}

ItemBufferRenderer::~ItemBufferRenderer() {
  const Api& gl = context_.api();
  if (vbo_) gl.DeleteBuffers(1, &vbo_);
  if (table_texture_) gl.DeleteTextures(1, &table_texture_);
  if (table_buffer_) gl.DeleteBuffers(1, &table_buffer_);
  if (vao_) gl.DeleteVertexArrays(1, &vao_);
  if (program_) gl.DeleteProgram(program_);
}

void ItemBufferRenderer::render(const std::vector<View>& views, int width, int height,
                                uint32_t group_mask, uint32_t resolve_roles,
                                uint32_t yielding_roles, std::vector<uint32_t>& ids) {
  const Api& gl = context_.api();
  target_.bind(width, height);
  gl.Disable(GL_SCISSOR_TEST);
  const GLuint zero[4] = {0, 0, 0, 0};
  gl.ClearBufferuiv(GL_COLOR, 0, zero);
  const GLfloat far_depth = 0.0f;
  gl.ClearBufferfv(GL_DEPTH, 0, &far_depth);

  gl.ClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_GREATER);
  gl.DepthMask(GL_TRUE);
  gl.Enable(GL_SCISSOR_TEST);
  gl.FrontFace(GL_CCW);
  gl.CullFace(GL_BACK);
  gl.UseProgram(program_);
  gl.Uniform1ui(resolve_location_, resolve_roles);
  gl.Uniform1f(back_push_location_, float(back_face_push_));
  gl.Uniform1ui(yielding_location_, yielding_roles);
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_BUFFER, table_texture_);
  gl.Uniform1i(table_location_, 0);
  gl.BindVertexArray(vao_);
  glm::dmat4 to_origin(1.0);
  to_origin[3] = glm::dvec4(origin_, 1.0);
  for (const View& view : views) {
    gl.Viewport(view.x, view.y, view.width, view.height);
    gl.Scissor(view.x, view.y, view.width, view.height);
    const glm::dmat4 clip = view.view_projection * to_origin;
    const glm::mat4 vp(clip);
    gl.UniformMatrix4fv(view_projection_location_, 1, GL_FALSE, &vp[0][0]);
    gl.Uniform1f(ortho_depth_location_, float(view.ortho_depth_per_metre));
    // Clip-space half-spaces 0 <= z <= w, -w <= x, y <= w as planes in origin-relative space.
    glm::dvec4 planes[6];
    const glm::dmat4 t = glm::transpose(clip);
    planes[0] = t[3] + t[0];
    planes[1] = t[3] - t[0];
    planes[2] = t[3] + t[1];
    planes[3] = t[3] - t[1];
    planes[4] = t[2];
    planes[5] = t[3] - t[2];
    auto outside = [&](const Cluster& c) {
      for (const auto& pl : planes) {
        // The box corner furthest along the plane normal.
        const double x = pl.x >= 0 ? c.hi.x : c.lo.x, y = pl.y >= 0 ? c.hi.y : c.lo.y,
                     z = pl.z >= 0 ? c.hi.z : c.lo.z;
        if (pl.x * x + pl.y * y + pl.z * z + pl.w < 0) return true;
      }
      return false;
    };
    for (const Range& r : ranges_) {
      if (!(group_mask & (1u << r.group))) continue;
      draw_first_.clear();
      draw_count_.clear();
      for (size_t k = r.first_cluster; k < r.first_cluster + r.cluster_count; ++k) {
        const Cluster& c = clusters_[k];
        if (outside(c)) continue;
        if (!draw_first_.empty() && draw_first_.back() + draw_count_.back() == c.first) {
          draw_count_.back() += c.count;
        } else {
          draw_first_.push_back(c.first);
          draw_count_.push_back(c.count);
        }
      }
      if (draw_first_.empty()) continue;
      if (cull_groups_ & (1u << r.group)) {
        gl.Enable(GL_CULL_FACE);
      } else {
        gl.Disable(GL_CULL_FACE);
      }
      gl.MultiDrawArrays(GL_TRIANGLES, draw_first_.data(), draw_count_.data(),
                         GLsizei(draw_first_.size()));
    }
  }
  gl.Disable(GL_SCISSOR_TEST);
  ids.resize(size_t(width) * size_t(height));
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
  gl.ReadPixels(0, 0, width, height, GL_RED_INTEGER, GL_UNSIGNED_INT, ids.data());
  const GLenum err = gl.GetError();
  if (err != GL_NO_ERROR) throw InternalError("GL error " + std::to_string(err) + " in item buffer");
}

}  // namespace dayflux::gl
