#include "io/pts.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/math.h"

namespace dayflux {

std::vector<Sensor> parsePts(const std::string& text, const std::string& name) {
  std::vector<Sensor> sensors;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream fields(line);
    std::string field;
    double v[6];
    int n = 0;
    const std::string where = "line " + std::to_string(number);
    while (fields >> field) {
      if (n == 6) throw InputError(name, where, "more than six numbers (expected x y z dx dy dz)");
      errno = 0;
      char* end = nullptr;
      const double x = std::strtod(field.c_str(), &end);
      if (end == field.c_str() || *end != '\0') {
        throw InputError(name, where, "'" + field + "' is not a number");
      }
      if (!std::isfinite(x) || errno == ERANGE) {
        throw InputError(name, where, "'" + field + "' is not a finite number");
      }
      v[n++] = x;
    }
    if (n == 0) continue;
    if (n != 6) {
      throw InputError(name, where,
                       "expected six numbers (x y z dx dy dz), found " + std::to_string(n));
    }
    const glm::dvec3 d(v[3], v[4], v[5]);
    const auto unit = unitDirection(d);
    if (!unit) throw InputError(name, where, "the direction (dx dy dz) is zero");
    sensors.push_back({{v[0], v[1], v[2]}, *unit});
  }
  if (sensors.empty()) throw InputError(name, "", "no sensor points in the file");
  return sensors;
}

std::vector<Sensor> readPts(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the sensor file");
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw InputError(path, "", "cannot read the sensor file");
  return parsePts(s.str(), path);
}

}  // namespace dayflux
