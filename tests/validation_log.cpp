#include "validation_log.h"

#include <cstdio>
#include <cstdlib>
#include <mutex>

#include <nlohmann/json.hpp>

namespace dayflux::test {

void logValidation(const ValidationCase& c, const std::string& quantity, double measured,
                   double expected, double tolerance, bool absolute) {
  const char* path = std::getenv("DAYFLUX_VALIDATION_LOG");
  if (!path || !*path) return;
  nlohmann::json j;
  j["section"] = c.section;
  j["case"] = c.name;
  j["checks"] = c.checks;
  j["source"] = c.source;
  j["quantity"] = quantity;
  j["measured"] = measured;
  j["expected"] = expected;
  j["tolerance"] = tolerance;
  j["absolute"] = absolute;
  if (const char* gl = std::getenv("DAYFLUX_GL")) j["backend"] = gl;
  // One line per write, appended: several test processes may write the same log.
  static std::mutex m;
  std::lock_guard<std::mutex> lock(m);
  if (FILE* f = std::fopen(path, "a")) {
    const std::string line = j.dump() + "\n";
    std::fwrite(line.data(), 1, line.size(), f);
    std::fclose(f);
  }
}

}  // namespace dayflux::test
