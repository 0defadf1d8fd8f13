// glTF 2.0 to the scene model (docs/scene-conventions.md; errors as README.md's note on bad input
// says). This file assembles the scene: which role each primitive gets, primitives to surfaces,
// cameras. Each other concept has its own pair: gltf_container (file, GLB, tinygltf), gltf_nodes
// (hierarchy, transforms), gltf_accessors (vertex data), gltf_materials, gltf_extras (role tags),
// gltf_diagnostics.
//
// tinygltf 2.7 parses the JSON and fetches buffers; everything it hands back is re-validated
// by these files, because it checks little of what it parses (accessor and buffer view ranges,
// index ranges, array lengths, node references) and has a few holes of its own that a malformed
// file can reach (see gltf_container.cpp). Decisions of our own (those an author meets are in
// docs/scene-conventions.md):
//
//  - Which nodes: the `scene` property's scene; without one, scenes[0] (with a warning when there
//    are several); without any scene, every root node (with a warning). A node is instanced once
//    even if several listed nodes reach it, always with its full parent chain applied.
//  - The node graph must be a forest: a node with two parents, a cycle or more than kMaxDepth
//    levels is an InputError (glTF requires strict trees; accepting a DAG would let a small file
//    expand exponentially).
//  - Only what the scene reaches is read and validated: meshes, accessors, materials and
//    textures that no instanced node uses are not looked at. Scene::materials therefore holds
//    the used materials in order of first use, synthesised ones (the default grey, default-glass
//    variants) among them; it is not indexed like the glTF's materials array.
//  - A `window` whose material has no KHR_materials_transmission gets a copy of the material
//    with the default glazing of daylight/glazing.h (Tn 0.88, ior 1.5, neutral tint) and a
//    warning: the role states the intent, and the file most likely comes from a modeller that
//    cannot write the extension.
//  - transmissionFactor above what a pane of that ior can transmit (2n / (n^2 + 1), e.g. 0.923
//    for n = 1.5; Blender writes 1 for clear glass) is lowered to that maximum with a warning.
//  - Reflectance >= 1 becomes 0.99 with a warning, issued only when a surface with an opaque role
//    uses the material (for glass the base colour is a tint, and white glass is normal).
//  - An emissiveTexture multiplies the emission by its mean like a base colour texture does;
//    transmissionTexture is ignored with a warning.
//  - Node roles apply to the node's own mesh only, not to its children (docs/scene-conventions.md,
//    Roles).
//  - Warnings are one line each, without the file name (Scene::file carries it).
//  - LoadOptions::max_triangles bounds the work a file causes, not only the triangles kept: the
//    POSITION accessors read (3 x max_triangles vertices in all, each accessor read once however
//    many primitives share it) and the triangles instanced, degenerate ones included (a file of
//    a few hundred bytes could otherwise ask for gigabytes of zeros or hours of transforms).
#include "scene/gltf_loader.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scene/gltf_accessors.h"
#include "scene/gltf_container.h"
#include "scene/gltf_diagnostics.h"
#include "scene/gltf_extras.h"
#include "scene/gltf_materials.h"
#include "scene/gltf_nodes.h"

namespace dayflux {

namespace gltf {

namespace {

// Triangles smaller than this (m^2, after the node transforms) carry no light and make normals
// meaningless.
constexpr double kMinTriangleArea = 1e-12;

// A primitive's triangles as vertex indices into its positions, before any node transform:
// read once per primitive however many nodes instance the mesh.
struct LocalPrimitive {
  bool usable = false;  // false: skipped, already warned about
  int position_accessor = -1;
  const std::vector<glm::dvec3>* positions = nullptr;  // in Loader::positions_
  std::vector<std::array<uint32_t, 3>> triangles;
};

class Loader {
 public:
  Loader(const std::string& path, const LoadOptions& options)
      : options_(options),
        diag_(path, scene_.warnings),
        model_(file_.model),
        accessors_(model_, diag_, options.max_triangles),
        materials_(file_, diag_, scene_.materials) {}

  Scene load();

 private:
  const LocalPrimitive& localPrimitive(int mesh, int primitive);
  void addMeshInstance(int node, const glm::dmat4& world);
  void addCamera(int node, const glm::dmat4& world);
  int shadeGroupOf(const ShadeGroup& shade, const Surface& surface);

