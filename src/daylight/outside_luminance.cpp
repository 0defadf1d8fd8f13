#include "daylight/outside_luminance.h"

namespace dayflux {

const std::vector<float>& OutsideLuminance::cellTable(const Frame& frame,
                                                      const HemicubeLayout& layout) {
  const auto key = std::make_tuple(frame.n.x, frame.n.y, frame.n.z, frame.t1.x, frame.t1.y,
                                   frame.t1.z);
  auto [it, inserted] = cache_.try_emplace(key);
  std::vector<float>& table = it->second;
  if (inserted || table.size() != layout.cellCount()) {
    table.resize(layout.cellCount());
    for (size_t c = 0; c < table.size(); ++c) {
      table[c] = float(luminance(frame.toWorld(layout.localDirection(c))));
    }
  }
  return table;
}

}  // namespace dayflux
