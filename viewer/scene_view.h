#pragma once
// One frame of the viewer, whatever window (or offscreen context) it goes to: the scene pass,
// luminance or false colour, the sensor values where they are, the legend, and whatever else the
// caller draws over it (the walkthrough's read-outs, the teaching panels). The window loop, the
// --screenshot path and the tests all draw through this.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "gl/context.h"
#include "viewer/composite_pass.h"
#include "viewer/frame_targets.h"
#include "viewer/legend.h"
#include "viewer/overlay.h"
#include "viewer/result_files.h"
#include "viewer/walkthrough_renderer.h"

namespace dayflux::viewer {

struct ViewSettings {
  bool false_colour = false;
  double exposure = 1;        // display value per cd/m2
  ColourScale scale;          // illuminance in false colour
  bool sensors = true;        // draw the sensor values
  bool legend = true;         // in false colour
  // Per-element values (teaching mode) shown in false colour instead of the illuminance.
  bool per_element = false;
  ColourScale element_scale;
  std::vector<std::string> element_notes;
};

// Where a frame's time went (measured only when asked: each stage then ends with glFinish).
struct FrameTimes {
  double scene = 0, composite = 0, overlay = 0;  // seconds
};

class SceneView {
 public:
  SceneView(gl::Context& context, const DisplayMesh& mesh, const VertexValues& values,
            const Background& background, std::vector<SensorValue> sensors);

  void setValues(const VertexValues& values);
  void setElementValues(const std::vector<float>& values) { renderer_.setElementValues(values); }
  void setSensors(std::vector<SensorValue> sensors) { sensors_ = std::move(sensors); }

  ViewSettings& settings() { return settings_; }
  const ViewSettings& settings() const { return settings_; }
  const DisplayMesh& mesh() const { return mesh_; }
  const VertexValues& values() const { return values_; }
  const std::vector<SensorValue>& sensors() const { return sensors_; }

  // The automatic illuminance scale of the current values (ColourScale rules in legend.h).
  ColourScale automaticScale() const { return illuminanceScale(mesh_, values_); }
  // Sets the exposure from the log-average luminance this camera sees (the solver's rule for its
  // renderings, io/view_outputs' autoExposure).
  void autoExpose(const ViewCamera& camera);

  // Draws a frame into targets() at the camera's size; `decorate` adds overlay marks.
  void render(const ViewCamera& camera, const std::function<void(Overlay&)>& decorate = {});
  // The legend the last frame showed (bar at its pixel rows); valid when it showed one.
  const LegendLayout& legend() const { return legend_; }
  bool legendShown() const { return legend_shown_; }
  // The scale the false colour used in the last frame (illuminance or per-element).
  const ColourScale& activeScale() const;

  // Times each stage of render() from now on (the benchmark's breakdown); 0 stages otherwise.
  void measure(bool on) { measure_ = on; }
  const FrameTimes& lastTimes() const { return times_; }

  FrameTargets& targets() { return targets_; }
  WalkthroughRenderer& renderer() { return renderer_; }
  Overlay& overlay() { return overlay_; }
  CompositePass& composite() { return composite_; }
  gl::Context& context() { return context_; }

 private:
  gl::Context& context_;
  DisplayMesh mesh_;
  VertexValues values_;
  std::vector<SensorValue> sensors_;
  WalkthroughRenderer renderer_;
  FrameTargets targets_;
  CompositePass composite_;
  Overlay overlay_;
  ViewSettings settings_;
  LegendLayout legend_;
  bool legend_shown_ = false;
  bool measure_ = false;
  FrameTimes times_;
};

}  // namespace dayflux::viewer
