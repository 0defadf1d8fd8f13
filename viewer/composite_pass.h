#pragma once
// From the HDR frame to what is shown: luminance through exposure and the solver's tone curve,
// or the scalar in false colour through io/images' colour map.
#include <vector>

#include "gl/context.h"
#include "viewer/frame_targets.h"
#include "viewer/legend.h"

namespace dayflux::viewer {

// The tone curve's table: entry i is the display value (sRGB, 0..1) of exposed luminance
// x = kToneTop (i / (kToneSize - 1))^2: fine steps where the sRGB curve is steep, near black; the
// picture is within one 8-bit level of io/view_outputs' toneMap. Exposed for the tests.
inline constexpr int kToneSize = 8192;
inline constexpr double kToneTop = 16;  // 1 - exp(-16) is white to 8 bits
std::vector<float> toneTable();

struct DisplayScale {
  bool false_colour = false;
  double exposure = 1;  // display value per cd/m2 (luminance view)
  ColourScale scale;    // false-colour view
};

class CompositePass {
 public:
  explicit CompositePass(gl::Context& context);
  ~CompositePass();
  CompositePass(const CompositePass&) = delete;
  CompositePass& operator=(const CompositePass&) = delete;

  // HDR frame -> finished frame (targets.frameFramebuffer()).
  void composite(FrameTargets& targets, const DisplayScale& display);

 private:
  gl::Context& context_;
  unsigned tone_program_ = 0, false_colour_program_ = 0, vao_ = 0, colour_map_ = 0;
  unsigned tone_buffer_ = 0, tone_texture_ = 0;
};

}  // namespace dayflux::viewer
