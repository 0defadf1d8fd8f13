#pragma once
// One small interface over the ways dayflux gets an OpenGL 4.5 core context: OSMesa, EGL
// (device platform first, for a headless GPU; Mesa's surfaceless platform otherwise) and, in the
// viewer, a GLFW window. Everything drawn goes into framebuffer objects, so no back-end needs a
// visible surface.
#include <memory>
#include <string>

#include "gl/api.h"

namespace dayflux::gl {

enum class Backend { Auto, OSMesa, Egl };

// "auto", "osmesa", "egl"; throws InputError naming `option` otherwise.
Backend parseBackend(const std::string& text, const std::string& option = "option --gl");
std::string backendName(Backend b);

struct ContextInfo {
  std::string backend;  // "osmesa", "egl-device", "egl-surfaceless", "glfw"
  std::string vendor, renderer, version;
};

class Context {
 public:
  virtual ~Context() = default;
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  virtual void makeCurrent() = 0;
  const Api& api() const { return api_; }
  const ContextInfo& info() const { return info_; }

 protected:
  Context() = default;
  // Loads the function table and reads the vendor strings; throws InternalError if the context
  // is not a usable 4.5 core context. Call with the context current.
  void initialise(const std::string& backend, const std::function<void*(const char*)>& lookup);

 private:
  Api api_;
  ContextInfo info_;
};

// Makes and makes current an offscreen context. Auto tries EGL, then OSMesa. Throws
// InternalError listing why each tried back-end failed.
std::unique_ptr<Context> createOffscreenContext(Backend backend);

// Per-kind factories (one source file each).
std::unique_ptr<Context> createOSMesaContext();  // throws InternalError
std::unique_ptr<Context> createEglContext();     // throws InternalError

}  // namespace dayflux::gl
