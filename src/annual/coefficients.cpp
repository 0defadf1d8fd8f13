#include "annual/coefficients.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <numeric>
#include <tuple>
#include <unordered_map>

#include "core/error.h"
#include "daylight/exterior_direct.h"
#include "daylight/sun_beam.h"
#include "daylight/transition_optics.h"
#include "daylight/window_transfer.h"
#include "radiosity/item_workers.h"
#include "radiosity/sensors.h"
#include "scene/orientation.h"
#include "scene/transition_check.h"

namespace dayflux::annual {

namespace {

// The interreflection among the patches of one role, for many right-hand sides at once:
// incident flux phi = direct + F^T (rho phi), with F the patch-to-patch form factors from one
// hemicube per patch (the rows a shooting solve would use). Element-level direct light is kept
// by the caller; only the reflected part is spread evenly over each patch's elements.
class PatchTransport {
 public:
  // `reflectance`: of an element of each receiving patch (photopic); its material's when empty.
  // Each patch's hemicube is drawn on `workers`.
  PatchTransport(ItemWorkers& workers, RoleMask receivers, DrawSet draw, const SolverOptions& options,
                 size_t& hemicubes, const std::function<double(const Element&)>& reflectance = {}) {
    const Mesh& mesh = workers.items(0).mesh();
    local_.assign(mesh.patches.size(), -1);
    for (uint32_t p = 0; p < mesh.patches.size(); ++p) {
      const Element& e = mesh.elements[mesh.patches[p].first_element];
      if (!((receivers >> uint32_t(e.role)) & 1u)) continue;
      local_[p] = int(patches_.size());
      patches_.push_back(p);
      rho_.push_back(float(reflectance ? reflectance(e) : photopic(e.reflectance)));
    }
    const size_t n = patches_.size();
    f_.assign(n * n, 0.0f);
    rows_.resize(n);
    std::vector<size_t> reflecting;  // a black patch reflects nothing: its row is never used
    for (size_t q = 0; q < n; ++q) {
      if (rho_[q] > 0) reflecting.push_back(q);
    }
    std::vector<std::unique_ptr<RadiositySolver>> solvers;
    for (int k = 0; k < workers.size(); ++k) {
      solvers.push_back(std::make_unique<RadiositySolver>(workers.items(k), receivers, draw, options));
    }
    // Each item writes only its own patch's row of f_ and rows_.
    workers.forEach(reflecting.size(), [&](int k, size_t i) {
      const size_t q = reflecting[i];
      const Patch& patch = mesh.patches[patches_[q]];
      for (const HemicubeShare& s : solvers[size_t(k)]->formFactorsFrom(patch.centroid, Frame::fromNormal(patch.normal))) {
        const int p = local_[mesh.elements[s.element].patch];
        if (p < 0) continue;
        f_[q * n + size_t(p)] += float(s.value.x);
        rows_[q].push_back({s.element, float(s.value.x)});
      }
    });
    hemicubes += reflecting.size();
  }
  struct RowEntry {
    uint32_t element;
    float factor;
  };
  // Patch q's form factors to the receiving elements (its hemicube's row).
  const std::vector<RowEntry>& row(size_t q) const { return rows_[q]; }
  size_t size() const { return patches_.size(); }
  int local(uint32_t patch) const { return local_[patch]; }
  uint32_t global(size_t q) const { return patches_[q]; }
  float reflectance(size_t q) const { return rho_[q]; }

  // direct: n x columns incident flux (lm); returns the total incident flux.
  std::vector<float> solve(const std::vector<float>& direct, size_t columns) const {
    const size_t n = patches_.size();
    std::vector<float> phi = direct, reflected(n * columns), next(n * columns);
    double start = 0;
    for (float v : direct) start += std::abs(v);
    for (int iteration = 0; iteration < 200; ++iteration) {
      for (size_t q = 0; q < n; ++q) {
        for (size_t k = 0; k < columns; ++k) reflected[q * columns + k] = rho_[q] * phi[q * columns + k];
      }
      next = direct;
      for (size_t q = 0; q < n; ++q) {
        if (rho_[q] <= 0) continue;
        const float* r = &reflected[q * columns];
        for (size_t p = 0; p < n; ++p) {
          const float f = f_[q * n + p];
          if (f == 0) continue;
          float* out = &next[p * columns];
          for (size_t k = 0; k < columns; ++k) out[k] += f * r[k];
        }
      }
      double change = 0;
      for (size_t i = 0; i < next.size(); ++i) change += std::abs(next[i] - phi[i]);
      phi.swap(next);
      if (change <= 1e-5 * std::max(start, 1e-30)) break;
    }
    return phi;
  }

