#include "viewer/walkthrough_renderer.h"

#include <algorithm>
#include <string>

#include "core/error.h"
#include "dayflux_shaders.h"
#include "gl/item_buffer.h"
#include "viewer_shaders.h"

namespace dayflux::viewer {

namespace {

// Small enough that a run is a patch or less (culling then follows the view closely), large
// enough that the runs in view merge into a few dozen draws.
constexpr uint32_t kMaxClusterTriangles = 64;

// Splits indices [first, first + count) into runs of triangles in one plane.
template <class Cluster>
std::vector<Cluster> clustersOf(const std::vector<uint32_t>& indices, const std::vector<glm::vec3>& p,
                                uint32_t first, uint32_t count, float tolerance) {
  std::vector<Cluster> out;
  for (uint32_t i = first; i < first + count; i += 3) {
    const glm::vec3 a = p[indices[i]], b = p[indices[i + 1]], c = p[indices[i + 2]];
    const glm::vec3 cross = glm::cross(b - a, c - a);
    const float len = glm::length(cross);
    const glm::vec3 n = len > 0 ? cross / len : glm::vec3(0);
    const float d = glm::dot(n, a);
    bool join = !out.empty() && out.back().count < 3 * kMaxClusterTriangles;
    if (join && out.back().planar) {
      join = len > 0 && glm::dot(n, out.back().normal) > 0.9999f && std::abs(d - out.back().offset) < tolerance;
    } else if (join) {
      join = len == 0;  // a run of degenerate triangles stays together
    }
    if (!join) {
      Cluster k;
      k.first = i;
      k.lo = k.hi = a;
      k.normal = n;
      k.offset = d;
      k.planar = len > 0;
      out.push_back(k);
    }
    Cluster& k = out.back();
    k.count += 3;
    for (const glm::vec3& v : {a, b, c}) {
      k.lo = glm::min(k.lo, v);
      k.hi = glm::max(k.hi, v);
    }
  }
  return out;
}

}  // namespace

WalkthroughRenderer::WalkthroughRenderer(gl::Context& context, const DisplayMesh& mesh)
    : context_(context),
      vertex_count_(mesh.positions.size()),
      triangle_count_(mesh.triangleCount()) {
  const gl::Api& gl = context_.api();
  origin_ = 0.5 * (mesh.boundsLow() + mesh.boundsHigh());
  layout_.opaque_count = mesh.opaque_count;
  layout_.culled_first = mesh.culled_first;
  layout_.culled_count = mesh.culled_count;
  layout_.glass = mesh.glass;

  surface_program_ = gl::buildProgram(gl, shaders::walk_surface_vert, shaders::walk_surface_frag);
  // The per-element variant: its lookups cost every fragment, so the walkthrough goes without.
  std::string element_source = shaders::walk_surface_frag;
  element_source.insert(element_source.find('\n') + 1, "#define PER_ELEMENT 1\n");
  element_program_ = gl::buildProgram(gl, shaders::walk_surface_vert, element_source.c_str());
  glass_program_ = gl::buildProgram(gl, shaders::walk_surface_vert, shaders::view_glass_frag);
  sky_program_ = gl::buildProgram(gl, shaders::view_sky_vert, shaders::view_sky_frag);
  pick_program_ = gl::buildProgram(gl, shaders::walk_surface_vert, shaders::walk_pick_frag);

  std::vector<glm::vec3> positions;
  positions.reserve(mesh.positions.size());
  for (const auto& p : mesh.positions) positions.push_back(glm::vec3(p - origin_));
  gl.GenVertexArrays(1, &vao_);
  gl.BindVertexArray(vao_);
  auto buffer = [&](unsigned& vbo, GLuint location, int components, const void* data, size_t bytes,
                    GLenum usage) {
    gl.GenBuffers(1, &vbo);
    gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(bytes), data, usage);
    gl.VertexAttribPointer(location, components, GL_FLOAT, GL_FALSE, GLsizei(components * 4), nullptr);
    gl.EnableVertexAttribArray(location);
  };
  buffer(position_vbo_, 0, 3, positions.data(), positions.size() * 12, GL_STATIC_DRAW);
  const float tolerance = 1e-4f * std::max(1.0f, glm::length(glm::vec3(mesh.boundsHigh() - mesh.boundsLow())));
  opaque_clusters_ = clustersOf<Cluster>(mesh.indices, positions, 0, mesh.opaque_count, tolerance);
  culled_clusters_ = clustersOf<Cluster>(mesh.indices, positions, mesh.culled_first, mesh.culled_count, tolerance);
  const std::vector<float> zeros(vertex_count_ * 3, 0.0f);
  buffer(luminance_vbo_, 1, 3, zeros.data(), vertex_count_ * 12, GL_DYNAMIC_DRAW);
  buffer(illuminance_vbo_, 2, 1, zeros.data(), vertex_count_ * 4, GL_DYNAMIC_DRAW);
  gl.GenBuffers(1, &index_buffer_);
  gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffer_);
  gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * 4), mesh.indices.data(),
                GL_STATIC_DRAW);
  gl.BindVertexArray(0);

  // Triangle -> element, and one value per element, as texture buffers.
  std::vector<uint32_t> elements = mesh.triangle_element;
  if (elements.empty()) elements.push_back(kNoElement);
  for (uint32_t e : mesh.triangle_element) {
    if (e != kNoElement) element_count_ = std::max<size_t>(element_count_, size_t(e) + 1);
  }
  gl.GenBuffers(1, &triangle_element_buffer_);
  gl.BindBuffer(GL_TEXTURE_BUFFER, triangle_element_buffer_);
  gl.BufferData(GL_TEXTURE_BUFFER, GLsizeiptr(elements.size() * 4), elements.data(), GL_STATIC_DRAW);
  gl.GenTextures(1, &triangle_element_texture_);
  gl.BindTexture(GL_TEXTURE_BUFFER, triangle_element_texture_);
  gl.TexBuffer(GL_TEXTURE_BUFFER, GL_R32UI, triangle_element_buffer_);
  gl.GenBuffers(1, &element_value_buffer_);
  gl.GenTextures(1, &element_value_texture_);
  setElementValues(std::vector<float>(std::max<size_t>(element_count_, 1), -1.0f));
  gl.BindTexture(GL_TEXTURE_BUFFER, 0);
  gl.BindBuffer(GL_TEXTURE_BUFFER, 0);

  gl.GenVertexArrays(1, &sky_vao_);
  gl.GenTextures(1, &sky_texture_);
}

