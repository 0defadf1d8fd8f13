#include "daylight/window_transfer.h"

#include <algorithm>
#include <memory>

namespace dayflux {

Frame outwardFrame(const Frame& inward) {
  Frame f;
  f.t1 = inward.t1;
  f.t2 = -inward.t2;
  f.n = -inward.n;
  return f;
}

namespace {

// What a closed shade behind window element w sends into the room: tau of all the glazing lets
// through (the cells' flux, and the sun's beam where its direction shows the sky outside).
glm::dvec3 throughShade(const Element& w, const Frame& out, const HemicubeLayout& layout,
                        const std::vector<uint32_t>& ids, const HemicubeLayout& inward,
                        const std::vector<glm::dvec3>& weights, const TransitionOptics& optics,
                        const SunOnShades* sun) {
  glm::dvec3 flux(0);
  for (size_t c = 0; c < weights.size(); ++c) flux += weights[c] * inward.deltaFormFactor(c);
  if (sun && sun->normal_illuminance > 0) {
    const double cos_out = glm::dot(sun->to_sun, out.n);
    const int c = cos_out > 0 ? layout.cellOf(out.toLocal(sun->to_sun)) : -1;
    if (c >= 0 && ids[size_t(c)] == 0) {
      flux += w.area * sun->normal_illuminance * cos_out * optics.glazingTransmittance(w, cos_out);
    }
  }
  return optics.closedShade(w)->transmittance * flux;
}

}  // namespace

WindowTransferStats transferThroughWindows(ItemWorkers& workers, const OutsideLuminance& outside,
                                           const TransitionOptics& optics,
                                           const std::vector<glm::dvec3>& exterior_exitance,
                                           RadiositySolver& interior, int resolution,
                                           Progress* progress, const SunOnShades* sun) {
  WindowTransferStats stats;
  const Mesh& mesh = workers.items(0).mesh();
  // Gathering outside may use a coarser hemicube than the interior shot: each inward cell
  // takes the outward cell that holds its reversed direction.
  const HemicubeLayout layout(resolution);
  const HemicubeLayout& inward = interior.layout();
  std::vector<uint32_t> outward_cell(inward.cellCount());
  for (size_t c = 0; c < outward_cell.size(); ++c) {
    const glm::dvec3 d = inward.localDirection(c);
    outward_cell[c] = uint32_t(layout.cellOf({-d.x, d.y, d.z}));
  }
  // Looking out, exterior elements are seen with their exitance; the interior and the glazing
  // only occlude, so they are drawn as their original triangles.
  const DrawSet out_draw{roleBit(Role::Exterior),
                         roleBit(Role::Interior) | roleBit(Role::Window) | roleBit(Role::Opening)};
  std::vector<uint32_t> transitions;
  for (uint32_t j = 0; j < mesh.elements.size(); ++j) {
    if (isTransition(mesh.elements[j].role)) transitions.push_back(j);
  }
  // Each worker gathers and measures its elements' shots with its own caches; the shots are
  // then taken in element order, so the solve's sums do not depend on who drew what.
  struct Worker {
    OutsideLuminance outside;
    TransitionOptics optics;
    HemicubeIntegrator integrator;
    std::vector<uint32_t> ids, ids_in;
    std::vector<glm::dvec3> gathered, weights;
  };
  std::vector<std::unique_ptr<Worker>> per_worker;
  for (int k = 0; k < workers.size(); ++k) {
    per_worker.push_back(std::make_unique<Worker>(
        Worker{outside, optics, HemicubeIntegrator(inward, workers.items(k), interior.options().hybrid), {}, {},
               std::vector<glm::dvec3>(layout.cellCount()), std::vector<glm::dvec3>(inward.cellCount())}));
  }
  struct Transfer {
    bool shaded = false, shoots = false;
    glm::dvec3 emitted{0};  // a closed shade's Lambertian flux
    RadiositySolver::DirectionalShot shot;
  };
  auto gatherAndMeasure = [&](int k, uint32_t element) {
    Worker& wk = *per_worker[size_t(k)];
    ItemScene& items = workers.items(k);
    const Element& w = mesh.elements[element];
    const Frame in = Frame::fromNormal(w.normal);
    const Frame out = outwardFrame(in);
    const glm::dvec3 eye_out = w.centroid + items.eyeOffset() * out.n;
    items.renderHemicube(layout, eye_out, out, out_draw, wk.ids);
    const std::vector<float>& sky = wk.outside.cellTable(out, layout);
    for (size_t c = 0; c < wk.ids.size(); ++c) {
      const uint32_t id = wk.ids[c];
      if (id == 0) {
        wk.gathered[c] = glm::dvec3(sky[c]);
      } else if (items.isElement(id)) {
        // Exterior element: Lambertian, seen from its front or not at all.
        const Element& e = mesh.elements[id - 1];
        wk.gathered[c] = glm::dot(e.normal, eye_out - e.centroid) > 0 ? exterior_exitance[id - 1] / kPiValue
                                                                       : glm::dvec3(0);
      } else {
        wk.gathered[c] = glm::dvec3(0);
      }
    }
    // Reversed: the inward cell c carries what the outward mirrored cell gathered, through the
    // glass at that cell's angle. Flux into a cell is pi L T A dF.
    const std::vector<glm::dvec3>& t = wk.optics.cellTable(w, inward);
    bool any = false;
    for (size_t c = 0; c < wk.weights.size(); ++c) {
      wk.weights[c] = kPiValue * w.area * wk.gathered[outward_cell[c]] * t[c];
      any = any || wk.weights[c].x > 0 || wk.weights[c].y > 0 || wk.weights[c].z > 0;
    }
    Transfer transfer;
    if (wk.optics.state(w) == TransitionState::Shaded) {
      transfer.shaded = true;
      transfer.emitted = throughShade(w, out, layout, wk.ids, inward, wk.weights, wk.optics, sun);
    } else if (any) {
      transfer.shoots = true;
      transfer.shot = interior.measureDirectional(items, wk.integrator, wk.ids_in, w.centroid, in, wk.weights);
    }
    return transfer;
  };
  if (progress) progress->begin("window transfer", double(transitions.size()));
  // Taken in element order; in batches, to bound the memory the measured shots hold.
  workers.forEachInOrder(
      transitions.size(), 16, [&](int k, size_t i) { return gatherAndMeasure(k, transitions[i]); },
      [&](size_t i, const Transfer& t) {
        stats.hemicubes += 1;
        const double before = interior.injectedFlux();
        if (t.shaded) {
          interior.addEmitted(transitions[i], t.emitted);
        } else if (t.shoots) {
          interior.takeDirectional(t.shot);
          stats.hemicubes += 1;
        }
        stats.transmitted += interior.injectedFlux() - before;
        ++stats.elements;
        return true;
      },
      [&](size_t done) {
        if (progress) progress->update(double(done));
      });
  if (progress) progress->end(std::to_string(stats.elements) + " elements");
  return stats;
}

}  // namespace dayflux
