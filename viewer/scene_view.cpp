#include "viewer/scene_view.h"

#include <chrono>

#include "io/view_outputs.h"
#include "viewer/sensor_marks.h"

namespace dayflux::viewer {

SceneView::SceneView(gl::Context& context, const DisplayMesh& mesh, const VertexValues& values,
                     const Background& background, std::vector<SensorValue> sensors)
    : context_(context),
      mesh_(mesh),
      values_(values),
      sensors_(std::move(sensors)),
      renderer_(context, mesh),
      targets_(context),
      composite_(context),
      overlay_(context) {
  renderer_.setValues(values_);
  renderer_.setBackground(background);
  settings_.scale = automaticScale();
}

void SceneView::setValues(const VertexValues& values) {
  values_ = values;
  renderer_.setValues(values_);
}

void SceneView::autoExpose(const ViewCamera& camera) {
  targets_.resize(camera.width, camera.height);
  renderer_.draw(targets_, camera, false);
  settings_.exposure = autoExposure(targets_.hdrLuminance());
}

const ColourScale& SceneView::activeScale() const {
  return settings_.per_element ? settings_.element_scale : settings_.scale;
}

void SceneView::render(const ViewCamera& camera, const std::function<void(Overlay&)>& decorate) {
  using Clock = std::chrono::steady_clock;
  auto start = Clock::now();
  auto lap = [&](double& into) {
    if (!measure_) return;
    context_.api().Finish();
    const auto now = Clock::now();
    into = std::chrono::duration<double>(now - start).count();
    start = now;
  };
  targets_.resize(camera.width, camera.height);
  renderer_.draw(targets_, camera, settings_.per_element);
  lap(times_.scene);
  DisplayScale display;
  display.false_colour = settings_.false_colour || settings_.per_element;
  display.exposure = settings_.exposure;
  display.scale = activeScale();
  composite_.composite(targets_, display);
  lap(times_.composite);
  overlay_.begin(camera.width, camera.height, cameraViewProjection(camera));
  if (settings_.sensors && !sensors_.empty() && !settings_.per_element) {
    drawSensorMarks(overlay_, sensors_, settings_.scale, camera.position, camera.width,
                    camera.height, true);
  }
  legend_shown_ = display.false_colour && settings_.legend;
  if (legend_shown_) {
    const auto notes = settings_.per_element ? settings_.element_notes
                                             : sensorNotes(sensors_, settings_.scale.unit);
    legend_ = legendLayout(activeScale(), notes, camera.width, camera.height);
    drawLegend(overlay_, legend_);
  }
  if (decorate) decorate(overlay_);
  overlay_.flush(targets_);
  lap(times_.overlay);
}

}  // namespace dayflux::viewer
