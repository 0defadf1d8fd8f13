#include "viewer/benchmark_stats.h"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <thread>

namespace dayflux::viewer {

namespace {
// CPU time of the whole process, llvmpipe's rasteriser threads included.
double processSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}
}  // namespace

bool BenchmarkStats::running(double now) {
  if (start_ < 0) {
    start_ = now;
    cpu_start_ = processSeconds();
  }
  const double elapsed = now - start_;
  if (!staged_ && elapsed >= 0.75 * seconds_) {
    staged_ = true;
    rate_end_ = now;
    cpu_end_ = processSeconds();
  }
  return elapsed < seconds_;
}

void BenchmarkStats::frame(double seconds, const FrameTimes& stages, double swap, size_t drawn) {
  if (!staged_) {
    ++rate_frames_;
    frame_seconds_.push_back(seconds);
    return;
  }
  stage_sum_.scene += stages.scene;
  stage_sum_.composite += stages.composite;
  stage_sum_.overlay += stages.overlay;
  swap_sum_ += swap;
  drawn_sum_ += double(drawn);
  ++staged_frames_;
}

std::string BenchmarkStats::report(int width, int height, size_t triangles, const std::string& renderer) const {
  const double wall = std::max(1e-9, rate_end_ - start_);
  const double frames = double(std::max<size_t>(rate_frames_, 1));
  std::vector<double> t = frame_seconds_;
  std::sort(t.begin(), t.end());
  auto at = [&](double f) { return t.empty() ? 0.0 : 1e3 * t[size_t(f * double(t.size() - 1))]; };
  const double n = double(std::max<size_t>(staged_frames_, 1));
  char s[1024];
  std::snprintf(s, sizeof s,
                "dayflux-view benchmark: %.1f fps (%zu frames in %.2f s), %dx%d, %zu triangles, %s\n"
                "  frame times: median %.1f ms, fastest tenth %.1f ms, slowest tenth %.1f ms; "
                "CPU %.1f ms a frame (all threads; %u cores)\n"
                "  a frame's stages: scene %.1f ms (%.0f triangles after culling), tone map %.1f ms, "
                "overlays %.1f ms, swap %.1f ms\n",
                double(rate_frames_) / wall, rate_frames_, wall, width, height, triangles, renderer.c_str(),
                at(0.5), at(0.1), at(0.9), 1e3 * (cpu_end_ - cpu_start_) / frames,
                std::thread::hardware_concurrency(), 1e3 * stage_sum_.scene / n, drawn_sum_ / n,
                1e3 * stage_sum_.composite / n, 1e3 * stage_sum_.overlay / n, 1e3 * swap_sum_ / n);
  return s;
}

}  // namespace dayflux::viewer
