#pragma once
// The south room the glare tests look into the sun from: a 3 x 2.5 x 4 m grey box (y up), its
// window (glass `glass`) in the z = 4 wall, a roller blind over it (group "blind", tau 0.05, rho
// 0.6, operable), under a clear sky with the sun 30 degrees up in the south.
#include "daylight/pipeline.h"
#include "gl_fixture.h"
#include "scene_builder.h"

namespace dayflux::test {

inline Scene sunnyRoom(double glass = 0.8) {
  SceneBuilder sb;
  const int grey = sb.material(glm::dvec3(0.5));
  sb.boxInside({0, 0, 0}, {3, 2.5, 4}, grey);
  sb.scene().surfaces.erase(sb.scene().surfaces.begin() + 5);  // the z = 4 wall, again with the window
  sb.rectangleWithHole({0, 0, 4}, {0, 2.5, 0}, {3, 0, 0}, 0.36, 0.84, 0.25, 0.75, grey);
  sb.rectangle({0.75, 0.9, 4}, {0, 1.2, 0}, {1.5, 0, 0}, sb.glass(glass), Role::Window, "window");
  Scene scene = sb.build();
  scene.surfaces.back().shade_group = 0;
  scene.shade_groups.push_back({"blind", 0.05, 0.6, true, "test"});
  return scene;
}

// Its solve, the blind open or closed.
inline SolveRequest sunnySolve(bool closed) {
  SolveRequest r;
  r.scene_path = "<sunny room>";
  r.mesh.element_size = 0.25;
  r.solver.hemicube = 128;
  r.backend = testBackend();
  r.daylight.sky = "cie-clear";
  r.daylight.sky_given = true;
  r.daylight.sun_altitude = 30;
  r.daylight.sun_azimuth = 180;
  if (closed) r.shade_states = {{"blind", true}};
  return r;
}

}  // namespace dayflux::test
