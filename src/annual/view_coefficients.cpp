#include "annual/view_coefficients.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "annual/coefficients.h"
#include "core/error.h"
#include "core/math.h"
#include "daylight/transition_optics.h"
#include "radiosity/item_scene.h"
#include "radiosity/sensors.h"
#include "scene/orientation.h"

namespace dayflux::annual {

namespace {

constexpr uint32_t kSkyTerm = 1u << 31;

// The surface rows a view needs, added as they are first seen.
class SurfaceRows {
 public:
  SurfaceRows(const ViewSources& s, ViewCoefficients& out) : s_(s), out_(out) {}

  uint32_t element(uint32_t j) {
    return rowFor(element_rows_, j, [&](float* row) {
      const size_t n = s_.columns.count();
      const float* e = &s_.exitance[size_t(j) * n];
      for (size_t k = 0; k < n; ++k) row[k] = float(e[k] / kPiValue);
    });
  }
  uint32_t exteriorPatch(int q) {
    return rowFor(exterior_rows_, uint32_t(q), [&](float* row) {
      const size_t n = s_.columns.count();
      const float* e = &s_.exterior->exitance[size_t(q) * n];
      for (size_t k = 0; k < n; ++k) row[k] = float(e[k] / kPiValue);
    });
  }
  uint32_t ground() {
    return rowFor(ground_row_, 0, [&](float* row) { row[s_.columns.ground()] = 1.0f; });
  }

 private:
  template <class Fill>
  uint32_t rowFor(std::map<uint32_t, uint32_t>& rows, uint32_t key, Fill fill) {
    const auto found = rows.find(key);
    if (found != rows.end()) return found->second;
    const uint32_t index = uint32_t(out_.surfaces++);
    rows_.resize(out_.surfaces * s_.columns.count(), 0.0f);
    fill(&rows_[size_t(index) * s_.columns.count()]);
    rows.emplace(key, index);
    return index;
  }
  const ViewSources& s_;
  ViewCoefficients& out_;
  std::map<uint32_t, uint32_t> element_rows_, exterior_rows_, ground_row_;

 public:
  // Once every surface is known: the rows as the view keeps them, column by column.
  void transposeInto(std::vector<float>& columns) const {
    const size_t n = s_.columns.count(), m = out_.surfaces;
    columns.assign(n * m, 0.0f);
    for (size_t r = 0; r < m; ++r) {
      for (size_t k = 0; k < n; ++k) columns[k * m + r] = rows_[r * n + k];
    }
  }

 private:
  std::vector<float> rows_;  // surfaces x columns, while they are being found
};

// What a sample of the eye's view shows: a surface row, or the sky itself, and the transmittance
// in front of it.
struct Seen {
  bool sky = false;
  uint32_t row = 0;
  double transmittance = 1;
};

class EyeView {
 public:
  EyeView(const ViewSources& s, const glm::dvec3& eye, const Frame& frame, int resolution)
      : s_(s), frame_(frame), layout_(resolution) {
    s.items.renderHemicube(layout_, eye, frame, sensorDrawSet(), ids_);
    const DrawSet beyond_draw{roleBit(Role::Exterior), roleBit(Role::Interior)};
    s.items.renderHemicube(layout_, eye, frame, beyond_draw, beyond_);
    outdoors_ = surroundingsOf(s.items, layout_, ids_, eye).outdoors() && s.outdoor_view;
  }

  // The cell along world direction d (in front of the frame), or -1.
  int cellOf(const glm::dvec3& d) const {
    const glm::dvec3 local = frame_.toLocal(d);
    return local.z > 0 ? layout_.cellOf(local) : -1;
  }

