#include "scene_builder.h"

namespace dayflux::test {

SceneBuilder::SceneBuilder() { scene_.file = "<test scene>"; }

int SceneBuilder::material(const glm::dvec3& reflectance, const glm::dvec3& luminance,
                           bool double_sided) {
  Material m;
  m.name = "m" + std::to_string(scene_.materials.size());
  m.reflectance = reflectance;
  m.luminance = luminance;
  m.double_sided = double_sided;
  scene_.materials.push_back(m);
  return int(scene_.materials.size() - 1);
}

int SceneBuilder::glass(double normal_transmittance, double ior) {
  Material m;
  m.name = "glass" + std::to_string(scene_.materials.size());
  m.reflectance = glm::dvec3(0);
  m.glazed = true;
  m.glazing.normal_transmittance = normal_transmittance;
  m.glazing.ior = ior;
  scene_.materials.push_back(m);
  return int(scene_.materials.size() - 1);
}

SceneBuilder& SceneBuilder::rectangle(const glm::dvec3& o, const glm::dvec3& u,
                                      const glm::dvec3& v, int material, Role role,
                                      const std::string& name) {
  Surface s;
  s.name = name.empty() ? "rectangle " + std::to_string(scene_.surfaces.size()) : name;
  s.role = role;
  s.material = material;
  s.triangles.push_back({{o, o + u, o + u + v}});
  s.triangles.push_back({{o, o + u + v, o + v}});
  scene_.surfaces.push_back(s);
  return *this;
}

SceneBuilder& SceneBuilder::rectangleWithHole(const glm::dvec3& origin, const glm::dvec3& u,
                                              const glm::dvec3& v, double a0, double a1,
                                              double b0, double b1, int material, Role role) {
  const double as[] = {0, a0, a1, 1}, bs[] = {0, b0, b1, 1};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (i == 1 && j == 1) continue;
      if (as[i + 1] <= as[i] || bs[j + 1] <= bs[j]) continue;
      rectangle(origin + u * as[i] + v * bs[j], u * (as[i + 1] - as[i]), v * (bs[j + 1] - bs[j]),
                material, role);
    }
  }
  return *this;
}

SceneBuilder& SceneBuilder::boxInside(const glm::dvec3& lo, const glm::dvec3& hi, int material,
                                      Role role) {
  const glm::dvec3 d = hi - lo;
  const glm::dvec3 X(d.x, 0, 0), Y(0, d.y, 0), Z(0, 0, d.z);
  rectangle(lo, Z, X, material, role, "floor");                    // y = lo, faces +y
  rectangle(lo + Y, X, Z, material, role, "ceiling");              // y = hi, faces -y
  rectangle(lo, Y, Z, material, role, "wall x-");                  // x = lo, faces +x
  rectangle(lo + X, Z, Y, material, role, "wall x+");              // x = hi, faces -x
  rectangle(lo, X, Y, material, role, "wall z-");                  // z = lo, faces +z
  rectangle(lo + Z, Y, X, material, role, "wall z+");              // z = hi, faces -z
  return *this;
}

}  // namespace dayflux::test
