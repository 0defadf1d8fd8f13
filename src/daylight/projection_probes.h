#pragma once
// Probing an element in a parallel projection: rays to its centre and to points 95 % of the way
// to each corner. An element whose probes are all lit is in full light and gets its exact
// projected area; only partly shaded elements need the cells' count, and elements too small for
// the cells fall back on the centre ray (the hybrid step).
#include "scene/mesh.h"

namespace dayflux {

enum class ProbeResult { AllLit, CentreLit, CentreDark };

template <class Lit>
ProbeResult probeElement(const Mesh& mesh, const Element& e, const Lit& lit) {
  const bool centre = lit(e.centroid);
  bool all = centre;
  for (int k = 0; k < e.corners && all; ++k) {
    all = lit(e.centroid + 0.95 * (mesh.corner(e, k) - e.centroid));
  }
  if (all) return ProbeResult::AllLit;
  return centre ? ProbeResult::CentreLit : ProbeResult::CentreDark;
}

}  // namespace dayflux