 private:
  std::vector<uint32_t> patches_;
  std::vector<int> local_;
  std::vector<float> f_;  // f_[q * n + p]: from patch q to patch p
  std::vector<float> rho_;
  std::vector<std::vector<RowEntry>> rows_;
};

// The centres of Reinhart MF:subdivision patches within reach of any of the sun's directions:
// the bins the sun is interpolated between (the sun's path covers a band of the sky, so only a
// fraction of the patches are ever needed).
std::vector<sky::Enu> sunBins(const std::vector<sky::Enu>& suns, int subdivision) {
  std::vector<sky::Enu> bins;
  const double reach = std::cos(20 * sky::kDeg / subdivision);
  for (const sky::SkyPatch& p : sky::reinhartPatches(subdivision)) {
    for (const sky::Enu& s : suns) {
      if (glm::dot(p.centre, s) >= reach) {
        bins.push_back(p.centre);
        break;
      }
    }
  }
  return bins;
}


// The outside column (sky patch, or the ground below the horizon) along each cell of a
// hemicube, per frame: every element of a planar window, and every sensor facing the same way,
// looks out along the same cell directions, so each frame's table is made once.
class CellColumns {
 public:
  CellColumns(const std::vector<sky::SkyPatch>& patches, int ground, const Orientation& orientation)
      : patches_(patches), ground_(ground), orientation_(orientation) {}
  int at(const glm::dvec3& world_direction) const {
    const sky::Enu d = orientation_.toEnu(world_direction);
    return d.z >= 0 ? sky::patchContaining(patches_, d) : ground_;
  }
  const std::vector<int>& table(const Frame& f, const HemicubeLayout& layout) {
    const auto key = std::make_tuple(f.n.x, f.n.y, f.n.z, f.t1.x, f.t1.y, f.t1.z, layout.resolution());
    auto found = cache_.find(key);
    if (found != cache_.end()) return found->second;
    std::vector<int>& t = cache_[key];
    t.resize(layout.cellCount());
    for (size_t c = 0; c < t.size(); ++c) t[c] = at(f.toWorld(layout.localDirection(c)));
    return t;
  }

 private:
  const std::vector<sky::SkyPatch>& patches_;
  int ground_;
  const Orientation& orientation_;
  std::map<std::tuple<double, double, double, double, double, double, int>, std::vector<int>> cache_;
};

}  // namespace

std::vector<std::pair<size_t, double>> sunBinWeights(const std::vector<sky::Enu>& bins,
                                                     const sky::Enu& sun) {
  std::vector<std::pair<double, size_t>> by_angle;
  for (size_t b = 0; b < bins.size(); ++b) {
    by_angle.emplace_back(std::acos(std::clamp(glm::dot(bins[b], sun), -1.0, 1.0)), b);
  }
  const size_t n = std::min<size_t>(6, by_angle.size());
  std::partial_sort(by_angle.begin(), by_angle.begin() + long(n), by_angle.end());
  std::vector<std::pair<size_t, double>> w;
  if (n > 0 && by_angle[0].first < 1e-9) return {{by_angle[0].second, 1.0}};
  // Weights that reproduce any function varying linearly across the sky near the sun (sum 1,
  // no first moment in the tangent plane), of least weighted norm, favouring the nearest bins:
  // second-order accurate where inverse-distance weights are only first-order.
  if (n >= 3) {
    const Frame f = Frame::fromNormal(sun);
    double m[3][3] = {}, inv_w[6], tx[6], ty[6];
    for (size_t i = 0; i < n; ++i) {
      const glm::dvec3 d = bins[by_angle[i].second];
      tx[i] = glm::dot(d, f.t1);
      ty[i] = glm::dot(d, f.t2);
      inv_w[i] = by_angle[i].first * by_angle[i].first;  // weight 1 / angle^2
      const double a[3] = {1, tx[i], ty[i]};
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) m[r][c] += a[r] * a[c] / inv_w[i];
      }
    }
    // Solve m x = (1, 0, 0) by Cramer's rule.
    const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                       m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                       m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    double scale = 0;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) scale = std::max(scale, std::abs(m[r][c]));
    }
    if (std::abs(det) > 1e-9 * scale * scale * scale) {
      const double x0 = (m[1][1] * m[2][2] - m[1][2] * m[2][1]) / det;
      const double x1 = -(m[1][0] * m[2][2] - m[1][2] * m[2][0]) / det;
      const double x2 = (m[1][0] * m[2][1] - m[1][1] * m[2][0]) / det;
      double worst = 0;
      for (size_t i = 0; i < n; ++i) {
        const double wi = (x0 + x1 * tx[i] + x2 * ty[i]) / inv_w[i];
        w.emplace_back(by_angle[i].second, wi);
        worst = std::max(worst, std::abs(wi));
      }
      if (worst < 3) return w;  // a well-posed fit; wild weights mean the bins are in a line
      w.clear();
    }
  }
  double sum = 0;
  for (size_t i = 0; i < std::min<size_t>(3, n); ++i) {
    const double weight = 1 / (by_angle[i].first + 0.02);
    w.emplace_back(by_angle[i].second, weight);
    sum += weight;
  }
  for (auto& [b, weight] : w) weight /= sum;
  return w;
}

