#pragma once
// A solve's result as the viewer reads it back (README.md, Results and The viewer): RESULT is a
// --out directory or its mesh.glb. mesh.glb (layout documented in io/mesh_glb.h) gives the mesh
// with luminance and illuminance per vertex and the automatic exposure; summary.json, when
// beside it, the sky and sun (drawn behind the windows) and the scene's path; sensors.csv the
// sensor points and their values, drawn where they are.
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "viewer/display_mesh.h"

namespace dayflux::viewer {

struct SensorValue {
  glm::dvec3 position{0};
  glm::dvec3 direction{0, 1, 0};
  double illuminance = 0;                 // lux
  std::optional<double> daylight_factor;  // %
};

// An equirectangular table of outside luminance (SceneRenderer::setBackground's form).
struct Background {
  std::vector<float> rgb;
  int width = 0, height = 0;
};

struct ResultFiles {
  std::string glb_path;
  std::string directory;  // where summary.json and sensors.csv were looked for
  DisplayMesh mesh;
  VertexValues values;
  double exposure = 1;  // mesh.glb's automatic exposure (display value per cd/m2)
  std::vector<SensorValue> sensors;
  Background background;   // from summary.json's sky; empty without it
  std::string scene_path;  // summary.json "scene", empty if unknown
  std::string sky_description;
};

// Throws InputError naming the file (and line or glTF element) when something is missing or
// malformed. A missing summary.json or sensors.csv is not an error.
ResultFiles loadResult(const std::string& path);

// Reads sensors.csv (README.md, Results).
std::vector<SensorValue> readSensorsCsv(const std::string& path);

}  // namespace dayflux::viewer