WalkthroughRenderer::~WalkthroughRenderer() {
  const gl::Api& gl = context_.api();
  for (unsigned b : {position_vbo_, luminance_vbo_, illuminance_vbo_, index_buffer_,
                     triangle_element_buffer_, element_value_buffer_}) {
    if (b) gl.DeleteBuffers(1, &b);
  }
  for (unsigned t : {sky_texture_, triangle_element_texture_, element_value_texture_}) {
    if (t) gl.DeleteTextures(1, &t);
  }
  for (unsigned v : {vao_, sky_vao_}) {
    if (v) gl.DeleteVertexArrays(1, &v);
  }
  for (unsigned p : {surface_program_, element_program_, glass_program_, sky_program_, pick_program_}) {
    if (p) gl.DeleteProgram(p);
  }
}

void WalkthroughRenderer::setValues(const VertexValues& values) {
  DAYFLUX_CHECK_EQ(values.luminance.size(), vertex_count_);
  DAYFLUX_CHECK_EQ(values.illuminance.size(), vertex_count_);
  const gl::Api& gl = context_.api();
  gl.BindBuffer(GL_ARRAY_BUFFER, luminance_vbo_);
  gl.BufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(vertex_count_ * 12), values.luminance.data());
  gl.BindBuffer(GL_ARRAY_BUFFER, illuminance_vbo_);
  gl.BufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(vertex_count_ * 4), values.illuminance.data());
  gl.BindBuffer(GL_ARRAY_BUFFER, 0);
}

