// How the glTF loader reports problems (see gltf_diagnostics.h).
#include "scene/gltf_diagnostics.h"

#include <cstdio>

#include "core/error.h"

namespace dayflux::gltf {

void Diagnostics::fail(const std::string& element, const std::string& what) const {
  throw InputError(path_, element, what);
}

std::string indexed(const char* array, size_t i) {
  return std::string(array) + "[" + std::to_string(i) + "]";
}

std::string doesNotExist(const char* kind, long long index, size_t count, const char* kinds) {
  return std::string(kind) + " " + std::to_string(index) + " does not exist (" +
         std::to_string(count) + " " + kinds + ")";
}

std::string printable(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    size_t n = c < 0x80             ? 1
               : (c & 0xE0) == 0xC0 ? 2
               : (c & 0xF0) == 0xE0 ? 3
               : (c & 0xF8) == 0xF0 ? 4
                                    : 0;
    bool valid = n > 0 && i + n <= s.size() && !(n == 2 && c < 0xC2);
    for (size_t k = 1; valid && k < n; ++k)
      valid = (static_cast<unsigned char>(s[i + k]) & 0xC0) == 0x80;
    if (!valid) {
      out += '?';
      ++i;
    } else if (n == 1) {
      out += (c < 0x20 || c == 0x7f) ? '?' : char(c);
      ++i;
    } else {
      out.append(s, i, n);
      i += n;
    }
  }
  return out;
}

std::string inQuotes(const std::string& s) {
  // Appends rather than "'" + ... + "'": GCC 12 at -O3 warns falsely (-Wrestrict) on that form.
  std::string out(1, '\'');
  out += printable(s);
  out += '\'';
  return out;
}

std::string formatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string formatVec(const glm::dvec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%g, %g, %g)", v.x, v.y, v.z);
  return buf;
}

}  // namespace dayflux::gltf
