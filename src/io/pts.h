#pragma once
// Radiance's sensor point files: "x y z dx dy dz" per line, blank lines and # comments allowed.
#include <string>
#include <vector>

#include "radiosity/sensors.h"

namespace dayflux {

// Throws InputError("<path>", "line N", what) for a line that is not six finite numbers, a zero
// direction, an unreadable or empty file.
std::vector<Sensor> readPts(const std::string& path);
// The same from text already in memory (`name` is used in messages).
std::vector<Sensor> parsePts(const std::string& text, const std::string& name);

}  // namespace dayflux