void WalkthroughRenderer::setElementValues(const std::vector<float>& values) {
  const gl::Api& gl = context_.api();
  std::vector<float> v = values;
  v.resize(std::max<size_t>(element_count_, 1), -1.0f);
  gl.BindBuffer(GL_TEXTURE_BUFFER, element_value_buffer_);
  gl.BufferData(GL_TEXTURE_BUFFER, GLsizeiptr(v.size() * 4), v.data(), GL_DYNAMIC_DRAW);
  gl.BindTexture(GL_TEXTURE_BUFFER, element_value_texture_);
  gl.TexBuffer(GL_TEXTURE_BUFFER, GL_R32F, element_value_buffer_);
  gl.BindTexture(GL_TEXTURE_BUFFER, 0);
  gl.BindBuffer(GL_TEXTURE_BUFFER, 0);
}

void WalkthroughRenderer::setBackground(const Background& b) {
  const gl::Api& gl = context_.api();
  has_background_ = !b.rgb.empty();
  if (!has_background_) return;
  DAYFLUX_CHECK_EQ(b.rgb.size(), size_t(b.width) * b.height * 3);
  gl.BindTexture(GL_TEXTURE_2D, sky_texture_);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGB32F, b.width, b.height, 0, GL_RGB, GL_FLOAT, b.rgb.data());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl.BindTexture(GL_TEXTURE_2D, 0);
}

glm::mat4 WalkthroughRenderer::viewProjection(const ViewCamera& camera) const {
  glm::dmat4 to_origin(1.0);
  to_origin[3] = glm::dvec4(origin_, 1.0);
  return glm::mat4(cameraViewProjection(camera) * to_origin);
}

void WalkthroughRenderer::visibleRuns(const std::vector<Cluster>& clusters, const glm::mat4& m,
                                      const glm::vec3& eye, bool facing_only, Runs& runs) const {
  // The frustum's side and near planes from the matrix rows (clip x, y in [-w, w], depth z in
  // [0, w] with the near plane at z = w; the far plane is at infinity).
  auto row = [&](int i) { return glm::vec4(m[0][i], m[1][i], m[2][i], m[3][i]); };
  const glm::vec4 planes[5] = {row(3) + row(0), row(3) - row(0), row(3) + row(1), row(3) - row(1),
                               row(3) - row(2)};
  runs.clear();
  std::vector<float> nearest;  // per run: the distance from the eye to its nearest cluster box
  for (const Cluster& k : clusters) {
    bool visible = true;
    for (const glm::vec4& p : planes) {
      const glm::vec3 v(p.x > 0 ? k.hi.x : k.lo.x, p.y > 0 ? k.hi.y : k.lo.y, p.z > 0 ? k.hi.z : k.lo.z);
      if (p.x * v.x + p.y * v.y + p.z * v.z + p.w < 0) {
        visible = false;
        break;
      }
    }
    // A planar run seen from behind shows only backs: something in front hides them in a closed
    // model (single-sided surfaces are drawn both sides, their backs dark, otherwise).
    if (visible && facing_only && k.planar && glm::dot(k.normal, eye) - k.offset < 0) visible = false;
    if (!visible) continue;
    const float d = glm::length(glm::max(glm::max(k.lo - eye, eye - k.hi), glm::vec3(0)));
    if (!runs.empty() && runs.back().first + runs.back().second == k.first) {
      runs.back().second += k.count;
      nearest.back() = std::min(nearest.back(), d);
    } else {
      runs.emplace_back(k.first, k.count);
      nearest.push_back(d);
    }
  }
  // Nearest first: what lies behind then fails the depth test before it is shaded.
  std::vector<size_t> order(runs.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return nearest[a] < nearest[b]; });
  Runs sorted;
  sorted.reserve(runs.size());
  for (size_t i : order) sorted.push_back(runs[i]);
  runs.swap(sorted);
}

void WalkthroughRenderer::drawRuns(const Runs& runs, int first_triangle) {
  for (const auto& [first, count] : runs) {
    drawRange(first, count, first_triangle);
    drawn_triangles_ += count / 3;
  }
}

