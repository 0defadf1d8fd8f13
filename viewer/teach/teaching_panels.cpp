#include "viewer/teach/teaching_panels.h"

#include <algorithm>

namespace dayflux::viewer {

namespace {
constexpr Rgba kPanelBack{0.06f, 0.06f, 0.08f, 0.82f};
constexpr Rgba kPanelInk{1, 1, 1, 1};
constexpr Rgba kCaptionInk{0.8f, 0.85f, 0.9f, 1};
constexpr float kScale = 1.5f;
constexpr float kPad = 10;
}  // namespace

std::string surfaceLabel(const std::string& name) {
  const size_t a = name.find('\'');
  const size_t b = a == std::string::npos ? a : name.find('\'', a + 1);
  return b == std::string::npos ? name : name.substr(a + 1, b - a - 1);
}

void drawPanel(Overlay& o, int frame_height, const std::string& title, const PanelPictures& p,
               const std::vector<std::string>& lines) {
  const float line = kTextLineHeight * kScale;
  const float pictures_width = float(p.first_width + (p.second ? p.second_width + kPad : 0));
  const float pictures_height = float(std::max(p.first_height, p.second ? p.second_height : 0));
  float text_width = textWidth(title, kScale);
  for (const auto& l : lines) text_width = std::max(text_width, textWidth(l, kScale));
  const float text_height = line * float(lines.size());
  const float width = pictures_width + (p.first ? kPad : 0) + text_width + 2 * kPad;
  const float height = line + std::max(pictures_height + (p.first ? line : 0), text_height) + 2 * kPad;
  const float x = 8, y = float(frame_height) - height - 8;
  o.rect(x, y, width, height, kPanelBack);
  o.text(x + kPad, y + kPad, title, kScale, kPanelInk);
  const float top = y + kPad + line;
  float px = x + kPad;
  if (p.first) {
    o.image(p.first, px, top, float(p.first_width), float(p.first_height));
    o.text(px, top + float(p.first_height) + 4, p.first_caption, kScale, kCaptionInk);
    px += float(p.first_width) + kPad;
  }
  if (p.second) {
    o.image(p.second, px, top, float(p.second_width), float(p.second_height));
    o.text(px, top + float(p.second_height) + 4, p.second_caption, kScale, kCaptionInk);
    px += float(p.second_width) + kPad;
  }
  float ty = top;
  for (const auto& l : lines) {
    o.text(px, ty, l, kScale, kPanelInk);
    ty += line;
  }
}

void drawHemicubeFrame(Overlay& o, const HemicubeProbe& p, double size, Rgba colour) {
  const double h = size / 2;
  const Frame& f = p.frame;
  auto at = [&](double x, double y, double z) { return p.eye + h * (x * f.t1 + y * f.t2 + z * f.n); };
  // Base square (z = 0), top square (z = h), verticals: the full face on top, half faces round.
  const double xs[4] = {-1, 1, 1, -1}, ys[4] = {-1, -1, 1, 1};
  for (int k = 0; k < 4; ++k) {
    const int n = (k + 1) % 4;
    o.line(at(xs[k], ys[k], 0), at(xs[n], ys[n], 0), colour);
    o.line(at(xs[k], ys[k], 1), at(xs[n], ys[n], 1), colour);
    o.line(at(xs[k], ys[k], 0), at(xs[k], ys[k], 1), colour);
  }
  o.line(p.eye, p.eye + size * 1.5 * f.n, colour);  // the normal
}

void drawElementOutline(Overlay& o, const Mesh& mesh, uint32_t element, Rgba colour) {
  const Element& e = mesh.elements[element];
  for (int k = 0; k < e.corners; ++k) o.line(mesh.corner(e, k), mesh.corner(e, (k + 1) % e.corners), colour);
}

void drawPatchOutline(Overlay& o, const Mesh& mesh, uint32_t patch, Rgba colour) {
  const Patch& p = mesh.patches[patch];
  const int n = p.quad ? 4 : 3;
  for (int k = 0; k < n; ++k) o.line(p.corner[k], p.corner[(k + 1) % n], colour);
}

void drawProjectionPlane(Overlay& o, const ProjectionProbe& p, Rgba colour) {
  if (p.width == 0) return;
  const glm::dvec3 c[4] = {p.corner(p.u0, p.v0), p.corner(p.u1, p.v0), p.corner(p.u1, p.v1), p.corner(p.u0, p.v1)};
  for (int k = 0; k < 4; ++k) {
    o.line(c[k], c[(k + 1) % 4], colour);
    o.line(c[k], c[k] + p.depth * p.forward, Rgba{colour.r, colour.g, colour.b, 0.5f});
  }
  // A few lines of the cell grid (every tenth of the plane), so the plane reads as a plane.
  for (int i = 1; i < 10; ++i) {
    const double u = p.u0 + (p.u1 - p.u0) * i / 10, v = p.v0 + (p.v1 - p.v0) * i / 10;
    const Rgba faint{colour.r, colour.g, colour.b, 0.35f};
    o.line(p.corner(u, p.v0), p.corner(u, p.v1), faint);
    o.line(p.corner(p.u0, v), p.corner(p.u1, v), faint);
  }
}

}  // namespace dayflux::viewer
