#pragma once
// A south room with its building's skin and a street (scene_builder.h): the exterior surfaces a
// window sees (reveal, overhang, ground, the building across) and those none does (the skin, the
// roof, the back of the building across), each named.
#include <map>
#include <string>

#include "scene_builder.h"

namespace dayflux::test {

struct Street {
  Scene scene;
  std::map<std::string, std::pair<size_t, size_t>> surfaces;  // name -> [first, end) of its surfaces
};

// A 4 x 2.8 x 5 m room (y up) with a south window (z = 5, facing the room), its walls' outer
// skin 0.2 m out, the window's reveals, an overhang, the ground, a building across the street
// facing the window and the back of another facing away.
inline Street street() {
  SceneBuilder sb;
  Street s;
  auto add = [&](const std::string& name, auto&& build) {
    const size_t first = sb.scene().surfaces.size();
    build();
    s.surfaces[name] = {first, sb.scene().surfaces.size()};
  };
  const int wall = sb.material(glm::dvec3(0.6));
  add("room", [&] {
    sb.boxInside({0, 0, 0}, {4, 2.8, 5}, wall);
    sb.scene().surfaces.erase(sb.scene().surfaces.begin() + 5);  // the z = 5 wall, again with the window
    sb.rectangleWithHole({0, 0, 5}, {0, 2.8, 0}, {4, 0, 0}, 0.3, 0.8, 0.2, 0.8, wall);
  });
  add("window", [&] { sb.rectangle({0.8, 0.84, 5}, {0, 1.4, 0}, {2.4, 0, 0}, sb.glass(0.75), Role::Window); });
  // The skin: outward-facing faces of the walls, the south one with the window's hole.
  add("south skin", [&] {
    sb.rectangleWithHole({-0.2, -0.2, 5.2}, {4.4, 0, 0}, {0, 3.2, 0}, 0.2 / 4.4 + 0.8 / 4.4, 3.4 / 4.4, 1.04 / 3.2,
                         2.44 / 3.2, wall, Role::Exterior);
  });
  add("north skin", [&] { sb.rectangle({-0.2, -0.2, -0.2}, {0, 3.2, 0}, {4.4, 0, 0}, wall, Role::Exterior); });
  add("east skin", [&] { sb.rectangle({4.2, -0.2, -0.2}, {0, 3.2, 0}, {0, 0, 5.4}, wall, Role::Exterior); });
  add("roof", [&] { sb.rectangle({-0.2, 3.0, -0.2}, {0, 0, 5.4}, {4.4, 0, 0}, wall, Role::Exterior); });
  add("reveal", [&] { sb.rectangle({0.8, 0.84, 5}, {0, 1.4, 0}, {0, 0, 0.2}, wall, Role::Exterior); });
  add("overhang", [&] { sb.rectangle({0.5, 2.6, 5.2}, {3.0, 0, 0}, {0, 0, 1.0}, wall, Role::Exterior); });
  add("ground", [&] { sb.rectangle({-20, -0.2, -20}, {0, 0, 50}, {44, 0, 0}, sb.material(glm::dvec3(0.2)), Role::Exterior); });
  add("across", [&] { sb.rectangle({-6, -0.2, 14}, {0, 8, 0}, {16, 0, 0}, wall, Role::Exterior); });
  add("across, back", [&] { sb.rectangle({-6, -0.2, 16}, {16, 0, 0}, {0, 8, 0}, wall, Role::Exterior); });
  s.scene = sb.build();
  return s;
}

}  // namespace dayflux::test