  // Whether daylight comes along d (in front of the frame): through a clear transition, or
  // directly where the eye stands outdoors. `outside(d, id beyond)` decides what the outside shows
  // there (the sky or ground for id 0, else an exterior element) and returns false for nothing.
  template <class Outside>
  bool look(const glm::dvec3& d, Outside outside, double& transmittance) const {
    const int c = cellOf(d);
    if (c < 0) return false;
    const uint32_t id = ids_[size_t(c)];
    transmittance = 1;
    if (id == 0) return outdoors_ && outside(d, 0u);
    if (!s_.items.isElement(id)) return false;
    const Element& k = s_.items.mesh().elements[id - 1];
    if (isTransition(k.role)) {
      if (s_.optics.state(k) != TransitionState::Clear) return false;
      transmittance = photopic(s_.optics.transmittance(k, std::abs(glm::dot(d, k.normal))));
      return transmittance > 0 && outside(d, beyond_[size_t(c)]);
    }
    if (k.role == Role::Exterior) return outdoors_ && outside(d, id);
    return false;
  }

  // The item seen along d: 0 for nothing, or behind the frame.
  uint32_t id(const glm::dvec3& d) const {
    const int c = cellOf(d);
    return c < 0 ? 0u : ids_[size_t(c)];
  }

 private:
  const ViewSources& s_;
  Frame frame_;
  HemicubeLayout layout_;
  std::vector<uint32_t> ids_, beyond_;
  bool outdoors_ = false;
};

}  // namespace

ViewCoefficients computeViewCoefficients(const ViewSources& s, const ViewCamera& view, int size, int samples) {
  DAYFLUX_CHECK_GT(size, 1);
  DAYFLUX_CHECK_GT(samples, 0);
  ViewCoefficients out;
  out.view = view;
  out.size = size;
  out.columns = s.columns;
  const FisheyeFrame f = fisheyeFrame(view);
  // The hemicube around the line of sight covers the fisheye's hemisphere; its cells are a
  // fraction of a fisheye pixel so each sample finds its own.
  const Frame frame = Frame::fromNormal(f.forward);
  const EyeView eye(s, view.position, frame, std::max(256, size * samples));
  const Mesh& mesh = s.items.mesh();
  SurfaceRows rows(s, out);

  // A sample's term: a surface (room element, closed shade, exterior patch, ground) or the sky.
  auto sampleTerm = [&](const glm::dvec3& d, Seen& seen) {
    const uint32_t id = eye.id(d);
    if (s.items.isElement(id)) {
      const Element& k = mesh.elements[id - 1];
      const bool front = glm::dot(k.normal, view.position - k.centroid) > 0;
      if (k.role == Role::Interior || s.optics.closedShade(k)) {
        if (!front) return false;
        seen = {false, rows.element(id - 1), 1.0};
        return true;
      }
    }
    double t = 1;
    const bool any = eye.look(
        d,
        [&](const glm::dvec3& dir, uint32_t beyond) {
          if (beyond == 0) {
            const sky::Enu e = s.orientation.toEnu(dir);
            if (e.z >= 0) {
              seen.sky = true;
            } else {
              seen = {false, rows.ground(), 1.0};
            }
            return true;
          }
          if (!s.items.isElement(beyond) || !s.exterior) return false;
          const Element& k = mesh.elements[beyond - 1];
          if (k.role != Role::Exterior || glm::dot(k.normal, view.position - k.centroid) <= 0) return false;
          const int q = s.exterior->local[k.patch];
          if (q < 0) return false;
          seen = {false, rows.exteriorPatch(q), 1.0};
          return true;
        },
        t);
    seen.transmittance = t;
    return any;
  };

  out.first.assign(size_t(size) * size_t(size) + 1, 0);
  std::vector<std::pair<uint32_t, double>> pixel_terms;
  const double h = 2.0 / size;
  for (int row = 0; row < size; ++row) {
    for (int col = 0; col < size; ++col) {
      const size_t p = size_t(row) * size_t(size) + size_t(col);
      out.first[p] = uint32_t(out.terms.size());
      pixel_terms.clear();
      const double u0 = col * h - 1, v0 = 1 - row * h;
      int inside = 0;
      double sky_weight = 0;
      for (int a = 0; a < samples; ++a) {
        for (int b = 0; b < samples; ++b) {
          const double u = u0 + (b + 0.5) * h / samples, v = v0 - (a + 0.5) * h / samples;
          if (u * u + v * v > 1) continue;
          ++inside;
          Seen seen;
          if (!sampleTerm(f.toWorld(glare::fisheyeDirectionAt(u, v)), seen)) continue;
          if (seen.sky) {
            sky_weight += seen.transmittance;
          } else {
            pixel_terms.emplace_back(seen.row, seen.transmittance);
          }
        }
      }
      if (inside == 0) continue;
      // The sky across one pixel varies little: its luminance is taken at the pixel's centre.
      if (sky_weight > 0) {
        const sky::Enu centre = s.orientation.toEnu(f.toWorld(glare::fisheyeDirection(size, row, col)));
        out.sky_directions.push_back({centre.x, centre.y, std::max(0.0, centre.z)});
        pixel_terms.emplace_back(kSkyTerm | uint32_t(out.sky_directions.size() - 1), sky_weight);
      }
      std::sort(pixel_terms.begin(), pixel_terms.end());
      for (size_t i = 0; i < pixel_terms.size();) {
        double w = 0;
        size_t j = i;
        for (; j < pixel_terms.size() && pixel_terms[j].first == pixel_terms[i].first; ++j) w += pixel_terms[j].second;
        out.terms.push_back({pixel_terms[i].first, float(w / inside)});
        i = j;
      }
    }
  }
  out.first.back() = uint32_t(out.terms.size());
  rows.transposeInto(out.surface_columns);
  // Sky terms follow the surfaces, whose count is known only now.
  for (auto& t : out.terms) {
    if (t.what & kSkyTerm) t.what = uint32_t(out.surfaces) + (t.what & ~kSkyTerm);
  }

  out.sun_through.assign(s.sun_directions.size(), 0.0f);
  out.sun_in_view.resize(s.sun_directions.size());
  for (size_t i = 0; i < s.sun_directions.size(); ++i) {
    const glm::dvec3 d = glm::normalize(s.orientation.toScene(s.sun_directions[i]));
    out.sun_in_view[i] = glm::vec3(f.toLocal(d));
    if (glm::dot(d, f.forward) <= 0) continue;
    double t = 0;
    if (eye.look(d, [](const glm::dvec3&, uint32_t beyond) { return beyond == 0; }, t)) out.sun_through[i] = float(t);
  }
  return out;
}

void addViewImage(const ViewCoefficients& v, const HourOutside& hour, std::vector<float>& image) {
  const size_t K = v.columns.patches;
  DAYFLUX_CHECK(hour.patch_luminance != nullptr && hour.patch_luminance->size() == K);
  DAYFLUX_CHECK_EQ(image.size(), size_t(v.size) * size_t(v.size));
  // Each active column's weight times its column: sums along contiguous surfaces, which the
  // compiler vectorises (a dot product per surface would be a serial reduction).
  std::vector<float> luminance(v.surfaces + v.sky_directions.size(), 0.0f);
  auto addColumn = [&](size_t k, double weight) {
    if (weight == 0) return;
    const float w = float(weight);
    const float* c = &v.surface_columns[k * v.surfaces];
    float* l = luminance.data();
    for (size_t r = 0; r < v.surfaces; ++r) l[r] += w * c[r];
  };
  for (size_t k = 0; k < K; ++k) addColumn(k, (*hour.patch_luminance)[k]);
  addColumn(v.columns.ground(), hour.ground_luminance);
  if (hour.sun_index >= 0 && hour.direct_normal > 0) {
    for (const auto& [b, w] : hour.sun_bins) addColumn(v.columns.sun(b), hour.direct_normal * w);
  }
  // Sun-bin weights may be negative (second-order interpolation): no surface goes below 0.
  for (size_t r = 0; r < v.surfaces; ++r) luminance[r] = std::max(0.0f, luminance[r]);
  for (size_t i = 0; i < v.sky_directions.size(); ++i) {
    luminance[v.surfaces + i] = hour.sky ? float(hour.sky_scale * hour.sky->relativeLuminance(v.sky_directions[i])) : 0.0f;
  }
  for (size_t p = 0; p + 1 < v.first.size(); ++p) {
    float sum = 0;
    for (uint32_t t = v.first[p]; t < v.first[p + 1]; ++t) sum += v.terms[t].weight * luminance[v.terms[t].what];
    image[p] += sum;
  }
}

}  // namespace dayflux::annual