namespace {

// The exterior, direct per outside column (sky patches, the ground dome, the sun's bins), then
// interreflected among its patches: their exitance per column.
void solveExterior(ItemWorkers& workers, const Mesh& mesh, const SolveRequest& solve, const std::vector<sky::SkyPatch>& patches,
                   const std::vector<sky::Enu>& sun_bins, const Orientation& orientation, ExteriorSolution& result,
                   Progress& progress) {
  const size_t K = patches.size(), B = sun_bins.size();
  const size_t col_ground = K, col_sun = K + 1, outside = K + 1 + B;
  const RoleMask transition_roles = roleBit(Role::Window) | roleBit(Role::Opening);
  const DrawSet exterior_draw{roleBit(Role::Exterior), roleBit(Role::Interior) | transition_roles};
  progress.begin("exterior direct", double(K + K + B));
  const PatchTransport exterior(workers, roleBit(Role::Exterior), exterior_draw, solve.solver, result.hemicubes);
  const size_t n = exterior.size();
  std::vector<float> direct(n * outside, 0.0f);
  const double cell = mesh.exterior_element_size / solve.projection_cells;
  ProjectionOptions popt;
  popt.cells_per_element = solve.projection_cells;
  const sky::Sky unit(std::shared_ptr<const sky::SkyModel>(sky::makeSkyModel("uniform", 0, 0)), kPiValue);
  const auto unit_patches = sky::integratePatches(unit, patches);
  // Every parallel projection: each sky patch, the ground dome below it (mirrored patch by
  // patch, luminance 1, all into the ground's column), and each sun bin.
  struct Shine {
    sky::Enu to_source;
    double e;
    size_t column;
  };
  std::vector<Shine> shines;
  for (size_t p = 0; p < K; ++p) {
    const double e = glm::length(unit_patches[p].vector);
    shines.push_back({unit_patches[p].vector / e, e, p});
    sky::Enu d = unit_patches[p].vector;
    d.z = -d.z;
    shines.push_back({d / e, e, col_ground});
  }
  for (size_t b = 0; b < B; ++b) shines.push_back({sun_bins[b], 1.0, col_sun + b});
  // Drawn on the workers; what each delivers is added in the order above, since the ground's
  // column sums many.
  workers.forEachInOrder(
      shines.size(), 16,
      [&](int k, size_t i) {
        return projectedFlux(workers.items(k), orientation.toScene(shines[i].to_source), shines[i].e,
                             roleBit(Role::Exterior), exterior_draw, cell, popt);
      },
      [&](size_t i, const std::vector<std::pair<uint32_t, double>>& flux) {
        for (const auto& [j, f] : flux) {
          direct[size_t(exterior.local(mesh.elements[j].patch)) * outside + shines[i].column] += float(f);
        }
        ++result.projections;
        return true;
      },
      [&](size_t done) { progress.update(double(done)); });
  progress.end();
  progress.begin("exterior interreflection");
  const std::vector<float> phi = exterior.solve(direct, outside);
  result.exitance.assign(n * outside, 0.0f);
  for (size_t q = 0; q < n; ++q) {
    const double area = mesh.patches[exterior.global(q)].area;
    for (size_t k = 0; k < outside; ++k) {
      result.exitance[q * outside + k] = float(exterior.reflectance(q) * phi[q * outside + k] / area);
    }
  }
  result.local.assign(mesh.patches.size(), -1);
  for (uint32_t p = 0; p < mesh.patches.size(); ++p) result.local[p] = exterior.local(p);
  result.patches = n;
  result.solved = true;
  progress.end(std::to_string(n) + " patches");
}

// A transition element's outward hemicube: which source each cell shows (-1: none).
struct OutwardView {
  const HemicubeLayout& layout;
  const std::vector<uint32_t>& ids;
  const std::vector<int>& source;
  const Frame& frame;
};

// What window element `w` lets through its glazing from each source, from whatever direction
// (lm per cd/m2 of the source, or per lux of the sun's direct normal illuminance): what a
// diffusing shade behind the glass receives. The sun of each bin is seen where its direction
// falls on an outward cell that shows the sky.
std::vector<float> gatherThroughGlazing(const Element& w, const OutwardView& view, const HemicubeLayout& in_layout,
                                        const std::vector<uint32_t>& outward_cell,
                                        const std::vector<glm::dvec3>& inward_transmittance,
                                        const TransitionOptics& optics, const Orientation& orientation,
                                        const std::vector<sky::Enu>& sun_bins, size_t col_sun, size_t columns) {
  std::vector<float> g(columns, 0.0f);
  for (size_t c = 0; c < in_layout.cellCount(); ++c) {
    const int src = view.source[outward_cell[c]];
    if (src < 0) continue;
    g[size_t(src)] += float(kPiValue * w.area * photopic(inward_transmittance[c]) * in_layout.deltaFormFactor(c));
  }
  for (size_t b = 0; b < sun_bins.size(); ++b) {
    const glm::dvec3 to_sun = orientation.toScene(sun_bins[b]);
    const double cos_out = glm::dot(to_sun, view.frame.n);
    if (cos_out <= 0) continue;
    const int c = view.layout.cellOf(view.frame.toLocal(to_sun));
    if (c < 0 || view.ids[size_t(c)] != 0) continue;
    g[col_sun + b] += float(w.area * cos_out * photopic(optics.glazingTransmittance(w, cos_out)));
  }
  return g;
}

// Where each of a set's columns lies: sky patches, the ground, the sun bins (together the
// outside columns), then the exterior's patches as further sources of the interior.
struct Columns {
  size_t K = 0, B = 0;
  size_t col_ground = 0, col_sun = 0, outside = 0;
  size_t ext_first = 0, n_ext = 0, S = 0;
};

// What the interior stages share, read-only.
struct InteriorInputs {
  const Mesh& mesh;
  const Columns& cols;
  const ExteriorSolution* exterior;  // null without exterior geometry
  // The source column of exterior element j seen from inside: its patch, or -1 without exterior.
  int extSource(uint32_t j) const {
    return exterior ? int(cols.ext_first) + exterior->local[mesh.elements[j].patch] : -1;
  }
};

// The direct light through the windows, per element and source (lm), and each closed shade's
// own light per source (lm, what it sends into the room: its element then shows exitance like
// a room surface).
struct WindowLight {
  std::vector<float> direct_in;  // element x source
  std::unordered_map<uint32_t, std::vector<float>> shade_emitted;
};

// ---- window transfer: one gather and one shot per transition element, for all sources ----
// Each element's contribution is measured on a worker as the list of additions it makes, and
// the lists are added in element order, so the sums do not depend on the workers.
void transferColumns(ItemWorkers& workers, const InteriorInputs& in, const SolveRequest& solve,
                     const TransitionOptics& optics, const CellColumns& cell_columns, const Orientation& orientation,
                     const std::vector<sky::Enu>& sun_bins, WindowLight& light, size_t& hemicubes, Progress& progress) {
  const Mesh& mesh = in.mesh;
  const Columns& cols = in.cols;
  const size_t S = cols.S;
  const RoleMask transition_roles = roleBit(Role::Window) | roleBit(Role::Opening);
  const RoleMask interior_role = roleBit(Role::Interior);
  const DrawSet interior_draw{roleBit(Role::Interior) | transition_roles, roleBit(Role::Exterior)};
  const DrawSet out_draw{roleBit(Role::Exterior), roleBit(Role::Interior) | transition_roles};
  const int out_res = solve.window_hemicube > 0 ? solve.window_hemicube : solve.solver.hemicube;
  const HemicubeLayout out_layout(out_res), in_layout(solve.solver.hemicube);
  std::vector<uint32_t> outward_cell(in_layout.cellCount());
  for (size_t c = 0; c < outward_cell.size(); ++c) {
    const glm::dvec3 d = in_layout.localDirection(c);
    outward_cell[c] = uint32_t(out_layout.cellOf({-d.x, d.y, d.z}));
  }
  struct Worker {
    TransitionOptics optics;
    CellColumns cells;
    HemicubeIntegrator integrator;
    std::vector<uint32_t> ids_out, ids_in;
    std::vector<int> source;
    std::vector<double> factor;
  };
  std::vector<std::unique_ptr<Worker>> per_worker;
  for (int k = 0; k < workers.size(); ++k) {
    per_worker.push_back(std::make_unique<Worker>(Worker{optics, cell_columns,
                                                         HemicubeIntegrator(in_layout, workers.items(k), solve.solver.hybrid),
                                                         {}, {}, std::vector<int>(out_layout.cellCount()),
                                                         std::vector<double>(mesh.elements.size(), -1.0)}));
  }
  // What one element adds: to direct_in at flat indices, in order; or, behind a closed shade,
  // its emitted light per source and the form factors it spreads it along.
  struct Additions {
    bool blocked = false, shaded = false;
    std::vector<std::pair<size_t, float>> adds;
    std::vector<float> emitted;
    std::vector<std::pair<uint32_t, float>> spread;
  };
  auto measure = [&](int k, uint32_t element) {
    Worker& wk = *per_worker[size_t(k)];
    ItemScene& items = workers.items(k);
    Additions a;
    const Element& w = mesh.elements[element];
    if (wk.optics.state(w) == TransitionState::Blocked) {
      a.blocked = true;
      return a;
    }
    const Frame inf = Frame::fromNormal(w.normal), outf = outwardFrame(inf);
    const glm::dvec3 eye_out = w.centroid + items.eyeOffset() * outf.n;
    items.renderHemicube(out_layout, eye_out, outf, out_draw, wk.ids_out);
    const std::vector<int>& sky_of_cell = wk.cells.table(outf, out_layout);
    for (size_t c = 0; c < wk.ids_out.size(); ++c) {
      const uint32_t id = wk.ids_out[c];
      if (id == 0) {
        wk.source[c] = sky_of_cell[c];
      } else if (items.isElement(id)) {
        const Element& e = mesh.elements[id - 1];
        wk.source[c] = glm::dot(e.normal, eye_out - e.centroid) > 0 ? in.extSource(id - 1) : -1;
      } else {
        wk.source[c] = -1;
      }
    }
    const glm::dvec3 eye_in = w.centroid + items.eyeOffset() * inf.n;
    items.renderHemicube(in_layout, eye_in, inf, interior_draw, wk.ids_in);
    const std::vector<glm::dvec3>& trans = wk.optics.cellTable(w, in_layout);
    const auto& shares = wk.integrator.integrate(wk.ids_in, eye_in, inf, interior_role, nullptr);
    if (const ShadeGroup* shade = wk.optics.closedShade(w)) {
      a.shaded = true;
      a.emitted = gatherThroughGlazing(w, {out_layout, wk.ids_out, wk.source, outf}, in_layout, outward_cell, trans,
                                       wk.optics, orientation, sun_bins, cols.col_sun, S);
      for (float& v : a.emitted) v *= float(shade->transmittance);
      for (const HemicubeShare& s : shares) a.spread.emplace_back(s.element, float(s.value.x));
      return a;
    }
    std::vector<uint32_t> marked;
    for (const HemicubeShare& s : shares) {
      if (s.ray_cell < 0) {
        wk.factor[s.element] = s.scalar;
        marked.push_back(s.element);
      } else {
        const int src = wk.source[outward_cell[size_t(s.ray_cell)]];
        if (src >= 0) {
          a.adds.emplace_back(size_t(s.element) * S + size_t(src),
                              float(kPiValue * w.area * photopic(trans[size_t(s.ray_cell)]) * s.scalar));
        }
      }
    }
    for (size_t c = 0; c < wk.ids_in.size(); ++c) {
      const uint32_t id = wk.ids_in[c];
      if (!items.isElement(id) || wk.factor[id - 1] < 0) continue;
      const int src = wk.source[outward_cell[c]];
      if (src < 0) continue;
      a.adds.emplace_back(size_t(id - 1) * S + size_t(src),
                          float(kPiValue * w.area * photopic(trans[c]) * in_layout.deltaFormFactor(c) * wk.factor[id - 1]));
    }
    for (uint32_t j : marked) wk.factor[j] = -1;
    return a;
  };

  std::vector<uint32_t> transitions;
  for (uint32_t j = 0; j < mesh.elements.size(); ++j) {
    if (isTransition(mesh.elements[j].role)) transitions.push_back(j);
  }
  progress.begin("window transfer", double(transitions.size()));
  workers.forEachInOrder(
      transitions.size(), 8, [&](int k, size_t i) { return measure(k, transitions[i]); },
      [&](size_t i, Additions& a) {
        if (a.blocked) return true;
        hemicubes += 2;
        if (a.shaded) {
          // Lambertian: every element it sees takes its form factor's share of each source.
          for (const auto& [element, f] : a.spread) {
            float* d = &light.direct_in[size_t(element) * S];
            for (size_t src = 0; src < S; ++src) d[src] += f * a.emitted[src];
          }
          light.shade_emitted[transitions[i]] = std::move(a.emitted);
          return true;
        }
        for (const auto& [index, value] : a.adds) light.direct_in[index] += value;
        return true;
      },
      [&](size_t done) { progress.update(double(done)); });
  progress.end(std::to_string(transitions.size()) + " elements");
}

// ---- the sun's beam through the transitions, per bin: each bin has its own column ----
void sunBeamColumns(ItemWorkers& workers, const SolveRequest& solve, const TransitionOptics& optics,
                    const Orientation& orientation, const std::vector<sky::Enu>& sun_bins, const Columns& cols,
                    std::vector<float>& direct_in, size_t& projections, Progress& progress) {
  const size_t B = sun_bins.size();
  progress.begin("sun beams", double(B));
  ProjectionOptions bin_options;
  // Bins are many: their beams are drawn at half the cells of a single solve's.
  bin_options.cells_per_element = solve.projection_cells / 2;
  std::vector<TransitionOptics> worker_optics(size_t(workers.size()), optics);
  std::vector<size_t> drawn(B, 0);
  workers.forEach(
      B,
      [&](int k, size_t b) {
        const SunBeam beam(workers.items(k), worker_optics[size_t(k)], orientation.toScene(sun_bins[b]), 1.0, {},
                           bin_options, roleBit(Role::Interior));
        drawn[b] = beam.projections();
        beam.forEachFlux([&](uint32_t j, const glm::dvec3& flux) {
          direct_in[size_t(j) * cols.S + cols.col_sun + b] += float(photopic(flux));
        });
      },
      [&](size_t done) { progress.update(double(done)); });
  for (size_t d : drawn) projections += d;
  progress.end(std::to_string(B) + " bins");
}


// ---- interior interreflection, all outside columns at once ----
// Returns the room elements' (and closed shades') exitance, elements x outside columns, lm/m2.
std::vector<float> interiorExitance(ItemWorkers& workers, const InteriorInputs& in, const SolveRequest& solve,
                                    const TransitionOptics& optics, WindowLight& light, size_t& hemicubes,
                                    Progress& progress) {
  const Mesh& mesh = in.mesh;
  const Columns& cols = in.cols;
  const size_t outside = cols.outside, S = cols.S, n_ext = cols.n_ext;
  std::vector<float>& direct_in = light.direct_in;
  // The exterior's patches, as sources through the windows, become outside columns first: the
  // room then has as many right-hand sides as the sky, ground and sun.
  if (n_ext > 0) {
    const std::vector<float>& ext_exitance = in.exterior->exitance;
    for (uint32_t j = 0; j < mesh.elements.size(); ++j) {
      float* d = &direct_in[size_t(j) * S];
      for (size_t q = 0; q < n_ext; ++q) {
        const float via = d[cols.ext_first + q];
        if (via == 0) continue;
        const float* m = &ext_exitance[q * outside];
        for (size_t k = 0; k < outside; ++k) d[k] += via * m[k] / float(kPiValue);
      }
    }
    for (auto& [j, emitted] : light.shade_emitted) {
      for (size_t q = 0; q < n_ext; ++q) {
        const float via = emitted[cols.ext_first + q];
        if (via == 0) continue;
        const float* m = &ext_exitance[q * outside];
        for (size_t k = 0; k < outside; ++k) emitted[k] += via * m[k] / float(kPiValue);
      }
    }
  }
  progress.begin("interior interreflection");
  const RoleMask transition_roles = roleBit(Role::Window) | roleBit(Role::Opening);
  const RoleMask interior_role = roleBit(Role::Interior);
  const DrawSet interior_draw{roleBit(Role::Interior) | transition_roles, roleBit(Role::Exterior)};
  // A closed shade is a room surface too: it sends part of the room's light back in.
  const RoleMask room_side = light.shade_emitted.empty() ? interior_role : interior_role | transition_roles;
  const PatchTransport interior(workers, room_side, interior_draw, solve.solver, hemicubes, [&](const Element& e) {
    if (e.role == Role::Interior) return photopic(e.reflectance);
    const ShadeGroup* shade = optics.closedShade(e);
    return shade ? shade->reflectance : 0.0;
  });
  const size_t n_in = interior.size();
  std::vector<float> patch_direct(n_in * outside, 0.0f);
  for (uint32_t j = 0; j < mesh.elements.size(); ++j) {
    const int q = interior.local(mesh.elements[j].patch);
    if (q < 0) continue;
    for (size_t k = 0; k < outside; ++k) patch_direct[size_t(q) * outside + k] += direct_in[size_t(j) * S + k];
  }
  const std::vector<float> patch_total = interior.solve(patch_direct, outside);
  // The reflected light is gathered back to the elements along each patch's own form factors,
  // so a sunlit floor brightens the ceiling right above it, not its whole patch.
  std::vector<float> indirect(mesh.elements.size() * outside, 0.0f);  // incident lm
  std::vector<float> reflected(outside);
  for (size_t q = 0; q < n_in; ++q) {
    const float rho = interior.reflectance(q);
    if (rho <= 0) continue;
    for (size_t k = 0; k < outside; ++k) reflected[k] = rho * patch_total[q * outside + k];
    for (const auto& entry : interior.row(q)) {
      float* d = &indirect[size_t(entry.element) * outside];
      for (size_t k = 0; k < outside; ++k) d[k] += entry.factor * reflected[k];
    }
  }
  std::vector<float> exitance(mesh.elements.size() * outside, 0.0f);  // lm/m2
  for (uint32_t j = 0; j < mesh.elements.size(); ++j) {
    const Element& e = mesh.elements[j];
    const int q = interior.local(e.patch);
    if (q < 0) continue;
    const double rho = interior.reflectance(size_t(q));
    if (rho > 0) {
      for (size_t k = 0; k < outside; ++k) {
        exitance[size_t(j) * outside + k] =
            float(rho * (direct_in[size_t(j) * S + k] + indirect[size_t(j) * outside + k]) / e.area);
      }
    }
    const auto emitted = light.shade_emitted.find(j);
    if (emitted == light.shade_emitted.end()) continue;
    for (size_t k = 0; k < outside; ++k) exitance[size_t(j) * outside + k] += float(emitted->second[k] / e.area);
  }
  progress.end(std::to_string(n_in) + " patches");
  return exitance;
}

// ---- sensors: each one's row of every table, from its own hemicubes ----
// One per worker: its meter's buffers and its own copies of the optics' and the sky's caches.
class SensorCoefficients {
 public:
  struct Shared {
    const InteriorInputs& in;
    const CoefficientRequest& request;
    const std::vector<float>& exitance;      // elements x outside columns
    const std::vector<glm::dvec3>& sun_scene;  // every hour's sun, scene frame
  };
  SensorCoefficients(ItemScene& items, const Shared& shared, const TransitionOptics& optics,
                     const CellColumns& cell_columns)
      : items_(items),
        shared_(shared),
        optics_(optics),
        cells_(cell_columns),
        layout_(shared.request.solve.sensor_hemicube),
        integrator_(layout_, items, measuringOptions(shared.request.solve.solver.hybrid, shared.request.solve.sensor_exact)),
        e_(shared.in.cols.S),
        factor_(shared.in.mesh.elements.size(), -1.0) {}

