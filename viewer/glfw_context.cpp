#include "viewer/glfw_context.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "core/error.h"

namespace dayflux::viewer {

namespace {
std::string last_glfw_error;
void onGlfwError(int, const char* description) { last_glfw_error = description ? description : "?"; }
// glfwTerminate destroys every window, so GLFW is shut down only with the last context.
int live_windows = 0;
void releaseGlfw() {
  if (--live_windows == 0) glfwTerminate();
}
}  // namespace

GlfwContext::GlfwContext(const WindowOptions& options) {
  glfwSetErrorCallback(onGlfwError);
  if (live_windows == 0 && !glfwInit()) {
    throw InternalError("glfw: cannot initialise (no display?): " + last_glfw_error);
  }
  ++live_windows;
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  glfwWindowHint(GLFW_DEPTH_BITS, 0);  // the scene's depth lives in the viewer's framebuffers
  glfwWindowHint(GLFW_STENCIL_BITS, 0);
  window_ = glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
  if (!window_) {
    const std::string reason = last_glfw_error;
    releaseGlfw();
    throw InternalError("glfw: no OpenGL 4.5 core window: " + reason);
  }
  makeCurrent();
  try {
    initialise("glfw", [](const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); });
    blit_ = reinterpret_cast<PFNGLBLITFRAMEBUFFERPROC>(glfwGetProcAddress("glBlitFramebuffer"));
    if (!blit_) throw InternalError("glfw: GL function glBlitFramebuffer not found");
  } catch (...) {
    glfwDestroyWindow(window_);
    releaseGlfw();
    throw;
  }
}

GlfwContext::~GlfwContext() {
  if (window_) glfwDestroyWindow(window_);
  releaseGlfw();
}

bool GlfwContext::isCurrent() const { return glfwGetCurrentContext() == window_; }

void GlfwContext::bind() const { glfwMakeContextCurrent(window_); }

void GlfwContext::setSwapInterval(int interval) { glfwSwapInterval(interval); }

void GlfwContext::swapBuffers() { glfwSwapBuffers(window_); }

void GlfwContext::present(unsigned fbo, int width, int height) {
  const gl::Api& gl = api();
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  gl.Disable(GL_SCISSOR_TEST);
  blit_(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
}

void GlfwContext::framebufferSize(int& width, int& height) const {
  glfwGetFramebufferSize(window_, &width, &height);
}

}  // namespace dayflux::viewer
