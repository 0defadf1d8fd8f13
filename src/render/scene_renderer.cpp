#include "render/scene_renderer.h"

#include <cmath>

#include "core/error.h"
#include "core/math.h"
#include "daylight/outside_luminance.h"
#include "dayflux_shaders.h"
#include "gl/item_buffer.h"

namespace dayflux {

glm::dmat4 cameraViewProjection(const ViewCamera& c) {
  const glm::dvec3 forward = glm::normalize(c.direction);
  glm::dvec3 right = glm::cross(forward, c.up);
  if (glm::length(right) < 1e-9) right = glm::cross(forward, glm::dvec3(0, 0, 1));
  right = glm::normalize(right);
  const glm::dvec3 up = glm::cross(right, forward);
  const double t = std::tan(0.5 * c.yfov_degrees * kPiValue / 180);
  const double aspect = double(c.width) / double(c.height);
  return gl::reversedPerspective(-t * aspect, t * aspect, -t, t, 0.01) *
         gl::cameraMatrix(c.position, right, up, forward);
}

std::vector<float> outsideTable(const OutsideLuminance& outside, int width, int height) {
  std::vector<float> rgb(size_t(width) * height * 3);
  for (int j = 0; j < height; ++j) {
    const double alt = ((j + 0.5) / height - 0.5) * kPiValue;
    for (int i = 0; i < width; ++i) {
      const double az = ((i + 0.5) / width - 0.5) * 2 * kPiValue;
      const glm::dvec3 d(std::cos(alt) * std::sin(az), std::sin(alt), -std::cos(alt) * std::cos(az));
      const float l = float(outside.luminance(d));
      for (int k = 0; k < 3; ++k) rgb[(size_t(j) * width + i) * 3 + k] = l;
    }
  }
  return rgb;
}

SceneRenderer::SceneRenderer(gl::Context& context, const Scene& scene, const Mesh& mesh,
                             FresnelModel fresnel, const std::vector<bool>& closed_shades)
    : context_(context), vertex_count_(mesh.vertices.size()), target_(context, GL_RGBA32F) {
  const gl::Api& gl = context_.api();
  glm::dvec3 lo(1e300), hi(-1e300);
  for (const auto& v : mesh.vertices) {
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  }
  origin_ = mesh.vertices.empty() ? glm::dvec3(0) : 0.5 * (lo + hi);

  // Index ranges: single-sided opaque, double-sided opaque, then transitions by material.
  std::vector<uint32_t> indices;
  auto addElement = [&](const Element& e) {
    for (int t = 0; t + 2 < e.corners; ++t) {
      indices.push_back(e.vertex[0]);
      indices.push_back(e.vertex[t + 1]);
      indices.push_back(e.vertex[t + 2]);
    }
  };
  auto shaded = [&](const Element& e) {
    const int g = scene.surfaces[e.surface].shade_group;
    return isTransition(e.role) && g >= 0 && size_t(g) < closed_shades.size() && closed_shades[size_t(g)] &&
           scene.shade_groups[size_t(g)].diffusing();
  };
  auto glass = [&](const Element& e) { return isTransition(e.role) && !shaded(e); };
  single_first_ = 0;
  for (const Element& e : mesh.elements) {
    if (!glass(e) && !e.two_sided) addElement(e);
  }
  single_count_ = int(indices.size());
  double_first_ = int(indices.size());
  for (const Element& e : mesh.elements) {
    if (!glass(e) && e.two_sided) addElement(e);
  }
  double_count_ = int(indices.size()) - double_first_;
  transition_first_ = int(indices.size());
  for (size_t m = 0; m < scene.materials.size(); ++m) {
    GlassRange range;
    range.first = int(indices.size());
    for (const Element& e : mesh.elements) {
      if (e.role == Role::Window && !shaded(e) && size_t(scene.surfaces[e.surface].material) == m) addElement(e);
    }
    range.count = int(indices.size()) - range.first;
    if (range.count == 0) continue;
    Glazing g = scene.materials[m].glazing;
    g.model = fresnel;
    const bool glazed = scene.materials[m].glazed;
    const GlazingTransmittance t(g);
    for (int i = 0; i <= 32; ++i) range.table.push_back(glazed ? float(t(i / 32.0)) : 1.0f);
    range.tint = glazed ? glm::vec3(g.tint) : glm::vec3(1);
    glass_.push_back(range);
  }
  for (const Element& e : mesh.elements) {
    if (e.role == Role::Opening && !shaded(e)) addElement(e);
  }
  transition_count_ = int(indices.size()) - transition_first_;

  std::vector<glm::vec3> positions;
  positions.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) positions.push_back(glm::vec3(v - origin_));