  // Fills row si of out's tables and out.surroundings[si]; returns the hemicubes drawn.
  size_t measure(const Sensor& sensor, size_t si, Coefficients& out);

 private:
  // The source seen along world direction d past the transitions (`id_beyond`; or, outdoors,
  // directly): the sky patch, the ground or an exterior patch; -1 for nothing that carries
  // daylight. `cell`: the coarse cell d runs through (its column from the frame's table), or -1.
  int outsideSource(const glm::dvec3& d, uint32_t id_beyond, int cell, const glm::dvec3& eye) const;
  // Per cell (item `id` seen along d, `id_beyond` past it): the source and the weight (pi x
  // transmittance) a unit of its luminance gives.
  int cellSource(uint32_t id, const glm::dvec3& d, uint32_t id_beyond, int cell, const glm::dvec3& eye,
                 double& weight) const;
  // The beam on the sensor for every hour's sun: what its hemicube sees in that direction.
  void directSun(const Sensor& sensor, const Frame& frame, size_t si, Coefficients& out) const;
  uint32_t beyondOf(size_t c) const { return beyond_.empty() ? 0u : beyond_[c]; }

  ItemScene& items_;
  const Shared& shared_;
  TransitionOptics optics_;
  CellColumns cells_;
  HemicubeLayout layout_;
  HemicubeIntegrator integrator_;
  std::vector<uint32_t> ids_, beyond_, fine_beyond_;
  RefinedCells fine_;
  std::vector<double> e_;
  std::vector<double> factor_;
  const std::vector<int>* sky_of_cell_ = nullptr;
  bool outdoors_ = false;
};

int SensorCoefficients::outsideSource(const glm::dvec3& d, uint32_t id_beyond, int cell, const glm::dvec3& eye) const {
  if (id_beyond == 0) return cell >= 0 ? (*sky_of_cell_)[size_t(cell)] : cells_.at(d);
  if (!items_.isElement(id_beyond)) return -1;
  const Element& k = shared_.in.mesh.elements[id_beyond - 1];
  if (k.role != Role::Exterior || glm::dot(k.normal, eye - k.centroid) <= 0) return -1;
  return shared_.in.extSource(id_beyond - 1);
}

int SensorCoefficients::cellSource(uint32_t id, const glm::dvec3& d, uint32_t id_beyond, int cell,
                                   const glm::dvec3& eye, double& weight) const {
  const bool own_view = outdoors_ && shared_.request.outdoor_view;
  if (id == 0) {
    weight = kPiValue;
    return own_view ? outsideSource(d, 0, cell, eye) : -1;
  }
  if (!items_.isElement(id)) return -1;
  const Element& k = shared_.in.mesh.elements[id - 1];
  if (isTransition(k.role)) {
    weight = kPiValue * photopic(optics_.transmittance(k, std::abs(glm::dot(d, k.normal))));
    return outsideSource(d, id_beyond, cell, eye);
  }
  if (k.role == Role::Exterior && own_view) {
    weight = kPiValue;
    return shared_.in.extSource(id - 1);
  }
  return -1;
}

size_t SensorCoefficients::measure(const Sensor& sensor, size_t si, Coefficients& out) {
  const Mesh& mesh = shared_.in.mesh;
  const Columns& cols = shared_.in.cols;
  const size_t outside = cols.outside;
  size_t hemicubes = 0;
  const Frame frame = Frame::fromNormal(sensor.direction);
  items_.renderHemicube(layout_, sensor.position, frame, sensorDrawSet(), ids_);
  ++hemicubes;
  bool through = false;
  for (uint32_t id : ids_) through = through || (items_.isElement(id) && isTransition(mesh.elements[id - 1].role));
  out.surroundings[si] = surroundingsOf(items_, layout_, ids_, sensor.position);
  outdoors_ = out.surroundings[si].outdoors();
  // The same fine cells as a point-in-time solve's sensors, where thin occluders stand in
  // front of the windows; looked beyond with the same fine cells.
  refineOverTransitions(items_, layout_, sensor.position, frame, kSensorRefinement, sensorDrawSet(), fine_);
  const DrawSet beyond_draw{roleBit(Role::Exterior), roleBit(Role::Interior)};
  beyond_.clear();
  if (through || !fine_.empty()) {
    items_.renderHemicube(layout_, sensor.position, frame, beyond_draw, beyond_);
    ++hemicubes;
  }
  if (!fine_.empty()) items_.renderViews(fine_.views, fine_.width, fine_.height, beyond_draw, fine_beyond_);
  sky_of_cell_ = &cells_.table(frame, layout_);
  const bool own_view = outdoors_ && shared_.request.outdoor_view;
  std::fill(e_.begin(), e_.end(), 0.0);
  glm::dvec3 empty;
  const auto& shares = integrator_.integrate(ids_, sensor.position, frame, sensorSources(outdoors_), nullptr, &empty,
                                             &fine_, nullptr);
  std::vector<uint32_t> marked;
  for (const HemicubeShare& s : shares) {
    const Element& k = mesh.elements[s.element];
    if (k.role == Role::Interior || optics_.closedShade(k)) {
      // A room surface (or a closed shade): its exitance per source, weighted by the form factor.
      const double f = s.value.x;
      const float* m = &shared_.exitance[size_t(s.element) * outside];
      for (size_t src = 0; src < outside; ++src) e_[src] += f * m[src];
    } else if (s.ray_cell < 0) {
      factor_[s.element] = s.scalar;
      marked.push_back(s.element);
    } else {
      double weight = 0;
      const size_t c = size_t(s.ray_cell);
      const int src = cellSource(ids_[c], frame.toWorld(layout_.localDirection(c)), beyondOf(c), int(c),
                                 sensor.position, weight);
      if (src >= 0) e_[size_t(src)] += weight * s.scalar;
    }
  }
  // What each cell (or, where refined, each fine cell) shows, times its element's factor.
  auto addCell = [&](uint32_t id, const glm::dvec3& d, uint32_t id_beyond, int cell, double dff) {
    double f = 1;
    if (id != 0) {
      if (!items_.isElement(id) || factor_[id - 1] < 0) return;
      f = factor_[id - 1];
    } else if (!own_view) {
      return;
    }
    double weight = 0;
    const int src = cellSource(id, d, id_beyond, cell, sensor.position, weight);
    if (src >= 0) e_[size_t(src)] += weight * dff * f;
  };
  for (size_t c = 0; c < ids_.size(); ++c) {
    if (fine_.refined(uint32_t(c))) continue;
    addCell(ids_[c], frame.toWorld(layout_.localDirection(c)), beyondOf(c), int(c), layout_.deltaFormFactor(c));
  }
  for (size_t q = 0; q < fine_.ids.size(); ++q) {
    addCell(fine_.ids[q], frame.toWorld(fine_.dir[q]), fine_beyond_[fine_.pixel[q]], -1, fine_.dff[q]);
  }
  for (uint32_t j : marked) factor_[j] = -1;
  // Resolve the exterior's patches into the outside columns.
  for (size_t q = 0; q < cols.n_ext; ++q) {
    const double via = e_[cols.ext_first + q];
    if (via == 0) continue;
    for (size_t k = 0; k < outside; ++k) e_[k] += via * shared_.in.exterior->exitance[q * outside + k] / kPiValue;
  }
  for (size_t k = 0; k < cols.K; ++k) out.sky[si * cols.K + k] = float(e_[k]);
  out.ground[si] = float(e_[cols.col_ground]);
  for (size_t b = 0; b < cols.B; ++b) out.sun[si * cols.B + b] = float(e_[cols.col_sun + b]);
  directSun(sensor, frame, si, out);
  return hemicubes;
}

void SensorCoefficients::directSun(const Sensor& sensor, const Frame& frame, size_t si, Coefficients& out) const {
  const Mesh& mesh = shared_.in.mesh;
  const size_t H = shared_.sun_scene.size();
  for (size_t h = 0; h < H; ++h) {
    const glm::dvec3 d = shared_.sun_scene[h];
    const double cos_s = glm::dot(d, sensor.direction);
    if (cos_s <= 0) continue;
    const glm::dvec3 local = frame.toLocal(d);
    const int c = layout_.cellOf(local);
    if (c < 0) continue;
    // A point's view of the sun: the fine cell where the cell was refined (a blind's slat).
    uint32_t id = ids_[size_t(c)], id_beyond = beyondOf(size_t(c));
    if (fine_.refined(uint32_t(c))) {
      const uint32_t q = fine_.first[size_t(c)] + uint32_t(layout_.subCellOf(local, fine_.k));
      id = fine_.ids[q];
      id_beyond = fine_beyond_[fine_.pixel[q]];
    }
    double t = 0;
    if (id == 0) {
      t = outdoors_ && shared_.request.outdoor_view ? 1.0 : 0.0;
    } else if (items_.isElement(id) && isTransition(mesh.elements[id - 1].role) && id_beyond == 0) {
      const Element& w = mesh.elements[id - 1];
      t = photopic(optics_.transmittance(w, std::abs(glm::dot(d, w.normal))));
    }
    out.direct[si * H + h] = float(cos_s * t);
  }
}

}  // namespace

