#include "io/scene_glb.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include <tiny_gltf.h>

#include "core/error.h"

namespace dayflux {

namespace {

using tinygltf::Value;

Value text(const std::string& s) { return Value(s); }

Value list(const std::vector<std::string>& items) {
  Value::Array a;
  for (const auto& s : items) a.push_back(text(s));
  return Value(a);
}

int addMaterial(tinygltf::Model& m, const Material& mat) {
  tinygltf::Material g;
  g.name = mat.name;
  g.pbrMetallicRoughness.baseColorFactor = {mat.reflectance.x, mat.reflectance.y, mat.reflectance.z, 1.0};
  g.pbrMetallicRoughness.metallicFactor = 0;
  g.pbrMetallicRoughness.roughnessFactor = 1;
  g.doubleSided = mat.double_sided;
  if (mat.glazed) {
    Value::Object t{{"transmissionFactor", Value(mat.glazing.normal_transmittance)}};
    g.extensions["KHR_materials_transmission"] = Value(t);
    g.extensions["KHR_materials_ior"] = Value(Value::Object{{"ior", Value(mat.glazing.ior)}});
    g.pbrMetallicRoughness.baseColorFactor = {mat.glazing.tint.x, mat.glazing.tint.y, mat.glazing.tint.z, 1.0};
  }
  const double peak = std::max({mat.luminance.x, mat.luminance.y, mat.luminance.z});
  if (peak > 0) {
    g.emissiveFactor = {mat.luminance.x / peak, mat.luminance.y / peak, mat.luminance.z / peak};
    g.extensions["KHR_materials_emissive_strength"] = Value(Value::Object{{"emissiveStrength", Value(peak)}});
  }
  m.materials.push_back(g);
  return int(m.materials.size() - 1);
}

// Appends `bytes` as a buffer view (4-byte aligned) of buffer 0; returns its index.
int addView(tinygltf::Model& m, const void* bytes, size_t n, int target) {
  auto& data = m.buffers[0].data;
  while (data.size() % 4) data.push_back(0);
  tinygltf::BufferView v;
  v.buffer = 0;
  v.byteOffset = data.size();
  v.byteLength = n;
  v.target = target;
  const auto* p = static_cast<const unsigned char*>(bytes);
  data.insert(data.end(), p, p + n);
  m.bufferViews.push_back(v);
  return int(m.bufferViews.size() - 1);
}

int addMesh(tinygltf::Model& m, const Surface& s, int material) {
  std::vector<float> positions;
  std::vector<double> lo(3, INFINITY), hi(3, -INFINITY);
  for (const Triangle& t : s.triangles) {
    for (const auto& p : t.p) {
      for (int k = 0; k < 3; ++k) {
        positions.push_back(float(p[k]));
        lo[size_t(k)] = std::min(lo[size_t(k)], double(float(p[k])));
        hi[size_t(k)] = std::max(hi[size_t(k)], double(float(p[k])));
      }
    }
  }
  tinygltf::Accessor a;
  a.bufferView = addView(m, positions.data(), positions.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER);
  a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  a.type = TINYGLTF_TYPE_VEC3;
  a.count = positions.size() / 3;
  a.minValues = lo;
  a.maxValues = hi;
  m.accessors.push_back(a);
  tinygltf::Primitive prim;
  prim.attributes["POSITION"] = int(m.accessors.size() - 1);
  prim.material = material;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh mesh;
  mesh.name = s.node.empty() ? s.name : s.node;
  mesh.primitives.push_back(prim);
  m.meshes.push_back(mesh);
  return int(m.meshes.size() - 1);
}

// A glTF camera looks along its node's -Z with +Y up.
std::vector<double> cameraMatrix(const Camera& c) {
  const glm::dvec3 back = -glm::normalize(c.direction);
  glm::dvec3 right = glm::cross(c.up, back);
  if (glm::length(right) < 1e-9) right = glm::cross(glm::dvec3(0, 0, 1), back);
  right = glm::normalize(right);
  const glm::dvec3 up = glm::cross(back, right);
  return {right.x, right.y, right.z, 0, up.x, up.y, up.z, 0, back.x, back.y, back.z, 0,
          c.position.x, c.position.y, c.position.z, 1};
}

Value metadata(const Scene& scene, const std::vector<std::string>& report) {
  Value::Object d;
  d["source"] = text(scene.file);
  d["format"] = text(scene.format);
  d["check"] = list(report);
  d["warnings"] = list(scene.warnings);
  Value::Array grids;
  for (const SensorGrid& g : scene.sensor_grids) {
    grids.push_back(Value(Value::Object{{"identifier", text(g.identifier)},
                                        {"sensors", Value(int(g.positions.size()))}}));
  }
  d["sensor_grids"] = Value(grids);
  Value::Array groups;
  for (const DynamicGroup& g : scene.dynamic_groups) {
    std::vector<std::string> states;
    for (const DynamicState& s : g.states) states.push_back(s.name);
    groups.push_back(Value(Value::Object{{"identifier", text(g.identifier)}, {"states", list(states)},
                                         {"surfaces", Value(int(g.surfaces.size()))}}));
  }
  d["dynamic_groups"] = Value(groups);
  return Value(Value::Object{{"dayflux", Value(d)}});
}

}  // namespace

std::string sceneGlb(const Scene& scene, const std::vector<std::string>& report) {
  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = std::string("dayflux ") + DAYFLUX_VERSION + " convert";
  m.asset.extras = metadata(scene, report);
  m.buffers.emplace_back();
  std::vector<int> material_index(scene.materials.size(), -1);
  tinygltf::Scene root;
  for (const Surface& s : scene.surfaces) {
    if (s.triangles.empty()) continue;
    int& mi = material_index[size_t(s.material)];
    if (mi < 0) mi = addMaterial(m, scene.materials[size_t(s.material)]);
    tinygltf::Node node;
    node.name = s.node.empty() ? s.name : s.node;
    node.mesh = addMesh(m, s, mi);
    Value::Object dayflux{{"role", text(roleName(s.role))}, {"source", text(s.name)}};
    if (s.shade_group >= 0) {
      const ShadeGroup& g = scene.shade_groups[size_t(s.shade_group)];
      if (g.diffusing()) {
        dayflux["shade"] = Value(Value::Object{{"group", text(g.identifier)},
                                               {"transmittance", Value(g.transmittance)},
                                               {"reflectance", Value(g.reflectance)},
                                               {"operable", Value(g.operable)}});
      } else {
        int& closed = material_index[size_t(g.closed_glazing)];
        if (closed < 0) closed = addMaterial(m, scene.materials[size_t(g.closed_glazing)]);
        dayflux["shade"] = Value(Value::Object{
            {"group", text(g.identifier)}, {"closed_glazing", Value(closed)}, {"operable", Value(g.operable)}});
      }
    }
    node.extras = Value(Value::Object{{"dayflux", Value(dayflux)}});
    m.nodes.push_back(node);
    root.nodes.push_back(int(m.nodes.size() - 1));
  }
  for (const Camera& c : scene.cameras) {
    tinygltf::Camera cam;
    // Debian's tinygltf writes zfar even when it is 0 ("infinite"), which glTF forbids: a far
    // plane past every point of the scene seen from this camera draws all of it.
    double reach = 1.0;
    for (const Surface& s : scene.surfaces) {
      for (const Triangle& t : s.triangles) {
        for (const glm::dvec3& p : t.p) reach = std::max(reach, glm::length(p - c.position));
      }
    }
    cam.type = "perspective";
    cam.name = c.name;
    cam.perspective.yfov = c.yfov_degrees * M_PI / 180;
    cam.perspective.aspectRatio = c.aspect;
    cam.perspective.znear = 0.01;
    cam.perspective.zfar = 2 * reach;
    m.cameras.push_back(cam);
    tinygltf::Node node;
    node.name = c.name;
    node.camera = int(m.cameras.size() - 1);
    node.matrix = cameraMatrix(c);
    m.nodes.push_back(node);
    root.nodes.push_back(int(m.nodes.size() - 1));
  }
  for (const char* ext : {"KHR_materials_transmission", "KHR_materials_ior", "KHR_materials_emissive_strength"}) {
    m.extensionsUsed.push_back(ext);
  }
  m.scenes.push_back(root);
  m.defaultScene = 0;
  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&m, out, false, true)) throw InternalError("writing the glTF binary failed");
  return out.str();
}

}  // namespace dayflux
