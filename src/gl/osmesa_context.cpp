// OSMesa: Mesa's off-screen renderer (llvmpipe). The 1x1 colour buffer only satisfies
// OSMesaMakeCurrent; everything is drawn into framebuffer objects, because OSMesa's own buffer
// was measured here to differ from an FBO in a few pixels per million (Mesa llvmpipe).
// glcorearb.h (through context.h) must come before osmesa.h's GL/gl.h, which would otherwise
// claim GL 1.1 without the function-pointer types the table needs.
#include "gl/context.h"

#include <GL/osmesa.h>

#include <array>

#include "core/error.h"

namespace dayflux::gl {
namespace {

class OSMesaContextImpl final : public Context {
 public:
  OSMesaContextImpl() {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0,
                           OSMESA_STENCIL_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 4, OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx_) throw InternalError("osmesa: OSMesaCreateContextAttribs failed for GL 4.5 core");
    makeCurrent();
    initialise("osmesa", [](const char* name) {
      return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
    });
  }
  ~OSMesaContextImpl() override {
    if (ctx_) OSMesaDestroyContext(ctx_);
  }

 protected:
  bool isCurrent() const override { return OSMesaGetCurrentContext() == ctx_; }
  void bind() const override {
    if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
      throw InternalError("osmesa: OSMesaMakeCurrent failed");
    }
  }

 private:
  OSMesaContext ctx_ = nullptr;
  // OSMesa writes into it only through the default framebuffer, which nothing draws into.
  mutable std::array<unsigned char, 4> buffer_{};
};

}  // namespace

std::unique_ptr<Context> createOSMesaContext() { return std::make_unique<OSMesaContextImpl>(); }

}  // namespace dayflux::gl