  const LoadOptions options_;
  Scene scene_;
  Diagnostics diag_;  // reports into scene_.warnings
  GltfFile file_;
  const tinygltf::Model& model_;  // file_.model
  AccessorReader accessors_;
  MaterialTable materials_;  // fills scene_.materials

  std::map<std::pair<int, int>, LocalPrimitive> local_;
  // POSITION data by accessor, read once however many primitives share the accessor. What a
  // file makes the loader do must stay within LoadOptions::max_triangles however small the file:
  // an accessor without a bufferView is zeros of any count (up to the per-accessor limit) for a
  // few bytes of JSON, and primitives and nodes cost a few bytes each. So the positions read are
  // limited in all (positions_read_), and every instance's triangles, degenerate ones included,
  // count against the limit before they are transformed (instanced_triangles_, which also counts
  // one for each primitive instance without triangles).
  std::map<int, std::vector<glm::dvec3>> positions_;
  size_t positions_read_ = 0;
  size_t instanced_triangles_ = 0;
  size_t surfaces_without_material_ = 0;
  std::string first_surface_without_material_;
  bool warned_skin_ = false;
  size_t skipped_primitives_ = 0;
};

const LocalPrimitive& Loader::localPrimitive(int mesh, int primitive) {
  const auto key = std::make_pair(mesh, primitive);
  auto found = local_.find(key);
  if (found != local_.end()) return found->second;
  LocalPrimitive& lp = local_[key];

  const tinygltf::Mesh& m = model_.meshes[size_t(mesh)];
  const tinygltf::Primitive& prim = m.primitives[size_t(primitive)];
  const std::string element =
      indexed("meshes", size_t(mesh)) + "." + indexed("primitives", size_t(primitive));
  const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
  if (mode < TINYGLTF_MODE_TRIANGLES || mode > TINYGLTF_MODE_TRIANGLE_FAN) {
    static const char* const kNames[] = {"points", "lines", "line loop", "line strip"};
    diag_.warn(element + ": mode " + std::to_string(mode) +
               (mode >= 0 && mode < 4 ? std::string(" (") + kNames[mode] + ") is not triangles"
                                      : std::string(" is not a glTF primitive mode")) +
               "; skipped");
    ++skipped_primitives_;
    return lp;
  }
  const auto pos_it = prim.attributes.find("POSITION");
  if (pos_it == prim.attributes.end()) {
    diag_.warn(element + ": no POSITION attribute; skipped");
    ++skipped_primitives_;
    return lp;
  }
  const int pa = pos_it->second;
  if (pa < 0 || size_t(pa) >= model_.accessors.size()) {
    diag_.fail(element + ".attributes.POSITION",
               doesNotExist("accessor", pa, model_.accessors.size(), "accessors"));
  }
  lp.position_accessor = pa;
  auto cached = positions_.find(pa);
  if (cached == positions_.end()) {
    const std::string who =
        indexed("accessors", size_t(pa)) + " (POSITION of " + element + ")";
    // An accessor over the per-accessor limit is refused by AccessorReader with its own message.
    // positions_read_ never exceeds the limit, so the sum cannot overflow.
    const size_t limit = 3 * options_.max_triangles + 2;
    const size_t count = model_.accessors[size_t(pa)].count;
    if (count <= limit && positions_read_ + count > limit) {
      diag_.fail(who, "the POSITION accessors hold more than " + std::to_string(limit) +
                          " vertices in all (3 x LoadOptions::max_triangles)");
    }
    cached = positions_.emplace(pa, accessors_.positions(pa, who)).first;
    positions_read_ += cached->second.size();
  }
  lp.positions = &cached->second;
  if (lp.positions->size() > std::numeric_limits<uint32_t>::max()) {
    diag_.fail(element, "more than 2^32 - 1 vertices");
  }

  std::vector<uint32_t> indices;
  const bool indexed_prim = prim.indices >= 0;
  if (prim.indices < -1 || (indexed_prim && size_t(prim.indices) >= model_.accessors.size())) {
    diag_.fail(element + ".indices",
               doesNotExist("accessor", prim.indices, model_.accessors.size(), "accessors"));
  }
  if (indexed_prim) {
    const std::string who =
        indexed("accessors", size_t(prim.indices)) + " (indices of " + element + ")";
    indices = accessors_.indices(prim.indices, who);
    for (size_t i = 0; i < indices.size(); ++i) {
      if (indices[i] >= lp.positions->size()) {
        diag_.fail(who, "index " + std::to_string(indices[i]) + " at element " + std::to_string(i) +
                            " is out of range (POSITION has " +
                            std::to_string(lp.positions->size()) + " vertices)");
      }
    }
  }
  const size_t n = indexed_prim ? indices.size() : lp.positions->size();
  auto vertex = [&](size_t i) { return indexed_prim ? indices[i] : uint32_t(i); };

  size_t triangles = 0;
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    triangles = n / 3;
    if (n % 3 != 0) {
      diag_.warn(element + ": " + std::to_string(n) + (indexed_prim ? " indices" : " vertices") +
                 " is not a multiple of 3; the last " + std::to_string(n % 3) + " ignored");
    }
  } else {
    triangles = n >= 3 ? n - 2 : 0;
  }
  if (triangles > options_.max_triangles) {
    diag_.fail(element, std::to_string(triangles) + " triangles exceed the limit of " +
                            std::to_string(options_.max_triangles) +
                            " (LoadOptions::max_triangles)");
  }
  lp.triangles.reserve(triangles);
  for (size_t t = 0; t < triangles; ++t) {
    if (mode == TINYGLTF_MODE_TRIANGLES) {
      lp.triangles.push_back({vertex(3 * t), vertex(3 * t + 1), vertex(3 * t + 2)});
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      // glTF: triangle i is (v_i, v_{i+1+i%2}, v_{i+2-i%2}), keeping every other one CCW.
      const size_t odd = t % 2;
      lp.triangles.push_back({vertex(t), vertex(t + 1 + odd), vertex(t + 2 - odd)});
    } else {
      // glTF: triangle i is (v_{i+1}, v_{i+2}, v_0).
      lp.triangles.push_back({vertex(t + 1), vertex(t + 2), vertex(0)});
    }
  }
  if (!prim.targets.empty()) {
    const bool weighted =
        std::any_of(m.weights.begin(), m.weights.end(), [](double w) { return w != 0.0; });
    if (weighted) diag_.warn(element + ": morph targets ignored (the base shape is used)");
  }
  lp.usable = true;
  return lp;
}

void Loader::addMeshInstance(int node_index, const glm::dmat4& world) {
  const tinygltf::Node& node = model_.nodes[size_t(node_index)];
  const std::string node_element = indexed("nodes", size_t(node_index));
  if (node.mesh == -1) return;
  if (node.mesh < 0 || size_t(node.mesh) >= model_.meshes.size()) {
    diag_.fail(node_element + ".mesh",
               doesNotExist("mesh", node.mesh, model_.meshes.size(), "meshes"));
  }
  if (node.skin >= 0 && !warned_skin_) {
    warned_skin_ = true;
    diag_.warn(node_element +
               ": skins ignored (skinned meshes are placed by their node transform)");
  }
  const tinygltf::Mesh& mesh = model_.meshes[size_t(node.mesh)];
  const std::optional<Role> node_role = roleFrom(node.extras, node_element, diag_);
  const std::optional<Role> mesh_role =
      roleFrom(mesh.extras, indexed("meshes", size_t(node.mesh)), diag_);
  const std::optional<ShadeGroup> shade = shadeFrom(node.extras, node_element, diag_);

  const glm::dmat3 linear(world);
  const glm::dvec3 translation(world[3]);
  // glTF: a transform with negative determinant mirrors the mesh, and the front stays the side
  // from which the transformed triangle appears counter-clockwise, so the order is reversed.
  const bool mirrored = glm::determinant(linear) < 0.0;

  for (size_t k = 0; k < mesh.primitives.size(); ++k) {
    const LocalPrimitive& lp = localPrimitive(node.mesh, int(k));
    // Counted before the work: each triangle, degenerate or not, and each primitive instance
    // without triangles as one (nodes x primitives would otherwise be free).
    const size_t work = lp.usable ? std::max<size_t>(1, lp.triangles.size()) : 1;
    if (work > options_.max_triangles - instanced_triangles_) {
      const bool padded = instanced_triangles_ > scene_.triangleCount();
      diag_.fail("", "the scene has more than " + std::to_string(options_.max_triangles) +
                         " triangles" +
                         (padded ? " (counting degenerate ones, and one for each primitive "
                                   "instance without triangles)"
                                 : "") +
                         " (LoadOptions::max_triangles)");
    }
    instanced_triangles_ += work;
    if (!lp.usable) continue;
    const tinygltf::Primitive& prim = mesh.primitives[k];
    const std::string prim_element =
        indexed("meshes", size_t(node.mesh)) + "." + indexed("primitives", k);

    Surface surface;
    surface.node = node.name;  // what --materials "object" patterns match
    surface.name =
        (node.name.empty() ? "node " + std::to_string(node_index) : "node " + inQuotes(node.name)) +
        (mesh.name.empty() ? " mesh " + std::to_string(node.mesh)
                           : " mesh " + inQuotes(mesh.name)) +
        " primitive " + std::to_string(k);
    int material = -1;
    if (prim.material == -1) {
      material = materials_.defaultMaterial();
      if (surfaces_without_material_++ == 0) first_surface_without_material_ = surface.name;
    } else {
      material = materials_.sceneMaterial(prim.material, prim_element);
    }
    // Roles precedence: the node's, the mesh's, the material's, then what the material implies.
    const std::optional<Role> material_role = scene_.materials[size_t(material)].role;
    const bool glazed = scene_.materials[size_t(material)].glazed;
    surface.role = node_role       ? *node_role
                   : mesh_role     ? *mesh_role
                   : material_role ? *material_role
                   : glazed        ? Role::Window
                                   : Role::Interior;
    surface.material = materials_.forRole(material, surface.role, surface.name);
    if (shade) surface.shade_group = shadeGroupOf(*shade, surface);

    // Only the vertices the triangles use are transformed (an accessor may hold many more), each
    // once per triangle that uses it: the work is bounded by the triangles counted above.
    const std::vector<glm::dvec3>& p = *lp.positions;
    auto transformed = [&](uint32_t i) {
      const glm::dvec3 q = linear * p[i] + translation;
      if (!finite(q)) {
        diag_.fail(indexed("accessors", size_t(lp.position_accessor)) + " (POSITION of " +
                       prim_element + ")",
                   "position " + std::to_string(i) + " is not finite after the transform of " +
                       node_element + " " + formatVec(q));
      }
      return q;
    };
    surface.triangles.reserve(lp.triangles.size());
    for (const auto& t : lp.triangles) {
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
        ++scene_.degenerate_triangles;
        continue;
      }
      Triangle tri{{transformed(t[0]), transformed(t[1]), transformed(t[2])}};
      const double area = 0.5 * glm::length(glm::cross(tri.p[1] - tri.p[0], tri.p[2] - tri.p[0]));
      if (!(area >= kMinTriangleArea)) {
        ++scene_.degenerate_triangles;
        continue;
      }
      if (mirrored) std::swap(tri.p[1], tri.p[2]);
      surface.triangles.push_back(tri);
    }
    if (surface.triangles.empty()) continue;
    scene_.surfaces.push_back(std::move(surface));
    if (scene_.triangleCount() > options_.max_triangles) {
      diag_.fail("", "the scene has more than " + std::to_string(options_.max_triangles) +
                         " triangles (LoadOptions::max_triangles)");
    }
  }
}

// The shade group a window node's extras put it under; nodes naming one group must agree on it.
int Loader::shadeGroupOf(const ShadeGroup& shade_in, const Surface& surface) {
  if (!isTransition(surface.role)) {
    diag_.fail(shade_in.defined_by, "a shade on " + surface.name + ", which is not a window or opening");
  }
  ShadeGroup shade = shade_in;
  if (!shade.diffusing()) {
    const std::string element = shade.defined_by + ".closed_glazing";
    if (size_t(shade.closed_glazing) >= model_.materials.size()) diag_.fail(element, "no such material");
    shade.closed_glazing = materials_.sceneMaterial(shade.closed_glazing, element);
    if (!scene_.materials[size_t(shade.closed_glazing)].glazed) diag_.fail(element, "the material is not glazing");
  }
  const int g = scene_.shadeGroupIndex(shade);
  if (g < 0) {
    diag_.fail(shade.defined_by, "shade group " + inQuotes(shade.identifier) +
                                     " is defined with other optics by another node");
  }
  return g;
}

void Loader::addCamera(int node_index, const glm::dmat4& world) {
  const tinygltf::Node& node = model_.nodes[size_t(node_index)];
  const std::string element = indexed("nodes", size_t(node_index));
  if (node.camera == -1) return;
  if (node.camera < 0 || size_t(node.camera) >= model_.cameras.size()) {
    diag_.fail(element + ".camera",
               doesNotExist("camera", node.camera, model_.cameras.size(), "cameras"));
  }
  const tinygltf::Camera& cam = model_.cameras[size_t(node.camera)];
  const std::string cam_element = indexed("cameras", size_t(node.camera));
  if (cam.type != "perspective") {
    diag_.warn(element + ": " + cam.type + " camera " + cam_element +
               " skipped (only perspective cameras are used)");
    return;
  }
  const double yfov = cam.perspective.yfov;
  if (!(yfov > 0.0 && yfov < std::numbers::pi)) {
    diag_.warn(element + ": " + cam_element + " skipped: yfov " + formatNumber(yfov) +
               " is not within (0, pi) radians");
    return;
  }
  double aspect = cam.perspective.aspectRatio;
  if (aspect == 0.0) {  // absent: tinygltf leaves 0
    aspect = Camera{}.aspect;
  } else if (!(std::isfinite(aspect) && aspect > 0.0)) {
    diag_.warn(element + ": " + cam_element + ": aspectRatio " + formatNumber(aspect) +
               " is not positive; using " + formatNumber(Camera{}.aspect));
    aspect = Camera{}.aspect;
  }
  const glm::dmat3 linear(world);
  glm::dvec3 direction = linear * glm::dvec3(0, 0, -1);
  glm::dvec3 up = linear * glm::dvec3(0, 1, 0);
  const double dl = glm::length(direction);
  if (dl > 1e-12) direction /= dl;
  // A sheared or non-uniformly scaled node leaves up slanted: make it perpendicular to the view.
  up -= glm::dot(up, direction) * direction;
  const double ul = glm::length(up);
  if (ul > 1e-12) up /= ul;
  const glm::dvec3 position(world[3]);
  if (!(dl > 1e-12 && ul > 1e-12) || !finite(direction) || !finite(up) || !finite(position)) {
    diag_.warn(element + ": " + cam_element + " skipped: the node transform is degenerate");
    return;
  }
  Camera c;
  c.name = !node.name.empty()  ? printable(node.name)
           : !cam.name.empty() ? printable(cam.name)
                               : cam_element;
  c.position = position;
  c.direction = direction;
  c.up = up;
  c.yfov_degrees = yfov * 180.0 / std::numbers::pi;
  c.aspect = aspect;
  scene_.cameras.push_back(c);
}

Scene Loader::load() {
  scene_.file = diag_.path();
  readGltfFile(diag_, file_);
  const NodeForest nodes(model_, diag_);
  nodes.traverse(nodes.sceneRoots(), [&](int node, const glm::dmat4& world) {
    // Checked here too, so that a node without a mesh cannot carry a bad role unnoticed.
    roleFrom(model_.nodes[size_t(node)].extras, indexed("nodes", size_t(node)), diag_);
    addMeshInstance(node, world);
    addCamera(node, world);
  });

  if (surfaces_without_material_ > 0) {
    diag_.warn(std::to_string(surfaces_without_material_) +
               (surfaces_without_material_ == 1 ? " surface has" : " surfaces have") +
               " no material (first: " + first_surface_without_material_ +
               "); using grey, reflectance 0.5");
  }
  if (scene_.degenerate_triangles > 0) {
    diag_.warn(std::to_string(scene_.degenerate_triangles) +
               " degenerate triangles (area below 1e-12 m2 or a repeated vertex) skipped");
  }
  if (scene_.surfaces.empty()) {
    std::string why;
    if (scene_.degenerate_triangles > 0 || skipped_primitives_ > 0) {
      std::string skipped;
      if (scene_.degenerate_triangles > 0) {
        skipped = std::to_string(scene_.degenerate_triangles) + " degenerate triangles";
      }
      if (skipped_primitives_ > 0) {
        skipped += (skipped.empty() ? "" : ", ") + std::to_string(skipped_primitives_) +
                   " primitives without triangles";
      }
      why = " (skipped: " + skipped + ")";
    } else if (model_.nodes.empty() && !model_.meshes.empty()) {
      why = " (it has meshes but no nodes placing them)";
    }
    diag_.fail("", "the scene has no triangles" + why);
  }
  return std::move(scene_);
}

}  // namespace

}  // namespace gltf

Scene loadGltf(const std::string& path, const LoadOptions& options) {
  return gltf::Loader(path, options).load();
}

}  // namespace dayflux
