#pragma once
// The false-colour scale and its legend: the colour of a value is io/images' colourMap at the
// value's position on the scale (FalseColourLayout::scalePosition, linear or log), so a surface,
// a sensor mark and the legend's bar at the same value show the same colour, and the bar's ticks
// and labels are the library's (linearTicks / logTicks, formatTick).
#include <string>
#include <vector>

#include "io/images.h"
#include "viewer/display_mesh.h"
#include "viewer/overlay.h"
#include "viewer/result_files.h"

namespace dayflux::viewer {

struct ColourScale {
  double min = 0, max = 1;
  bool log = false;
  std::string title = "illuminance";
  std::string unit = "lux";

  double position(double value) const;  // 0 at min, 1 at max, clamped
  Rgb8 colour(double value) const { return colourMap(position(value)); }
};

// The automatic illuminance scale: linear from 0 to the first tick (linearTicks' step) at or
// above the area-weighted 98th percentile of the interior's illuminance (of all opaque surfaces
// when there is no interior), so a few sunlit spots do not squash the rest of the room; values
// above show the top colour.
ColourScale illuminanceScale(const DisplayMesh& mesh, const VertexValues& values);
// The next "nice" maximum above (direction > 0) or below the current one: 1, 1.5, 2, 3, 5, 7.5
// times a power of ten. On a log scale whole decades.
ColourScale steppedScale(const ColourScale& scale, int direction);

struct LegendLayout {
  FalseColourLayout bar;  // bar_x/y/width/height in frame pixels; its top row is the maximum
  int x = 0, y = 0, width = 0, height = 0;  // the panel
  std::string title;      // e.g. "illuminance, lux"
  std::vector<std::string> tick_labels;  // per bar.ticks
  std::vector<std::string> notes;        // statistics and remarks under the bar
  Rgb8 rowColour(int y) const;           // the bar's colour in frame row y
};

// The legend at the right-hand side of a width x height frame.
LegendLayout legendLayout(const ColourScale& scale, const std::vector<std::string>& notes,
                          int width, int height);
void drawLegend(Overlay& overlay, const LegendLayout& legend);

// "sensors: 384 points", "min 12  mean 345  max 2 345", "U0 = min/mean 0.04": the statistics
// of the sensor values, as the solver's legends write them (formatStatistic).
std::vector<std::string> sensorNotes(const std::vector<SensorValue>& sensors, const std::string& unit);

}  // namespace dayflux::viewer
