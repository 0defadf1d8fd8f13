// EGL without any window system. A headless NVIDIA GPU is reached through the device platform
// (EGL_EXT_platform_device), so that is tried first, preferring a device backed by real
// hardware (one with a DRM node) over Mesa's software device; Mesa's surfaceless platform is the
// fallback. The context is made current with no surface (EGL_KHR_surfaceless_context).
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "core/error.h"
#include "gl/context.h"

namespace dayflux::gl {
namespace {

bool hasExtension(const char* list, const char* name) {
  if (!list) return false;
  const size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)); p += n) {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  }
  return false;
}

std::string eglErrorText(EGLint e) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "0x%04x", unsigned(e));
  return buf;
}

// EGL hands out one EGLDisplay per native display, and eglTerminate on it destroys every context
// made on it, not just the caller's. Each context therefore holds a reference to its display,
// and the display is terminated only when the last context (or failed attempt) lets it go.
class DisplayReferences {
 public:
  // Initialises the display on its first reference; false (and no reference) if it fails.
  static bool acquire(EGLDisplay display) {
    std::lock_guard<std::mutex> lock(mutex());
    int& count = counts()[display];
    if (count == 0) {
      EGLint major = 0, minor = 0;
      if (!eglInitialize(display, &major, &minor)) {
        counts().erase(display);
        return false;
      }
    }
    ++count;
    return true;
  }
  static void release(EGLDisplay display) {
    std::lock_guard<std::mutex> lock(mutex());
    auto it = counts().find(display);
    if (it == counts().end()) return;
    if (--it->second == 0) {
      counts().erase(it);
      eglTerminate(display);
    }
  }

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  static std::map<EGLDisplay, int>& counts() {
    static std::map<EGLDisplay, int> c;
    return c;
  }
};

class EglContextImpl final : public Context {
 public:
  EglContextImpl() {
    std::string why;
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (hasExtension(client, "EGL_EXT_platform_device")) {
      if (tryDevicePlatform(why)) return;
    } else {
      why = "no EGL_EXT_platform_device";
    }
    if (hasExtension(client, "EGL_MESA_platform_surfaceless")) {
      display_ = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
      if (display_ != EGL_NO_DISPLAY && tryDisplay("egl-surfaceless", why)) return;
    } else {
      why += "; no EGL_MESA_platform_surfaceless";
    }
    throw InternalError("egl: " + why);
  }
  ~EglContextImpl() override {
    if (display_ == EGL_NO_DISPLAY) return;
    // Only this context is let go: another one current on this thread stays current.
    if (isCurrent()) eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    DisplayReferences::release(display_);
  }

 protected:
  bool isCurrent() const override { return eglGetCurrentContext() == context_; }
  void bind() const override {
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      throw InternalError("egl: eglMakeCurrent failed (" + eglErrorText(eglGetError()) + ")");
    }
  }

 private:
  bool tryDevicePlatform(std::string& why) {
    auto queryDevices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    auto queryDeviceString = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
        eglGetProcAddress("eglQueryDeviceStringEXT"));
    if (!queryDevices || !queryDeviceString) {
      why = "eglQueryDevicesEXT missing";
      return false;
    }
    EGLint count = 0;
    if (!queryDevices(0, nullptr, &count) || count <= 0) {
      why = "no EGL devices";
      return false;
    }
    std::vector<EGLDeviceEXT> devices(count);
    queryDevices(count, devices.data(), &count);
    // Hardware devices first: they expose a DRM node; Mesa's software device does not.
    std::vector<EGLDeviceEXT> ordered;
    for (auto d : devices) {
      if (hasExtension(queryDeviceString(d, EGL_EXTENSIONS), "EGL_EXT_device_drm")) {
        ordered.push_back(d);
      }
    }
    for (auto d : devices) {
      if (!hasExtension(queryDeviceString(d, EGL_EXTENSIONS), "EGL_EXT_device_drm")) {
        ordered.push_back(d);
      }
    }
    for (auto d : ordered) {
      display_ = eglGetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, d, nullptr);
      if (display_ != EGL_NO_DISPLAY && tryDisplay("egl-device", why)) return true;
      display_ = EGL_NO_DISPLAY;
    }
    return false;
  }

  bool tryDisplay(const std::string& kind, std::string& why) {
    if (!DisplayReferences::acquire(display_)) {
      why += (why.empty() ? "" : "; ") + kind + ": eglInitialize failed";
      return false;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
      why += "; " + kind + ": desktop OpenGL not offered";
      DisplayReferences::release(display_);
      return false;
    }
    const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                     EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint n = 0;
    const bool no_config = hasExtension(eglQueryString(display_, EGL_EXTENSIONS),
                                        "EGL_KHR_no_config_context");
    if (!eglChooseConfig(display_, config_attribs, &config, 1, &n) || n < 1) {
      if (!no_config) {
        why += "; " + kind + ": no OpenGL config";
        DisplayReferences::release(display_);
        return false;
      }
      config = EGL_NO_CONFIG_KHR;
    }
    const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attribs);
    if (context_ == EGL_NO_CONTEXT) {
      why += "; " + kind + ": eglCreateContext 4.5 core failed (" +
             eglErrorText(eglGetError()) + ")";
      DisplayReferences::release(display_);
      return false;
    }
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      why += "; " + kind + ": surfaceless eglMakeCurrent failed";
      eglDestroyContext(display_, context_);
      context_ = EGL_NO_CONTEXT;
      DisplayReferences::release(display_);
      return false;
    }
    try {
      initialise(kind, [](const char* name) {
        return reinterpret_cast<void*>(eglGetProcAddress(name));
      });
    } catch (...) {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      eglDestroyContext(display_, context_);
      context_ = EGL_NO_CONTEXT;
      DisplayReferences::release(display_);
      throw;
    }
    return true;
  }

  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<Context> createEglContext() { return std::make_unique<EglContextImpl>(); }

}  // namespace dayflux::gl
