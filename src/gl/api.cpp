#include "gl/api.h"

#include <string>

namespace dayflux::gl {

std::string Api::load(const std::function<void*(const char*)>& lookup) {
#define DAYFLUX_GL_LOAD(type, name) \
  name = reinterpret_cast<type>(lookup("gl" #name)); \
  if (!name) return "gl" #name;
  DAYFLUX_GL_FUNCTIONS(DAYFLUX_GL_LOAD)
#undef DAYFLUX_GL_LOAD
  return {};
}

}  // namespace dayflux::gl
