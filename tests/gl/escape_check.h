#pragma once
// Energy accounting checked apart from the solver's tally: the flux that reached the transition
// surfaces from inside, measured at each transition element by a virtual photometer facing into
// the room (what the room's surfaces give off, and what other transition elements let in towards
// it), times the element's area. In a model with no cracks and no back faces in view, that is all
// the interior solve may report as escaped; a back face that wins a depth tie, or a hole, makes
// the solver's tally larger. Direct sun onto a transition surface is left out of both: the sun
// beam is delivered to the room's surfaces only.
#include <doctest/doctest.h>

#include <cstdio>

#include "daylight/daylight_view.h"
#include "daylight/pipeline.h"
#include "gl_fixture.h"
#include "radiosity/item_scene.h"

namespace dayflux::test {

inline double fluxOntoTransitions(const SolveResult& r, const SolveRequest& request) {
  ItemScene items(testContext(), r.scene, r.mesh);
  const Orientation orientation(request.north);
  OutsideLuminance outside(r.daylight, orientation);
  TransitionOptics optics(r.scene, request.fresnel);
  DaylightView view(items, outside, optics, r.exitance, nullptr);
  SensorMeter meter(items, 256, request.solver.hybrid);
  double flux = 0;
  for (const Element& w : r.mesh.elements) {
    if (!isTransition(w.role)) continue;
    const Sensor at{w.centroid + items.eyeOffset() * w.normal, w.normal};
    flux += meter.measure(at, r.exitance, r.daylight.sky ? &view : nullptr).illuminance * w.area;
  }
  return flux;
}

// The interior solve's escaped flux against the flux onto the transition surfaces. The two
// differ by the hemicubes' own discretisation (patches shoot from their centres, the photometers
// gather at each element): 1.8 % of the escaped flux at the default resolution, 1 % at
// --hemicube 512, in the two-storey test building.
inline void checkEscapeIsThroughTransitions(const SolveResult& r, const SolveRequest& request,
                                            const char* name) {
  const double onto = fluxOntoTransitions(r, request);
  std::printf("%s: interior injected %.1f lm, escaped %.1f lm (%.1f %%), onto transitions %.1f lm\n",
              name, r.interior.injected, r.interior.escaped,
              r.interior.injected > 0 ? 100 * r.interior.escaped / r.interior.injected : 0.0, onto);
  CAPTURE(name);
  CHECK(r.interior.escaped == doctest::Approx(onto).epsilon(0.03).scale(1e-3 * r.interior.injected));
}

}  // namespace dayflux::test
