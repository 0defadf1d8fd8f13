// libFuzzer target: dayflux::parsePts (Radiance sensor point files) on arbitrary text.
// Accepted outcomes: sensors with finite positions and unit directions, or an InputError of one
// line starting with the name. Anything else (crash, sanitizer report, another exception, which
// escapes and aborts) is a bug.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"
#include "fuzz_common.h"
#include "io/pts.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string name = "fuzz.pts";
  using dayflux::fuzz::expect;
  try {
    const std::vector<dayflux::Sensor> sensors = dayflux::parsePts(text, name);
    expect(!sensors.empty(), "parsePts returned no sensors");
    for (const dayflux::Sensor& s : sensors) {
      expect(dayflux::fuzz::finite(s.position) && dayflux::fuzz::finite(s.direction),
             "sensor not finite");
      expect(std::abs(glm::length(s.direction) - 1.0) < 1e-9, "sensor direction not unit length");
    }
  } catch (const dayflux::InputError& e) {
    dayflux::fuzz::expectCleanMessage(e.what(), name);
  }
  return 0;
}
