// Exterior surfaces that no window can see are meshed one element per patch: a building's own
// skin sends nothing into its rooms, only reflects onto the rest of the exterior (solved per
// patch). What a window does see keeps the chosen exterior element size.
#include <doctest/doctest.h>

#include <map>

#include "scene/mesh.h"
#include "street_scene.h"

using namespace dayflux;
using test::Street;
using test::street;

namespace {

// Elements and patches of the named surfaces.
std::pair<size_t, size_t> countOf(const Street& s, const Mesh& mesh, const std::string& name) {
  const auto [first, end] = s.surfaces.at(name);
  size_t elements = 0;
  std::map<uint32_t, int> patches;
  for (const Element& e : mesh.elements) {
    if (e.surface >= first && e.surface < end) {
      ++elements;
      ++patches[e.patch];
    }
  }
  return {elements, patches.size()};
}

}  // namespace

TEST_CASE("exterior mesh: surfaces no window sees get one element per patch, the rest the chosen size") {
  const Street s = street();
  const Mesh mesh = buildMesh(s.scene);
  REQUIRE(mesh.exterior_element_size > 0);
  for (const char* unseen : {"south skin", "north skin", "east skin", "roof", "across, back"}) {
    CAPTURE(unseen);
    const auto [elements, patches] = countOf(s, mesh, unseen);
    CHECK(elements > 0);
    CHECK(elements == patches);
  }
  for (const char* seen : {"reveal", "overhang", "ground", "across"}) {
    CAPTURE(seen);
    const auto [elements, patches] = countOf(s, mesh, seen);
    CHECK(elements > patches);
  }
  // The south skin is in the 9 rectangles of its hole's outline: 8, plus the north, east, roof and
  // across-the-street back.
  const auto [first, end] = s.surfaces.at("south skin");
  CHECK(mesh.exterior_surfaces_unseen == (end - first) + 4);

  // A size given by the user is used everywhere.
  MeshOptions given;
  given.exterior_element_size = mesh.exterior_element_size;
  const Mesh uniform = buildMesh(s.scene, given);
  CHECK(uniform.exterior_surfaces_unseen == 0);
  const auto [elements, patches] = countOf(s, uniform, "north skin");
  CHECK(elements > patches);
  CHECK(uniform.count(Role::Exterior) > mesh.count(Role::Exterior));
  // The interior and the window are meshed alike either way.
  CHECK(uniform.count(Role::Interior) == mesh.count(Role::Interior));
  CHECK(uniform.count(Role::Window) == mesh.count(Role::Window));
}

TEST_CASE("exterior mesh: a double-sided exterior surface is seen from either side") {
  Street s = street();
  const auto [first, end] = s.surfaces.at("across, back");
  REQUIRE(end == first + 1);
  // Its back faces the window: as a double-sided material, it is seen.
  Material m = s.scene.materials[size_t(s.scene.surfaces[first].material)];
  m.double_sided = true;
  s.scene.materials.push_back(m);
  s.scene.surfaces[first].material = int(s.scene.materials.size() - 1);
  const Mesh mesh = buildMesh(s.scene);
  const auto [elements, patches] = countOf(s, mesh, "across, back");
  CHECK(elements > patches);
}

TEST_CASE("exterior mesh: a surface only partly in front of a window, its corners and centre behind, is seen") {
  // A fin east of the window, mostly behind the window's outer plane (z = 5): only its tip
  // comes in front of it, and faces the window there.
  test::SceneBuilder sb;
  const int wall = sb.material(glm::dvec3(0.6));
  sb.boxInside({0, 0, 0}, {4, 2.8, 5}, wall);
  sb.rectangle({0.8, 0.84, 5}, {0, 1.4, 0}, {2.4, 0, 0}, sb.glass(0.75), Role::Window);
  // One corner in front of the plane, two well behind: its centroid lies behind.
  Scene scene = sb.build();
  Surface fin;
  fin.name = "fin";
  fin.role = Role::Exterior;
  fin.material = wall;
  // Facing -x, towards the window (x <= 3.2) from x = 3.5; corners z 4.0, 4.0, 5.3.
  fin.triangles.push_back({{{3.5, 0.5, 4.0}, {3.5, 2.5, 4.0}, {3.5, 1.5, 5.3}}});
  if (glm::cross(fin.triangles[0].p[1] - fin.triangles[0].p[0], fin.triangles[0].p[2] - fin.triangles[0].p[0]).x > 0) {
    std::swap(fin.triangles[0].p[1], fin.triangles[0].p[2]);
  }
  scene.surfaces.push_back(fin);
  const Mesh mesh = buildMesh(scene);
  CHECK(mesh.exterior_surfaces_unseen == 0);
  // Turned to face away (+x), nothing sees it.
  std::swap(scene.surfaces.back().triangles[0].p[1], scene.surfaces.back().triangles[0].p[2]);
  CHECK(buildMesh(scene).exterior_surfaces_unseen == 1);
}

TEST_CASE("exterior mesh: what a sensor or camera outside the rooms looks at keeps the exterior size") {
  const Street s = street();
  const Mesh indoors = buildMesh(s.scene, {}, {{{2, 0.8, 2.5}, {0, 1, 0}}, {{2, 1.5, 1}, {0, 0, 1}}});
  const Mesh none = buildMesh(s.scene);
  CHECK(indoors.exterior_surfaces_unseen == none.exterior_surfaces_unseen);  // inside: only through the window
  // In the street, looking back at the facade: the south skin is seen, the rest not.
  const Mesh street_view = buildMesh(s.scene, {}, {{{2, 1.5, 9}, {0, 0, -1}}});
  {
    const auto [elements, patches] = countOf(s, street_view, "south skin");
    CHECK(elements > patches);
  }
  for (const char* unseen : {"north skin", "east skin", "roof"}) {
    CAPTURE(unseen);
    const auto [elements, patches] = countOf(s, street_view, unseen);
    CHECK(elements == patches);
  }
  // Looking away from the facade, it sees none of the skin.
  const Mesh away = buildMesh(s.scene, {}, {{{2, 1.5, 9}, {0, 0, 1}}});
  CHECK(away.exterior_surfaces_unseen == none.exterior_surfaces_unseen);
}