void WalkthroughRenderer::drawRange(uint32_t first_index, uint32_t count, int first_triangle) {
  if (count == 0) return;
  const gl::Api& gl = context_.api();
  if (first_triangle >= 0) gl.Uniform1i(first_triangle, GLint(first_index / 3));
  gl.DrawElements(GL_TRIANGLES, GLsizei(count), GL_UNSIGNED_INT,
                  reinterpret_cast<const void*>(size_t(first_index) * sizeof(uint32_t)));
}

void WalkthroughRenderer::draw(FrameTargets& targets, const ViewCamera& camera, bool per_element) {
  const gl::Api& gl = context_.api();
  gl.BindFramebuffer(GL_FRAMEBUFFER, targets.hdrFramebuffer());
  const GLenum draw_buffer = GL_COLOR_ATTACHMENT0;
  gl.DrawBuffers(1, &draw_buffer);
  gl.Viewport(0, 0, targets.width(), targets.height());
  gl.Disable(GL_SCISSOR_TEST);
  gl.ClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  gl.Disable(GL_BLEND);
  gl.Disable(GL_CULL_FACE);
  gl.DepthMask(GL_TRUE);
  const GLfloat clear[4] = {0, 0, 0, -1};
  gl.ClearBufferfv(GL_COLOR, 0, clear);
  const GLfloat far_depth = 0.0f;
  gl.ClearBufferfv(GL_DEPTH, 0, &far_depth);
  const glm::mat4 vp = viewProjection(camera);

  const glm::vec3 eye(camera.position - origin_);
  visibleRuns(opaque_clusters_, vp, eye, true, opaque_runs_);
  visibleRuns(culled_clusters_, vp, eye, true, culled_runs_);
  drawn_triangles_ = 0;
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_GREATER);
  const unsigned program = per_element ? element_program_ : surface_program_;
  gl.UseProgram(program);
  gl.UniformMatrix4fv(gl.GetUniformLocation(program, "view_projection"), 1, GL_FALSE, &vp[0][0]);
  if (per_element) {
    gl.ActiveTexture(GL_TEXTURE1);
    gl.BindTexture(GL_TEXTURE_BUFFER, triangle_element_texture_);
    gl.Uniform1i(gl.GetUniformLocation(program, "triangle_element"), 1);
    gl.ActiveTexture(GL_TEXTURE2);
    gl.BindTexture(GL_TEXTURE_BUFFER, element_value_texture_);
    gl.Uniform1i(gl.GetUniformLocation(program, "element_value"), 2);
  }
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindVertexArray(vao_);
  const GLint first_triangle = gl.GetUniformLocation(program, "first_triangle");
  drawRuns(opaque_runs_, first_triangle);
  gl.Enable(GL_CULL_FACE);
  gl.FrontFace(GL_CCW);
  gl.CullFace(GL_BACK);
  drawRuns(culled_runs_, first_triangle);
  gl.Disable(GL_CULL_FACE);

  // The background where no surface was drawn (depth still at the far plane, 0), so its per-pixel
  // trigonometry is spent only on what the windows show.
  if (has_background_) {
    gl.DepthFunc(GL_GEQUAL);
    gl.DepthMask(GL_FALSE);
    gl.UseProgram(sky_program_);
    const glm::mat4 inverse(glm::inverse(cameraViewProjection(camera)));
    gl.UniformMatrix4fv(gl.GetUniformLocation(sky_program_, "inverse_view_projection"), 1, GL_FALSE,
                        &inverse[0][0]);
    gl.BindTexture(GL_TEXTURE_2D, sky_texture_);
    gl.Uniform1i(gl.GetUniformLocation(sky_program_, "sky"), 0);
    gl.Uniform1f(gl.GetUniformLocation(sky_program_, "sky_alpha"), -1.0f);
    gl.BindVertexArray(sky_vao_);
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    gl.BindTexture(GL_TEXTURE_2D, 0);
    gl.BindVertexArray(vao_);
    gl.DepthFunc(GL_GREATER);
  }

  // What lies behind the glass, times the glass; no depth written, so glass behind glass
  // multiplies in turn. Alpha (the scalar) passes through: the glass shader writes alpha 1.
  gl.DepthMask(GL_FALSE);
  gl.Enable(GL_BLEND);
  gl.BlendEquation(GL_FUNC_ADD);
  gl.BlendFunc(GL_DST_COLOR, GL_ZERO);
  gl.UseProgram(glass_program_);
  gl.UniformMatrix4fv(gl.GetUniformLocation(glass_program_, "view_projection"), 1, GL_FALSE, &vp[0][0]);
  gl.Uniform3f(gl.GetUniformLocation(glass_program_, "eye"), eye.x, eye.y, eye.z);
  for (const GlassRange& g : layout_.glass) {
    gl.Uniform1fv(gl.GetUniformLocation(glass_program_, "transmittance"), 33, g.transmittance.data());
    gl.Uniform3f(gl.GetUniformLocation(glass_program_, "tint"), g.tint.x, g.tint.y, g.tint.z);
    if (g.count > 0) {
      gl.DrawElements(GL_TRIANGLES, GLsizei(g.count), GL_UNSIGNED_INT,
                      reinterpret_cast<const void*>(size_t(g.first) * sizeof(uint32_t)));
    }
  }
  gl.Disable(GL_BLEND);
  gl.DepthMask(GL_TRUE);
  gl.BindVertexArray(0);
  if (per_element) {
    gl.ActiveTexture(GL_TEXTURE1);
    gl.BindTexture(GL_TEXTURE_BUFFER, 0);
    gl.ActiveTexture(GL_TEXTURE2);
    gl.BindTexture(GL_TEXTURE_BUFFER, 0);
    gl.ActiveTexture(GL_TEXTURE0);
  }
}

