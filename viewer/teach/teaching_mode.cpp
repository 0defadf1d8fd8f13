#include "viewer/teach/teaching_mode.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sky/tregenza.h"
#include "viewer/teach/teaching_panels.h"

namespace dayflux::viewer {

namespace {

constexpr Rgba kPick{1, 0.2f, 1, 1};
constexpr Rgba kShooter{1, 0.85f, 0.1f, 1};
constexpr Rgba kPlane{0.3f, 0.9f, 1, 1};

std::string number(const char* format, double v) {
  char s[64];
  std::snprintf(s, sizeof s, format, v);
  return s;
}

// Log scale over five decades, up to the decade at or above the largest positive value.
ColourScale logScaleOf(const std::vector<float>& values, const std::string& title, const std::string& unit) {
  float top = 0;
  for (float v : values) top = std::max(top, v);
  ColourScale s;
  s.log = true;
  s.max = top > 0 ? std::pow(10.0, std::ceil(std::log10(double(top)) - 1e-9)) : 1;
  s.min = s.max * 1e-5;
  s.title = title;
  s.unit = unit;
  return s;
}

}  // namespace

TeachingMode::TeachingMode(TeachingSolve& solve, SceneView& view) : solve_(solve), view_(view) {}

TeachingMode::~TeachingMode() {
  for (unsigned t : {item_texture_, dff_texture_, projection_texture_}) view_.overlay().release(t);
}

std::string TeachingMode::elementLabel(uint32_t element) const {
  const Element& e = solve_.mesh().elements[element];
  return "element " + std::to_string(element) + " (" + roleName(e.role) + ", " +
         surfaceLabel(solve_.scene().surfaces[e.surface].name) + ")";
}

void TeachingMode::probeAt(const glm::dvec3& point, const glm::dvec3& normal, const std::string& what) {
  const bool exterior = element_ && solve_.mesh().elements[*element_].role == Role::Exterior;
  RadiositySolver& solver = exterior ? solve_.exterior() : solve_.interior();
  const DrawSet draw = exterior ? TeachingSolve::exteriorDraw() : TeachingSolve::interiorDraw();
  const RoleMask receivers = exterior ? roleBit(Role::Exterior) : TeachingSolve::interiorReceivers();
  hemicube_ = probeHemicube(solve_.items(), solver, draw, receivers, point, normal);
  hemicube_what_ = what;
  const uint32_t highlight = element_ ? *element_ + 1 : 0;
  item_texture_ = view_.overlay().upload(
      unfoldedItemBuffer(solver.layout(), hemicube_->ids, solve_.items(), receivers, highlight, cross_size_),
      item_texture_);
  dff_texture_ = view_.overlay().upload(unfoldedDeltaFormFactors(solver.layout(), cross_size_), dff_texture_);
  projection_.reset();
  colours_stale_ = true;
}

void TeachingMode::selectElement(uint32_t element, bool at_patch) {
  element_ = element;
  at_patch_ = at_patch;
  const Element& e = solve_.mesh().elements[element];
  patch_ = e.patch;
  if (at_patch) {
    const Patch& p = solve_.mesh().patches[e.patch];
    probeAt(p.centroid, p.normal, "patch " + std::to_string(e.patch) + " of " + elementLabel(element));
  } else {
    probeAt(e.centroid, e.normal, elementLabel(element));
  }
  colouring_ = Colouring::FormFactors;
  colours_stale_ = true;
}

void TeachingMode::selectPatch(uint32_t patch) {
  const Patch& p = solve_.mesh().patches[patch];
  element_ = p.first_element;
  at_patch_ = true;
  patch_ = patch;
  probeAt(p.centroid, p.normal,
          "patch " + std::to_string(patch) + " (" +
              surfaceLabel(solve_.scene().surfaces[solve_.mesh().elements[p.first_element].surface].name) + ")");
}

void TeachingMode::selectSky(const glm::dvec3& direction) {
  const sky::Enu e = solve_.orientation().toEnu(glm::normalize(direction));
  const auto& patches = sky::tregenzaPatches();
  const bool ground = e.z < 0;
  const int p = sky::patchContaining(patches, sky::Enu{e.x, e.y, std::abs(e.z)});
  if (p < 0) return;
  const sky::Enu v = ground ? solve_.groundBeams()[size_t(p)].vector : solve_.skyBeams().empty()
                                                                         ? sky::Enu{0, 0, 0}
                                                                         : solve_.skyBeams()[size_t(p)].vector;
  const double scale = ground ? solve_.daylight().ground_luminance : 1.0;
  const double len = glm::length(glm::dvec3(v.x, v.y, v.z));
  if (!(len * scale > 0)) {
    message_ = ground ? "the virtual ground gives no light here" : "no sky: nothing shines from there";
    return;
  }
  const sky::SkyPatch& sp = patches[size_t(p)];
  const double deg = 180 / kPiValue;
  const std::string what = std::string(ground ? "ground patch " : "sky patch ") + std::to_string(p + 1) +
                           " (altitude " + number("%.0f", (ground ? -1 : 1) * 0.5 * (sp.altitude_lo + sp.altitude_hi) * deg) +
                           " deg, azimuth " + number("%.0f", std::fmod(0.5 * (sp.azimuth_lo + sp.azimuth_hi) * deg + 360, 360)) + " deg)";
  const glm::dvec3 d = solve_.orientation().toScene(sky::Enu{v.x / len, v.y / len, v.z / len});
  projection_ = probeProjection(solve_.items(), what, d, len * scale, solve_.projectionCell(),
                                solve_.projection(), cross_size_);
  if (projection_->width > 0) {
    projection_texture_ = view_.overlay().upload(projectionPicture(*projection_, solve_.items()), projection_texture_);
  }
  hemicube_.reset();
  element_.reset();
  colouring_ = Colouring::Projection;
  colours_stale_ = true;
}

void TeachingMode::selectSun() {
  const auto& sun = solve_.daylight().sun;
  if (!sun.up) {
    message_ = "no sun in this sky (try --sky cie:12 --sun-altitude 30 --sun-azimuth 180)";
    return;
  }
  const double deg = 180 / kPiValue;
  const std::string what = "the sun (altitude " + number("%.1f", sun.altitude * deg) + " deg, azimuth " +
                           number("%.1f", sun.azimuth * deg) + " deg)";
  projection_ = probeProjection(solve_.items(), what, solve_.orientation().toScene(sun.direction()),
                                sun.direct_normal, solve_.projectionCell(), solve_.projection(), cross_size_);
  if (projection_->width > 0) {
    projection_texture_ = view_.overlay().upload(projectionPicture(*projection_, solve_.items()), projection_texture_);
  }
  hemicube_.reset();
  element_.reset();
  colouring_ = Colouring::Projection;
  colours_stale_ = true;
}

void TeachingMode::clearSelection() {
  hemicube_.reset();
  projection_.reset();
  element_.reset();
  patch_.reset();
  colouring_ = Colouring::Solve;
  colours_stale_ = true;
}

size_t TeachingMode::shoot(size_t shots) {
  size_t taken = 0;
  while ((shots == 0 ? !solve_.converged() : taken < shots) && solve_.step()) ++taken;
  if (taken > 0) {
    values_stale_ = true;
    if (colouring_ == Colouring::Unshot) colours_stale_ = true;
    patch_ = solve_.lastShot()->patch;
  }
  if (taken == 0) message_ = "nothing left to shoot";
  return taken;
}

void TeachingMode::setColouring(Colouring c) {
  colouring_ = c;
  colours_stale_ = true;
}

void TeachingMode::update() {
  if (values_stale_) {
    view_.setValues(solve_.vertexValues());
    values_stale_ = false;
  }
  if (colours_stale_) {
    refreshColouring();
    colours_stale_ = false;
  }
}

void TeachingMode::refreshColouring() {
  ViewSettings& s = view_.settings();
  const Mesh& mesh = solve_.mesh();
  std::vector<float> values(mesh.elements.size(), -1.0f);
  s.element_notes.clear();
  switch (colouring_) {
    case Colouring::Solve: s.per_element = false; return;
    case Colouring::FormFactors: {
      if (!hemicube_) {
        s.per_element = false;
        return;
      }
      const RoleMask receivers = element_ && mesh.elements[*element_].role == Role::Exterior
                                     ? roleBit(Role::Exterior)
                                     : TeachingSolve::interiorReceivers();
      for (uint32_t j = 0; j < mesh.elements.size(); ++j) {
        if ((receivers >> uint32_t(mesh.elements[j].role)) & 1u) values[j] = 0;
      }
      for (const auto& r : hemicube_->row) values[r.element] = float(r.value.x / mesh.elements[r.element].area);
      s.element_scale = logScaleOf(values, "form factor / receiver area", "1/m2");
      s.element_notes = {"from the hemicube's eye", "sum " + number("%.4f", hemicube_->row_total)};
      break;
    }
    case Colouring::Unshot: {
      const auto& unshot = solve_.interior().patchUnshot();
      for (uint32_t p = 0; p < mesh.patches.size(); ++p) {
        const Patch& patch = mesh.patches[p];
        if (mesh.elements[patch.first_element].role != Role::Interior) continue;
        for (uint32_t j = patch.first_element; j < patch.first_element + patch.element_count; ++j) {
          values[j] = float(unshot[p] / patch.area);
        }
      }
      s.element_scale = logScaleOf(values, "unshot flux", "lm/m2");
      s.element_notes = {"per patch: what it has", "received and not shot", "the largest shoots next"};
      break;
    }
    case Colouring::Projection: {
      if (!projection_) {
        s.per_element = false;
        return;
      }
      values = projection_->irradiance;
      float top = 0;
      for (float v : values) top = std::max(top, v);
      ColourScale scale;
      scale.title = "illuminance from this source";
      scale.max = top > 0 ? std::ceil(top / linearTickStep(0, top) - 1e-9) * linearTickStep(0, top) : 1;
      s.element_scale = scale;
      s.element_notes = {"exterior elements only", std::to_string(projection_->lit) + " lit"};
      break;
    }
  }
  view_.setElementValues(values);
  s.per_element = true;
}

bool TeachingMode::key(int key, int) {
  message_.clear();
  switch (key) {
    case GLFW_KEY_N: {
      if (shoot(1) == 1) selectPatch(solve_.lastShot()->patch);
      return true;
    }
    case GLFW_KEY_M: shoot(10); return true;
    case GLFW_KEY_B: shoot(0); return true;
    case GLFW_KEY_U: selectSun(); return true;
    case GLFW_KEY_X: clearSelection(); return true;
    case GLFW_KEY_TAB:
      if (element_) selectElement(*element_, !at_patch_);
      return true;
    case GLFW_KEY_C:
      setColouring(colouring_ == Colouring::Solve
                       ? (projection_ ? Colouring::Projection : Colouring::FormFactors)
                       : Colouring::Solve);
      return true;
    case GLFW_KEY_Y:
      setColouring(colouring_ == Colouring::Unshot ? Colouring::Solve : Colouring::Unshot);
      return true;
    default: return false;
  }
}

void TeachingMode::click(long triangle, const glm::dvec3& ray) {
  message_.clear();
  const DisplayMesh& mesh = view_.mesh();
  if (triangle >= 0 && size_t(triangle) < mesh.triangle_element.size() &&
      mesh.triangle_element[size_t(triangle)] != kNoElement) {
    selectElement(mesh.triangle_element[size_t(triangle)], false);
  } else if (triangle < 0) {
    selectSky(ray);
  }
}

std::vector<std::string> TeachingMode::hemicubeLines() const {
  const HemicubeProbe& h = *hemicube_;
  const int n = solve_.interior().layout().resolution();
  std::vector<std::string> l = {
      "hemicube " + std::to_string(n) + " x " + std::to_string(n) + " (+ 4 half faces), " +
          std::to_string(h.ids.size()) + " cells",
      "cells on receivers:   " + number("%.4f", h.cells_total) + "  (" + std::to_string(h.cell_count[0]) + ")",
      "cells through windows: " + number("%.4f", h.transitions) + "  (" + std::to_string(h.cell_count[2]) + ")",
      "cells on occluders:   " + number("%.4f", h.occluders) + "  (" + std::to_string(h.cell_count[3]) + ")",
      "cells seeing nothing: " + number("%.4f", h.empty) + "  (" + std::to_string(h.cell_count[1]) + ")",
      "solver's row: " + std::to_string(h.row.size()) + " elements, sum " + number("%.4f", h.row_total),
      "(cells and row differ per element only where the",
      " hybrid step settles small elements by a ray)",
      "largest form factors:"};
  if (element_ && isTransition(solve_.mesh().elements[*element_].role)) {
    l.insert(l.begin(), {"a window element: it gathers outside through the",
                         "mirrored hemicube and shoots in through this one"});
  }
  std::vector<HemicubeShare> top = h.row;
  std::sort(top.begin(), top.end(), [](const auto& a, const auto& b) { return a.value.x > b.value.x; });
  for (size_t i = 0; i < std::min<size_t>(5, top.size()); ++i) {
    l.push_back("  " + number("%.4f", top[i].value.x) + "  " + elementLabel(top[i].element));
  }
  return l;
}

std::vector<std::string> TeachingMode::projectionLines() const {
  const ProjectionProbe& p = *projection_;
  std::vector<std::string> l = {
      "a parallel beam of " + formatStatistic(p.normal_illuminance) + " lux (normal to it)",
      "plane " + number("%.1f", p.u1 - p.u0) + " x " + number("%.1f", p.v1 - p.v0) + " m in front of the scene",
      "solver's cells: " + number("%.3f", p.cell) + " m, " + std::to_string(p.solver_cells) + " in " +
          std::to_string(p.tiles) + " tile(s)",
      "each cell's ray meets the first surface: an",
      "exterior element facing the source is lit on",
      "the cells it covers (exactly when all lit)",
      std::to_string(p.lit) + " exterior elements lit"};
  if (p.width == 0) l = {"no exterior element faces this source"};
  return l;
}

std::vector<std::string> TeachingMode::status() const {
  std::vector<std::string> s;
  const double injected = solve_.injected();
  s.push_back("teaching: " + std::to_string(solve_.shots()) + " shots, unshot " +
              number("%.2f", injected > 0 ? 100 * solve_.unshot() / injected : 0.0) + " % of " +
              formatStatistic(injected) + " lm put in" + (solve_.converged() ? " (converged)" : ""));
  if (solve_.lastShot()) {
    const ShotRecord& r = *solve_.lastShot();
    s.push_back("last shot: patch " + std::to_string(r.patch) + " shot " + formatStatistic(r.flux) + " lm");
  }
  if (!message_.empty()) s.push_back(message_);
  return s;
}

void TeachingMode::decorate(Overlay& o, const ViewCamera& camera) {
  if (patch_) drawPatchOutline(o, solve_.mesh(), *patch_, kShooter);
  if (hemicube_) {
    if (element_) drawElementOutline(o, solve_.mesh(), *element_, kPick);
    drawHemicubeFrame(o, *hemicube_, 0.3, kPick);
    PanelPictures p;
    p.first = item_texture_;
    p.first_caption = "item buffer";
    p.second = dff_texture_;
    p.second_caption = "delta form factors";
    p.first_width = p.first_height = p.second_width = p.second_height = cross_size_;
    drawPanel(o, camera.height, "hemicube at " + hemicube_what_, p, hemicubeLines());
  } else if (projection_) {
    drawProjectionPlane(o, *projection_, kPlane);
    PanelPictures p;
    if (projection_->width > 0) {
      p.first = projection_texture_;
      p.first_caption = "projection item buffer";
      p.first_width = projection_->width;
      p.first_height = projection_->height;
    }
    drawPanel(o, camera.height, "parallel projection of " + projection_->what, p, projectionLines());
  }
}

}  // namespace dayflux::viewer
