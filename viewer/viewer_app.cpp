#include "viewer/viewer_app.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "core/error.h"
#include "core/math.h"
#include "io/images.h"
#include "viewer/benchmark_stats.h"
#include "viewer/glfw_context.h"
#include "viewer/result_files.h"
#include "viewer/scene_view.h"
#include "viewer/teach/teaching_mode.h"
#include "viewer/teach/teaching_solve.h"
#include "viewer/walk_camera.h"

namespace dayflux::viewer {

namespace {

constexpr Rgba kHudBack{0.05f, 0.05f, 0.05f, 0.7f};
constexpr Rgba kHudInk{1, 1, 1, 1};
constexpr float kHudScale = 1.5f;

// Standing in the middle of the interior at eye height, looking towards the windows.
WalkCamera defaultCamera(const DisplayMesh& mesh) {
  glm::dvec3 lo(1e300), hi(-1e300), window(0);
  double window_area = 0;
  bool interior = false;
  for (size_t t = 0; t < mesh.triangleCount(); ++t) {
    const uint32_t* i = &mesh.indices[3 * t];
    const glm::dvec3 a = mesh.positions[i[0]], b = mesh.positions[i[1]], c = mesh.positions[i[2]];
    if (mesh.triangle_role[t] == Role::Interior) {
      interior = true;
      for (const auto& p : {a, b, c}) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
      }
    } else if (isTransition(mesh.triangle_role[t])) {
      const double area = 0.5 * glm::length(glm::cross(b - a, c - a));
      window += area * (a + b + c) / 3.0;
      window_area += area;
    }
  }
  if (!interior) {
    lo = mesh.boundsLow();
    hi = mesh.boundsHigh();
  }
  glm::dvec3 eye = 0.5 * (lo + hi);
  eye.y = lo.y + std::min(1.6, 0.6 * (hi.y - lo.y));
  glm::dvec3 dir(0, 0, -1);
  if (window_area > 0) {
    glm::dvec3 to = window / window_area - eye;
    to.y = 0;
    if (glm::length(to) > 1e-6) dir = glm::normalize(to);
  }
  return WalkCamera(eye, dir, 70);
}

struct Input {
  bool dragging = false;
  int button = -1;
  double last_x = 0, last_y = 0, travelled = 0;
  double cursor_x = -1, cursor_y = -1;
  bool click = false;  // a press and release without dragging, this frame
  double click_x = 0, click_y = 0;
  int click_mods = 0;
  int press_mods = 0;
  double scroll = 0;
  std::vector<std::pair<int, int>> keys;  // key, mods pressed this frame
};

void onKey(GLFWwindow* w, int key, int, int action, int mods) {
  if (action == GLFW_PRESS || action == GLFW_REPEAT) {
    static_cast<Input*>(glfwGetWindowUserPointer(w))->keys.emplace_back(key, mods);
  }
}
void onButton(GLFWwindow* w, int button, int action, int mods) {
  Input& in = *static_cast<Input*>(glfwGetWindowUserPointer(w));
  if (action == GLFW_PRESS && !in.dragging) {
    in.dragging = true;
    in.press_mods = mods;
    in.button = button;
    glfwGetCursorPos(w, &in.last_x, &in.last_y);
    in.travelled = 0;
  } else if (action == GLFW_RELEASE && in.dragging && button == in.button) {
    in.dragging = false;
    if (in.travelled < 4 && button == GLFW_MOUSE_BUTTON_LEFT) {
      in.click = true;
      in.click_x = in.last_x;
      in.click_y = in.last_y;
      in.click_mods = in.press_mods;
    }
  }
}
void onScroll(GLFWwindow* w, double, double dy) { static_cast<Input*>(glfwGetWindowUserPointer(w))->scroll += dy; }

// The unit direction through pixel (x, y) (from the top-left) of a camera.
glm::dvec3 rayThrough(const ViewCamera& camera, double x, double y) {
  const glm::dmat4 inverse = glm::inverse(cameraViewProjection(camera));
  const double nx = 2 * (x + 0.5) / camera.width - 1, ny = 1 - 2 * (y + 0.5) / camera.height;
  const glm::dvec4 a = inverse * glm::dvec4(nx, ny, 1.0, 1.0), b = inverse * glm::dvec4(nx, ny, 0.5, 1.0);
  return glm::normalize(glm::dvec3(b) / b.w - glm::dvec3(a) / a.w);
}

std::string exposureText(double exposure) {
  char s[96];
  std::snprintf(s, sizeof s, "luminance, exposure %.3g per cd/m2 (%+.1f EV)", exposure, std::log2(exposure));
  return s;
}

class App {
 public:
  App(const ViewerOptions& options) : options_(options) {}
  int run();