  surface_program_ = gl::buildProgram(gl, shaders::view_surface_vert, shaders::view_surface_frag);
  glass_program_ = gl::buildProgram(gl, shaders::view_surface_vert, shaders::view_glass_frag);
  sky_program_ = gl::buildProgram(gl, shaders::view_sky_vert, shaders::view_sky_frag);
  gl.GenVertexArrays(1, &vao_);
  gl.BindVertexArray(vao_);
  gl.GenBuffers(1, &position_vbo_);
  gl.BindBuffer(GL_ARRAY_BUFFER, position_vbo_);
  gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(positions.size() * sizeof(glm::vec3)), positions.data(),
                GL_STATIC_DRAW);
  gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
  gl.EnableVertexAttribArray(0);
  gl.GenBuffers(1, &value_vbo_);
  gl.BindBuffer(GL_ARRAY_BUFFER, value_vbo_);
  const std::vector<glm::vec3> zeros(positions.size(), glm::vec3(0));
  gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(zeros.size() * sizeof(glm::vec3)), zeros.data(),
                GL_DYNAMIC_DRAW);
  gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
  gl.EnableVertexAttribArray(1);
  gl.GenBuffers(1, &index_buffer_);
  gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffer_);
  gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(uint32_t)),
                indices.data(), GL_STATIC_DRAW);
  gl.BindVertexArray(0);
  gl.GenVertexArrays(1, &sky_vao_);
  gl.GenTextures(1, &sky_texture_);
}

SceneRenderer::~SceneRenderer() {
  const gl::Api& gl = context_.api();
  for (unsigned b : {position_vbo_, value_vbo_, index_buffer_}) {
    if (b) gl.DeleteBuffers(1, &b);
  }
  if (vao_) gl.DeleteVertexArrays(1, &vao_);
  if (sky_vao_) gl.DeleteVertexArrays(1, &sky_vao_);
  if (sky_texture_) gl.DeleteTextures(1, &sky_texture_);
  for (unsigned p : {surface_program_, glass_program_, sky_program_}) {
    if (p) gl.DeleteProgram(p);
  }
}

void SceneRenderer::setVertexValues(const std::vector<glm::dvec3>& values) {
  DAYFLUX_CHECK_EQ(values.size(), vertex_count_);
  const gl::Api& gl = context_.api();
  std::vector<glm::vec3> v;
  v.reserve(values.size());
  for (const auto& x : values) v.push_back(glm::vec3(x));
  gl.BindBuffer(GL_ARRAY_BUFFER, value_vbo_);
  gl.BufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(v.size() * sizeof(glm::vec3)), v.data());
}

void SceneRenderer::setBackground(const std::vector<float>& rgb, int width, int height) {
  const gl::Api& gl = context_.api();
  has_background_ = !rgb.empty();
  if (!has_background_) return;
  DAYFLUX_CHECK_EQ(rgb.size(), size_t(width) * height * 3);
  gl.BindTexture(GL_TEXTURE_2D, sky_texture_);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGB32F, width, height, 0, GL_RGB, GL_FLOAT, rgb.data());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl.BindTexture(GL_TEXTURE_2D, 0);
}

