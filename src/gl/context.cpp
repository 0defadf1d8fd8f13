#include "gl/context.h"

#include <cstdio>

#include "core/error.h"

namespace dayflux::gl {

Backend parseBackend(const std::string& text, const std::string& option) {
  if (text == "auto") return Backend::Auto;
  if (text == "osmesa") return Backend::OSMesa;
  if (text == "egl") return Backend::Egl;
  throw InputError(option, "", "unknown GL back-end '" + text + "' (expected auto, osmesa or egl)");
}

std::string backendName(Backend b) {
  switch (b) {
    case Backend::Auto: return "auto";
    case Backend::OSMesa: return "osmesa";
    case Backend::Egl: return "egl";
  }
  return "?";
}

void Context::initialise(const std::string& backend,
                         const std::function<void*(const char*)>& lookup) {
  const std::string missing = api_.load(lookup);
  if (!missing.empty()) throw InternalError(backend + ": GL function " + missing + " not found");
  auto str = [&](GLenum e) {
    const GLubyte* s = api_.GetString(e);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string();
  };
  info_.backend = backend;
  info_.vendor = str(GL_VENDOR);
  info_.renderer = str(GL_RENDERER);
  info_.version = str(GL_VERSION);
  GLint major = 0, minor = 0;
  api_.GetIntegerv(GL_MAJOR_VERSION, &major);
  api_.GetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor < 45) {
    throw InternalError(backend + ": OpenGL 4.5 core is needed, the context offers '" +
                        info_.version + "'");
  }
}

std::unique_ptr<Context> createOffscreenContext(Backend backend) {
  if (backend == Backend::OSMesa) return createOSMesaContext();
  if (backend == Backend::Egl) return createEglContext();
  std::string reasons;
  try {
    return createEglContext();
  } catch (const InternalError& e) {
    reasons = e.what();
  }
  try {
    return createOSMesaContext();
  } catch (const InternalError& e) {
    reasons += "; ";
    reasons += e.what();
  }
  throw InternalError("no OpenGL context: " + reasons);
}

}  // namespace dayflux::gl