 private:
  void openContext();
  void frame(double dt);
  void handleKey(int key, int mods);
  std::vector<std::string> hud() const;
  void resetScales();
  void automaticExposure(int width, int height);

  const ViewerOptions& options_;
  std::unique_ptr<GlfwContext> window_;
  std::unique_ptr<gl::Context> offscreen_;
  gl::Context* context_ = nullptr;
  std::unique_ptr<ResultFiles> result_;
  std::unique_ptr<TeachingSolve> solve_;
  std::unique_ptr<SceneView> view_;
  std::unique_ptr<TeachingMode> teaching_;
  WalkCamera camera_;
  Input input_;
  bool help_ = false, quit_ = false;
  double fps_ = 0;
  glm::vec4 under_cursor_{0, 0, 0, -1};
};

void App::openContext() {
  WindowOptions w;
  w.width = options_.width;
  w.height = options_.height;
  w.visible = options_.screenshot.empty();
  w.title = options_.teach ? "dayflux-view: teaching mode, " + options_.solve.request.scene_path
                           : "dayflux-view: " + options_.result;
  try {
    window_ = std::make_unique<GlfwContext>(w);
    context_ = window_.get();
  } catch (const InternalError& e) {
    // A screenshot needs no window: without a display it is drawn offscreen (EGL or OSMesa).
    if (options_.screenshot.empty()) throw;
    std::fprintf(stderr, "dayflux-view: %s; drawing offscreen instead\n", e.what());
    offscreen_ = gl::createOffscreenContext(gl::Backend::Auto);
    context_ = offscreen_.get();
  }
}

void App::resetScales() {
  view_->settings().scale = view_->automaticScale();
  if (options_.max_lux > 0) view_->settings().scale.max = options_.max_lux;
}

void App::automaticExposure(int width, int height) {
  if (solve_ && solve_->ambientLuminance() > 0) {
    // The level the room will reach, so that stepping the solve brightens it at a fixed exposure
    // (the photographic key 0.18, as the automatic exposure's).
    view_->settings().exposure = 0.18 / solve_->ambientLuminance();
  } else {
    view_->autoExpose(camera_.camera(width, height));
  }
}

int App::run() {
  // Everything the user gave is read and checked before a window opens.
  if (!options_.screenshot.empty()) {
    std::error_code ec;
    const std::filesystem::path dir = std::filesystem::absolute(options_.screenshot, ec).parent_path();
    if (!std::filesystem::is_directory(dir, ec) || access(dir.c_str(), W_OK) != 0) {
      throw InputError("option --screenshot", "", "cannot write " + options_.screenshot + ": no such directory or not writable");
    }
  }
  Progress progress(options_.solve.quiet);
  if (options_.teach) {
    solve_ = std::make_unique<TeachingSolve>(options_.solve.request, progress);
  } else {
    result_ = std::make_unique<ResultFiles>(loadResult(options_.result));
  }
  openContext();
  if (options_.teach) {
    solve_->start(*context_, progress);
    view_ = std::make_unique<SceneView>(*context_, solve_->displayMesh(), solve_->vertexValues(),
                                        solve_->background(), std::vector<SensorValue>{});
    teaching_ = std::make_unique<TeachingMode>(*solve_, *view_);
  } else {
    view_ = std::make_unique<SceneView>(*context_, result_->mesh, result_->values, result_->background,
                                        options_.no_sensors ? std::vector<SensorValue>{} : result_->sensors);
  }
  if (options_.camera) {
    camera_ = WalkCamera(options_.camera->position, options_.camera->direction, options_.camera->fov_degrees);
  } else if (solve_ && !solve_->scene().cameras.empty()) {
    const Camera& c = solve_->scene().cameras.front();
    camera_ = WalkCamera(c.position, c.direction, c.yfov_degrees);
  } else {
    camera_ = defaultCamera(view_->mesh());
  }
  ViewSettings& s = view_->settings();
  s.false_colour = options_.false_colour;
  resetScales();
  int width = options_.width, height = options_.height;
  if (window_) window_->framebufferSize(width, height);
  if (options_.exposure > 0) {
    s.exposure = options_.exposure;
  } else {
    automaticExposure(width, height);
  }

  if (teaching_) {
    const ViewCamera camera = camera_.camera(width, height);
    if (options_.shots > 0) teaching_->shoot(options_.shots);
    if (options_.sun) teaching_->selectSun();
    if (options_.click) {
      const auto [x, y] = *options_.click;
      const long triangle = view_->renderer().pick(view_->targets(), camera, x, y);
      teaching_->click(triangle, rayThrough(camera, x, y));
    }
    teaching_->update();
  }
  if (!options_.screenshot.empty()) {
    const ViewCamera camera = camera_.camera(width, height);
    view_->render(camera, [&](Overlay& o) {
      if (teaching_) teaching_->decorate(o, camera);
    });
    writePng(options_.screenshot, view_->targets().frame());
    return 0;
  }

  GLFWwindow* w = window_->window();
  glfwSetWindowUserPointer(w, &input_);
  glfwSetKeyCallback(w, onKey);
  glfwSetMouseButtonCallback(w, onButton);
  glfwSetScrollCallback(w, onScroll);
  const bool benchmark = options_.benchmark_seconds > 0;
  BenchmarkStats stats(options_.benchmark_seconds);
  window_->setSwapInterval(benchmark ? 0 : 1);
  double last = glfwGetTime();
  double fps_clock = last;
  size_t fps_frames = 0;
  while (!glfwWindowShouldClose(w) && !quit_) {
    glfwPollEvents();
    const double now = glfwGetTime();
    const double dt = std::min(0.25, now - last);
    last = now;
    if (benchmark) {
      if (!stats.running(now)) break;
      view_->measure(stats.measuringStages());
      // A full turn over the run: every direction of the room.
      camera_.turn(2 * kPiValue * dt / options_.benchmark_seconds);
    }
    frame(dt);
    const double before_swap = glfwGetTime();
    window_->swapBuffers();
    if (benchmark) {
      if (stats.measuringStages()) context_->api().Finish();
      const double end = glfwGetTime();
      stats.frame(end - now, view_->lastTimes(), end - before_swap, view_->renderer().drawnTriangles());
    }
    ++fps_frames;
    if (now - fps_clock >= 0.5) {
      fps_ = double(fps_frames) / (now - fps_clock);
      fps_clock = now;
      fps_frames = 0;
    }
  }
  if (benchmark) {
    std::fputs(stats.report(view_->targets().width(), view_->targets().height(),
                            view_->renderer().triangleCount(), context_->info().renderer).c_str(),
               stdout);
  }
  return 0;
}

void App::handleKey(int key, int mods) {
  ViewSettings& s = view_->settings();
  if (teaching_ && teaching_->key(key, mods)) return;
  switch (key) {
    case GLFW_KEY_ESCAPE: quit_ = true; break;
    case GLFW_KEY_H: help_ = !help_; break;
    case GLFW_KEY_V: s.false_colour = !s.false_colour; break;
    case GLFW_KEY_G: s.sensors = !s.sensors; break;
    case GLFW_KEY_L:
      s.scale.log = !s.scale.log;
      if (s.scale.log) {
        s.scale.min = std::max(1e-3, s.scale.max / 1e3);
      } else {
        s.scale.min = 0;
      }
      break;
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD:
      if (s.false_colour) s.scale = steppedScale(s.scale, +1);
      else s.exposure *= std::pow(2.0, 1.0 / 3);
      break;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT:
      if (s.false_colour) s.scale = steppedScale(s.scale, -1);
      else s.exposure /= std::pow(2.0, 1.0 / 3);
      break;
    case GLFW_KEY_0:
    case GLFW_KEY_KP_0:
      resetScales();
      automaticExposure(view_->targets().width(), view_->targets().height());
      break;
    case GLFW_KEY_P:
      std::printf("--camera %s\n", camera_.spec().c_str());
      std::fflush(stdout);
      break;
    default: break;
  }
}

std::vector<std::string> App::hud() const {
  const ViewSettings& s = view_->settings();
  std::vector<std::string> lines;
  if (s.per_element) {
    lines.push_back(s.element_scale.title + " (false colour)");
  } else if (s.false_colour) {
    lines.push_back("illuminance, false colour, " + formatTick(s.scale.min) + " to " +
                    formatTick(s.scale.max) + " lux" + (s.scale.log ? " (log)" : ""));
  } else {
    lines.push_back(exposureText(s.exposure));
  }
  if (under_cursor_.w >= 0) {
    if (s.per_element) {
      lines.push_back("under the cursor: " + formatStatistic(under_cursor_.w) + " " + s.element_scale.unit);
    } else {
      const double l = photopic(glm::dvec3(under_cursor_));
      lines.push_back("under the cursor: " + formatStatistic(under_cursor_.w) + " lux, " +
                      formatStatistic(l) + " cd/m2");
    }
  } else {
    lines.push_back("under the cursor: no surface");
  }
  char speed[96];
  std::snprintf(speed, sizeof speed, "speed %.2g m/s   %.0f fps   H: keys", camera_.speed(), fps_);
  lines.push_back(speed);
  if (teaching_) {
    for (const auto& t : teaching_->status()) lines.push_back(t);
  }
  if (help_) {
    lines.push_back("");
    for (const auto& k : keyHelp(teaching_ != nullptr)) lines.push_back(k);
  }
  return lines;
}

void App::frame(double dt) {
  GLFWwindow* w = window_->window();
  int width = 0, height = 0;
  window_->framebufferSize(width, height);
  if (width < 1 || height < 1) return;  // minimised
  for (const auto& [key, mods] : input_.keys) handleKey(key, mods);
  input_.keys.clear();
  if (input_.scroll != 0) {
    camera_.scaleSpeed(input_.scroll);
    input_.scroll = 0;
  }
  double cx, cy;
  glfwGetCursorPos(w, &cx, &cy);
  int ww = 1, wh = 1;
  glfwGetWindowSize(w, &ww, &wh);
  const double sx = double(width) / std::max(1, ww), sy = double(height) / std::max(1, wh);
  if (input_.dragging) {
    const double dx = cx - input_.last_x, dy = cy - input_.last_y;
    input_.travelled += std::abs(dx) + std::abs(dy);
    camera_.look(dx, dy);
    input_.last_x = cx;
    input_.last_y = cy;
  }
  const double boost = glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ? 4 : 1;
  auto down = [&](int k) { return glfwGetKey(w, k) == GLFW_PRESS ? 1.0 : 0.0; };
  camera_.move(boost * (down(GLFW_KEY_W) - down(GLFW_KEY_S)), boost * (down(GLFW_KEY_D) - down(GLFW_KEY_A)),
               boost * (down(GLFW_KEY_R) - down(GLFW_KEY_F)), dt);
  const ViewCamera camera = camera_.camera(width, height);
  if (input_.click && teaching_) {
    const double px = input_.click_x * sx, py = input_.click_y * sy;
    // Shift-click looks through the glass (at the sky beyond a window).
    const long triangle = view_->renderer().pick(view_->targets(), camera, int(px), int(py),
                                                 (input_.click_mods & GLFW_MOD_SHIFT) != 0);
    teaching_->click(triangle, rayThrough(camera, px, py));
  }
  input_.click = false;
  if (teaching_) teaching_->update();
  view_->render(camera, [&](Overlay& o) {
    if (teaching_) teaching_->decorate(o, camera);
    const auto lines = hud();
    float tw = 0;
    for (const auto& l : lines) tw = std::max(tw, textWidth(l, kHudScale));
    const float line = kTextLineHeight * kHudScale;
    o.rect(8, 8, tw + 16, line * float(lines.size()) + 12, kHudBack);
    float y = 15;
    for (const auto& l : lines) {
      o.text(16, y, l, kHudScale, kHudInk);
      y += line;
    }
  });
  // What lies under the cursor, read from this frame (the scalar and the luminance).
  under_cursor_ = view_->targets().hdrPixel(int(cx * sx), int(cy * sy));
  window_->present(view_->targets().frameFramebuffer(), view_->targets().width(), view_->targets().height());
}

}  // namespace

int runViewer(const ViewerOptions& options) {
  App app(options);
  return app.run();
}

}  // namespace dayflux::viewer
