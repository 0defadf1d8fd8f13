#pragma once
// --benchmark's numbers: frames per second of the walkthrough as it runs (vsync off), frame-time
// spread, CPU time a frame (which other load on the machine inflates less than wall time), and
// where a frame's time goes, measured over the last quarter of the run with a glFinish after each
// stage (so those frames are not counted in the rate).
#include <cstddef>
#include <string>
#include <vector>

#include "viewer/scene_view.h"

namespace dayflux::viewer {

class BenchmarkStats {
 public:
  explicit BenchmarkStats(double seconds) : seconds_(seconds) {}

  // True while the run should go on; `now` in seconds from any fixed origin.
  bool running(double now);
  // Whether the frame about to be drawn is one of the timed-by-stage ones.
  bool measuringStages() const { return staged_; }
  // After each frame: its wall time, the stage times (when measured), the swap's time.
  void frame(double seconds, const FrameTimes& stages, double swap, size_t drawn_triangles);
  // The summary, three lines.
  std::string report(int width, int height, size_t triangles, const std::string& renderer) const;

 private:
  double seconds_;
  double start_ = -1, cpu_start_ = 0, rate_end_ = 0, cpu_end_ = 0;
  bool staged_ = false;
  size_t rate_frames_ = 0;
  std::vector<double> frame_seconds_;
  FrameTimes stage_sum_;
  double swap_sum_ = 0, drawn_sum_ = 0;
  size_t staged_frames_ = 0;
};

}  // namespace dayflux::viewer
