#pragma once
// Marks drawn over the finished frame: text (stb_easy_font's quads, as io/images draws its
// legends), rectangles, pictures (the teaching panels' item buffers), and marks at scene points
// (sensor values, outlines, projection planes) hidden behind surfaces by the scene's depth.
// Everything is collected in pixels or scene coordinates during a frame and drawn by flush().
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "gl/context.h"
#include "io/images.h"
#include "viewer/frame_targets.h"

namespace dayflux::viewer {

struct Rgba {
  float r = 0, g = 0, b = 0, a = 1;
  static Rgba of(Rgb8 c, float alpha = 1) { return {c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, alpha}; }
};

// stb_easy_font metrics: capitals are 7 units high, lines 12 units apart.
inline constexpr float kTextCapHeight = 7;
inline constexpr float kTextLineHeight = 12;
float textWidth(const std::string& text, float scale);

class Overlay {
 public:
  explicit Overlay(gl::Context& context);
  ~Overlay();
  Overlay(const Overlay&) = delete;
  Overlay& operator=(const Overlay&) = delete;

  // Starts a frame of width x height pixels seen through world -> clip `view_projection`.
  void begin(int width, int height, const glm::dmat4& view_projection);

  // Pixels, from the top-left.
  void rect(float x, float y, float w, float h, Rgba colour);
  void frameRect(float x, float y, float w, float h, Rgba colour);  // 1 px outline outside
  // Top-left of the text at (x, y); each font unit `scale` pixels. Returns the advance.
  float text(float x, float y, const std::string& text, float scale, Rgba colour);
  // A picture (uploaded with upload()) into the rectangle.
  void image(unsigned texture, float x, float y, float w, float h);

  // Scene points, hidden behind nearer surfaces.
  void line(const glm::dvec3& a, const glm::dvec3& b, Rgba colour);
  // A rectangle of pixels placed relative to where p projects (dx, dy from it).
  bool projects(const glm::dvec3& p, glm::dvec2& pixel) const;
  void rectAt(const glm::dvec3& p, float dx, float dy, float w, float h, Rgba colour);
  void textAt(const glm::dvec3& p, float dx, float dy, const std::string& text, float scale, Rgba colour);

  // Draws everything collected into the finished frame: scene marks depth-tested, then the
  // pixel marks and pictures in the order they were given.
  void flush(FrameTargets& targets);

  // Uploads a picture as a texture (nearest-neighbour: cells stay crisp); reuses `texture` when
  // not 0. Returns the texture.
  unsigned upload(const RgbaImage& image, unsigned texture = 0);
  void release(unsigned texture);

 private:
  struct Vertex {
    float clip[4];
    float rgba[4];
    float uv[2];
  };
  // Pixel marks are drawn in runs between pictures: run k is triangles_[run_end[k-1],
  // run_end[k]), then picture k (if any).
  struct Picture {
    unsigned texture;
    size_t first;         // in picture_vertices_
    size_t before_marks;  // triangles_ drawn before it
  };
  void quad(std::vector<Vertex>& out, const glm::vec4 corners[4], Rgba colour);
  glm::vec4 pixelToClip(float x, float y) const;
  void drawVertices(const std::vector<Vertex>& v, GLenum mode);

  gl::Context& context_;
  int width_ = 1, height_ = 1;
  glm::dmat4 view_projection_{1.0};
  std::vector<Vertex> scene_triangles_, scene_lines_, triangles_, picture_vertices_;
  std::vector<Picture> pictures_;
  unsigned program_ = 0, vao_ = 0, vbo_ = 0;
};

}  // namespace dayflux::viewer