Coefficients computeCoefficients(const Scene& scene, const std::vector<Sensor>& sensors,
                                 const CoefficientRequest& request, Progress& progress) {
  Coefficients out;
  Stopwatch clock;
  auto record = [&](const std::string& name) {
    out.timings.push_back({name, clock.seconds()});
    clock.restart();
  };
  // The scene as the model check left it (windows already facing their rooms).
  const SolveRequest& solve = request.solve;
  progress.begin("meshing");
  std::vector<Viewpoint> extra = solve.viewpoints;
  for (const ViewCamera& v : request.views) extra.push_back({v.position, v.direction});
  const Mesh mesh = buildMesh(scene, solve.mesh, viewpointsOf(scene, sensors, extra));
  progress.end(std::to_string(mesh.elements.size()) + " elements");
  out.elements = mesh.elements.size();
  out.window_elements = mesh.count(Role::Window) + mesh.count(Role::Opening);
  auto context = gl::createOffscreenContext(solve.backend);
  out.gl = context->info();
  ItemScene items(*context, scene, mesh);
  ItemWorkers workers(items, *context, scene, solve.threads > 0 ? solve.threads : defaultWorkerCount());
  if (!workers.startWarning().empty()) out.warnings.push_back(workers.startWarning());
  const Orientation orientation(solve.north);
  record("mesh and gl");

  // ---- columns ----
  out.patches = request.sky_subdivision > 1 ? sky::reinhartPatches(request.sky_subdivision)
                                            : sky::tregenzaPatches();
  out.sun_bins = sunBins(request.sun_directions, request.sun_subdivision);
  Columns cols;
  cols.K = out.patches.size();
  cols.B = out.sun_bins.size();
  cols.col_ground = cols.K;
  cols.col_sun = cols.K + 1;
  cols.outside = cols.K + 1 + cols.B;

  // ---- exterior: solved once per scene (solveExterior), whatever the windows let in ----
  const bool has_exterior = mesh.count(Role::Exterior) > 0;
  std::shared_ptr<ExteriorSolution> exterior = request.exterior ? request.exterior : std::make_shared<ExteriorSolution>();
  if (has_exterior && !exterior->solved) {
    solveExterior(workers, mesh, solve, out.patches, out.sun_bins, orientation, *exterior, progress);
    out.hemicubes += exterior->hemicubes;  // drawn for this set; the others reuse them
    out.projections += exterior->projections;
  }
  record("exterior");

  // The interior's sources: the outside columns, then each exterior patch (unit luminance).
  cols.ext_first = cols.outside;
  cols.n_ext = has_exterior ? exterior->patches : 0;
  cols.S = cols.outside + cols.n_ext;
  const InteriorInputs in{mesh, cols, has_exterior ? exterior.get() : nullptr};

  TransitionOptics optics(scene, solve.fresnel, request.surface_states);
  const CellColumns cell_columns(out.patches, int(cols.col_ground), orientation);
  WindowLight light;
  light.direct_in.assign(mesh.elements.size() * cols.S, 0.0f);
  transferColumns(workers, in, solve, optics, cell_columns, orientation, out.sun_bins, light, out.hemicubes, progress);
  record("window transfer");
  sunBeamColumns(workers, solve, optics, orientation, out.sun_bins, cols, light.direct_in, out.projections, progress);
  record("sun beams");
  const std::vector<float> exitance = interiorExitance(workers, in, solve, optics, light, out.hemicubes, progress);
  record("interior interreflection");

  // ---- views: their fisheyes' coefficients ----
  if (!request.views.empty()) {
    progress.begin("views", double(request.views.size()));
    const ViewSources view_sources{items, optics, orientation, {cols.K, cols.B}, exitance,
                                   has_exterior ? exterior.get() : nullptr, request.sun_directions,
                                   request.outdoor_view};
    for (const ViewCamera& v : request.views) {
      out.views.push_back(computeViewCoefficients(view_sources, v, request.view_size));
      out.hemicubes += 2;
      progress.update(double(out.views.size()));
    }
    progress.end(std::to_string(out.views.size()) + " views");
    record("views");
  }

  // ---- sensors ----
  out.sensors = sensors.size();
  const size_t H = request.sun_directions.size();
  out.sky.assign(sensors.size() * cols.K, 0.0f);
  out.ground.assign(sensors.size(), 0.0f);
  out.sun.assign(sensors.size() * cols.B, 0.0f);
  out.direct.assign(sensors.size() * H, 0.0f);
  out.surroundings.assign(sensors.size(), SensorSurroundings{});
  std::vector<glm::dvec3> sun_scene;
  for (const auto& d : request.sun_directions) sun_scene.push_back(orientation.toScene(d));
  const SensorCoefficients::Shared shared{in, request, exitance, sun_scene};
  std::vector<std::unique_ptr<SensorCoefficients>> meters;
  for (int k = 0; k < workers.size(); ++k) {
    meters.push_back(std::make_unique<SensorCoefficients>(workers.items(k), shared, optics, cell_columns));
  }
  std::vector<size_t> drawn(sensors.size(), 0);
  progress.begin("sensors", double(sensors.size()));
  workers.forEach(
      sensors.size(), [&](int k, size_t si) { drawn[si] = meters[size_t(k)]->measure(sensors[si], si, out); },
      [&](size_t done) { progress.update(double(done)); });
  for (size_t d : drawn) out.hemicubes += d;
  progress.end(std::to_string(sensors.size()) + " points");
  record("sensors");
  return out;
}

}  // namespace dayflux::annual