FloatImage SceneRenderer::render(const ViewCamera& camera, Transitions transitions) {
  if (camera.width < 1 || camera.height < 1 || camera.width > 16384 || camera.height > 16384) {
    throw InternalError("view size " + std::to_string(camera.width) + "x" +
                        std::to_string(camera.height) + " out of range");
  }
  const gl::Api& gl = context_.api();
  target_.bind(camera.width, camera.height);
  gl.Disable(GL_SCISSOR_TEST);
  const GLfloat clear[4] = {0, 0, 0, 0};
  gl.ClearBufferfv(GL_COLOR, 0, clear);
  const GLfloat far_depth = 0.0f;
  gl.ClearBufferfv(GL_DEPTH, 0, &far_depth);
  gl.ClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  gl.Disable(GL_BLEND);

  glm::dmat4 to_origin(1.0);
  to_origin[3] = glm::dvec4(origin_, 1.0);
  const glm::dmat4 clip = cameraViewProjection(camera) * to_origin;
  const glm::mat4 vp(clip);

  if (has_background_) {
    gl.Disable(GL_DEPTH_TEST);
    gl.UseProgram(sky_program_);
    const glm::mat4 inverse(glm::inverse(cameraViewProjection(camera)));
    gl.UniformMatrix4fv(gl.GetUniformLocation(sky_program_, "inverse_view_projection"), 1, GL_FALSE,
                        &inverse[0][0]);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, sky_texture_);
    gl.Uniform1i(gl.GetUniformLocation(sky_program_, "sky"), 0);
    gl.BindVertexArray(sky_vao_);
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
  }

  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_GREATER);
  gl.DepthMask(GL_TRUE);
  gl.UseProgram(surface_program_);
  gl.UniformMatrix4fv(gl.GetUniformLocation(surface_program_, "view_projection"), 1, GL_FALSE,
                      &vp[0][0]);
  gl.BindVertexArray(vao_);
  auto draw = [&](int first, int count) {
    if (count > 0) {
      gl.DrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT,
                      reinterpret_cast<const void*>(size_t(first) * sizeof(uint32_t)));
    }
  };
  gl.Disable(GL_CULL_FACE);
  draw(single_first_, single_count_);
  gl.Enable(GL_CULL_FACE);
  gl.FrontFace(GL_CCW);
  gl.CullFace(GL_BACK);
  draw(double_first_, double_count_);
  gl.Disable(GL_CULL_FACE);

  if (transitions == Transitions::Glass) {
    // What lies behind the glass, times the glass: no depth written, so glass behind glass
    // multiplies in turn.
    gl.DepthMask(GL_FALSE);
    gl.Enable(GL_BLEND);
    gl.BlendEquation(GL_FUNC_ADD);
    gl.BlendFunc(GL_DST_COLOR, GL_ZERO);
    gl.UseProgram(glass_program_);
    gl.UniformMatrix4fv(gl.GetUniformLocation(glass_program_, "view_projection"), 1, GL_FALSE,
                        &vp[0][0]);
    const glm::vec3 eye(camera.position - origin_);
    gl.Uniform3f(gl.GetUniformLocation(glass_program_, "eye"), eye.x, eye.y, eye.z);
    for (const GlassRange& g : glass_) {
      gl.Uniform1fv(gl.GetUniformLocation(glass_program_, "transmittance"), 33, g.table.data());
      gl.Uniform3f(gl.GetUniformLocation(glass_program_, "tint"), g.tint.x, g.tint.y, g.tint.z);
      draw(g.first, g.count);
    }
    gl.Disable(GL_BLEND);
    gl.DepthMask(GL_TRUE);
  } else {
    // Transition surfaces in front write alpha 0: no data behind them.
    gl.UseProgram(surface_program_);
    gl.Enable(GL_BLEND);
    gl.BlendFunc(GL_ZERO, GL_ZERO);
    draw(transition_first_, transition_count_);
    gl.Disable(GL_BLEND);
  }

  std::vector<float> rgba(size_t(camera.width) * camera.height * 4);
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
  gl.ReadPixels(0, 0, camera.width, camera.height, GL_RGBA, GL_FLOAT, rgba.data());
  const GLenum err = gl.GetError();
  if (err != GL_NO_ERROR) throw InternalError("GL error " + std::to_string(err) + " in a view");
  FloatImage image;
  image.width = camera.width;
  image.height = camera.height;
  image.channels = 3;
  image.pixels.resize(size_t(camera.width) * camera.height * 3);
  image.valid.resize(size_t(camera.width) * camera.height);
  for (int y = 0; y < camera.height; ++y) {
    const int src = camera.height - 1 - y;  // GL rows run from the bottom
    for (int x = 0; x < camera.width; ++x) {
      const float* p = &rgba[(size_t(src) * camera.width + x) * 4];
      float* q = &image.pixels[(size_t(y) * camera.width + x) * 3];
      q[0] = p[0];
      q[1] = p[1];
      q[2] = p[2];
      image.valid[size_t(y) * camera.width + x] = p[3] > 0.5f ? 1 : 0;
    }
  }
  return image;
}

}  // namespace dayflux