long WalkthroughRenderer::pick(FrameTargets& targets, const ViewCamera& camera, int x, int y,
                               bool through_glass) {
  targets.resize(camera.width, camera.height);
  if (x < 0 || y < 0 || x >= targets.width() || y >= targets.height()) return -1;
  const gl::Api& gl = context_.api();
  gl.BindFramebuffer(GL_FRAMEBUFFER, targets.pickFramebuffer());
  const GLenum draw_buffer = GL_COLOR_ATTACHMENT0;
  gl.DrawBuffers(1, &draw_buffer);
  gl.Viewport(0, 0, targets.width(), targets.height());
  gl.Enable(GL_SCISSOR_TEST);
  gl.Scissor(x, targets.height() - 1 - y, 1, 1);
  gl.ClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  gl.Disable(GL_BLEND);
  gl.Disable(GL_CULL_FACE);
  gl.DepthMask(GL_TRUE);
  const GLuint zero[4] = {0, 0, 0, 0};
  gl.ClearBufferuiv(GL_COLOR, 0, zero);
  const GLfloat far_depth = 0.0f;
  gl.ClearBufferfv(GL_DEPTH, 0, &far_depth);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_GREATER);
  gl.UseProgram(pick_program_);
  const glm::mat4 vp = viewProjection(camera);
  gl.UniformMatrix4fv(gl.GetUniformLocation(pick_program_, "view_projection"), 1, GL_FALSE, &vp[0][0]);
  gl.BindVertexArray(vao_);
  const glm::vec3 eye(camera.position - origin_);
  Runs opaque, culled;
  visibleRuns(opaque_clusters_, vp, eye, true, opaque);
  visibleRuns(culled_clusters_, vp, eye, true, culled);
  const GLint first_triangle = gl.GetUniformLocation(pick_program_, "first_triangle");
  for (const auto& [first, count] : opaque) drawRange(first, count, first_triangle);
  gl.Enable(GL_CULL_FACE);
  gl.FrontFace(GL_CCW);
  gl.CullFace(GL_BACK);
  for (const auto& [first, count] : culled) drawRange(first, count, first_triangle);
  gl.Disable(GL_CULL_FACE);
  if (!through_glass) {
    for (const GlassRange& g : layout_.glass) drawRange(g.first, g.count, first_triangle);
  }
  gl.BindVertexArray(0);
  gl.Disable(GL_SCISSOR_TEST);
  const uint32_t id = targets.pickPixel(x, y);
  return id == 0 ? -1 : long(id) - 1;
}

}  // namespace dayflux::viewer
