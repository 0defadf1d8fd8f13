#pragma once
// The viewer's OpenGL 4.5 core context: a GLFW window (X11 under Xvfb in CI), its function table
// loaded through glfwGetProcAddress like the library's contexts load theirs. Everything is drawn
// into framebuffer objects, the finished frame copied onto the window, so a hidden window serves
// --screenshot as well as a visible one serves the walkthrough.
#include <string>

#include "gl/context.h"

struct GLFWwindow;

namespace dayflux::viewer {

struct WindowOptions {
  int width = 1280, height = 800;
  bool visible = true;
  std::string title = "dayflux-view";
};

class GlfwContext final : public gl::Context {
 public:
  // Throws InternalError (no display, no 4.5 core context) with GLFW's reason.
  explicit GlfwContext(const WindowOptions& options);
  ~GlfwContext() override;

  GLFWwindow* window() const { return window_; }
  // 0: no vsync (the benchmark), 1: vsync.
  void setSwapInterval(int interval);
  void swapBuffers();
  // Copies the colour of framebuffer object `fbo` (width x height) onto the window's back buffer.
  void present(unsigned fbo, int width, int height);
  // The window's framebuffer size in pixels.
  void framebufferSize(int& width, int& height) const;

 protected:
  bool isCurrent() const override;
  void bind() const override;

 private:
  GLFWwindow* window_ = nullptr;
  PFNGLBLITFRAMEBUFFERPROC blit_ = nullptr;  // not in gl::Api: only the window needs it
};

}  // namespace dayflux::viewer
