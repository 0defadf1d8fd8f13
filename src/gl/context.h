#pragma once
// One small interface over the ways dayflux gets an OpenGL 4.5 core context: OSMesa, EGL
// (device platform first, for a headless GPU; Mesa's surfaceless platform otherwise) and, in the
// viewer, a GLFW window. Everything drawn goes into framebuffer objects, so no back-end needs a
// visible surface.
//
// Several contexts may live in one process, one after another or at once (a library user, the
// viewer and a test each hold their own). `api()` makes its context current on the calling
// thread before handing out the function table, so code that reaches GL through a context never
// draws into another one by accident.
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

  // Makes the context current on this thread (a no-op when it already is).
  void makeCurrent() const {
    if (!isCurrent()) bind();
  }
  const Api& api() const {
    makeCurrent();
    return api_;
  }
  const ContextInfo& info() const { return info_; }

 protected:
  Context() = default;
  virtual bool isCurrent() const = 0;
  // Throws InternalError when the context cannot be made current.
  virtual void bind() const = 0;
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
