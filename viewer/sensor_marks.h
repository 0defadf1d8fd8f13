#pragma once
// The sensor points drawn where they are: a square in the colour of the value on the current
// false-colour scale (the legend's colour), and its value in lux beside it for the nearer
// points, as many as fit without overlapping. Hidden behind surfaces like the scene.
#include <vector>

#include <glm/glm.hpp>

#include "viewer/legend.h"
#include "viewer/overlay.h"
#include "viewer/result_files.h"

namespace dayflux::viewer {

inline constexpr float kSensorMarkSize = 9;  // pixels, the coloured square

void drawSensorMarks(Overlay& overlay, const std::vector<SensorValue>& sensors,
                     const ColourScale& scale, const glm::dvec3& eye, int width, int height,
                     bool labels);

}  // namespace dayflux::viewer
