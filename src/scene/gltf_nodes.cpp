// The node hierarchy (see gltf_nodes.h).
#include "scene/gltf_nodes.h"

#include <cmath>
#include <cstddef>
#include <string>

namespace dayflux::gltf {

namespace {

// Deeper node hierarchies than this are generated garbage, not buildings.
constexpr int kMaxDepth = 1024;

}  // namespace

NodeForest::NodeForest(const tinygltf::Model& model, Diagnostics& diag)
    : model_(model), diag_(diag) {
  const size_t n = model_.nodes.size();
  parent_.assign(n, -1);
  for (size_t i = 0; i < n; ++i) {
    for (int c : model_.nodes[i].children) {
      if (c < 0 || size_t(c) >= n) {
        diag_.fail(indexed("nodes", i) + ".children", doesNotExist("node", c, n, "nodes"));
      }
      if (size_t(c) == i) {
        diag_.fail(indexed("nodes", i) + ".children", "the node is its own child");
      }
      const int p = parent_[size_t(c)];
      if (p == int(i)) {
        diag_.fail(indexed("nodes", i) + ".children",
                   indexed("nodes", size_t(c)) + " is listed twice");
      }
      if (p >= 0) {
        diag_.fail(indexed("nodes", size_t(c)),
                   "is a child of both " + indexed("nodes", size_t(p)) + " and " +
                       indexed("nodes", i) + " (a glTF node hierarchy must be a tree)");
      }
      parent_[size_t(c)] = int(i);
    }
  }
  // With at most one parent each, walking up from every node either reaches a root or loops.
  std::vector<int> depth(n, -1);  // -1 unknown, -2 on the current walk
  std::vector<size_t> walk;
  for (size_t i = 0; i < n; ++i) {
    walk.clear();
    int cur = int(i);
    while (cur >= 0 && depth[size_t(cur)] == -1) {
      depth[size_t(cur)] = -2;
      walk.push_back(size_t(cur));
      cur = parent_[size_t(cur)];
    }
    if (cur >= 0 && depth[size_t(cur)] == -2) {
      diag_.fail(indexed("nodes", size_t(cur)),
                 "the node hierarchy has a cycle (the node is its own ancestor)");
    }
    int d = cur >= 0 ? depth[size_t(cur)] : -1;
    for (size_t k = walk.size(); k-- > 0;) {
      depth[walk[k]] = ++d;
      if (d > kMaxDepth) {
        diag_.fail(indexed("nodes", walk[k]),
                   "the node hierarchy is more than " + std::to_string(kMaxDepth) + " levels deep");
      }
    }
  }
}

std::vector<int> NodeForest::sceneRoots() const {
  std::vector<int> roots;
  std::string element;
  if (model_.defaultScene >= 0 || model_.defaultScene < -1) {
    if (model_.defaultScene < 0 || size_t(model_.defaultScene) >= model_.scenes.size()) {
      diag_.fail("scene",
                 doesNotExist("scene", model_.defaultScene, model_.scenes.size(), "scenes"));
    }
    roots = model_.scenes[size_t(model_.defaultScene)].nodes;
    element = indexed("scenes", size_t(model_.defaultScene)) + ".nodes";
  } else if (!model_.scenes.empty()) {
    if (model_.scenes.size() > 1) {
      diag_.warn("no default scene ('scene' is not set): using scenes[0] of " +
                 std::to_string(model_.scenes.size()));
    }
    roots = model_.scenes[0].nodes;
    element = "scenes[0].nodes";
  } else {
    for (size_t i = 0; i < model_.nodes.size(); ++i) {
      if (parent_[i] < 0) roots.push_back(int(i));
    }
    if (!roots.empty()) {
      diag_.warn("the file has no scenes: using all " + std::to_string(roots.size()) +
                 " root nodes");
    }
  }
  for (int r : roots) {
    if (r < 0 || size_t(r) >= model_.nodes.size()) {
      diag_.fail(element, doesNotExist("node", r, model_.nodes.size(), "nodes"));
    }
  }
  return roots;
}

glm::dmat4 NodeForest::localTransform(int index) const {
  const tinygltf::Node& node = model_.nodes[size_t(index)];
  const std::string element = indexed("nodes", size_t(index));
  auto check = [&](const std::vector<double>& v, size_t n, const char* name) {
    if (v.empty()) return false;
    if (v.size() != n) {
      diag_.fail(element + "." + name,
                 "expected " + std::to_string(n) + " numbers, got " + std::to_string(v.size()));
    }
    for (double x : v) {
      if (!std::isfinite(x)) diag_.fail(element + "." + name, "has a non-finite value");
    }
    return true;
  };
  if (check(node.matrix, 16, "matrix")) {
    glm::dmat4 m(1.0);
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) m[c][r] = node.matrix[size_t(c * 4 + r)];  // column-major
    }
    // glTF requires a TRS-decomposable matrix; a projective one would need a divide per vertex.
    if (std::abs(m[0][3]) > 1e-9 || std::abs(m[1][3]) > 1e-9 || std::abs(m[2][3]) > 1e-9 ||
        std::abs(m[3][3] - 1.0) > 1e-9) {
      diag_.fail(element + ".matrix", "not an affine transform (its last row must be 0 0 0 1)");
    }
    m[0][3] = m[1][3] = m[2][3] = 0.0;
    m[3][3] = 1.0;
    return m;
  }
  glm::dmat4 t(1.0), r(1.0), s(1.0);
  if (check(node.translation, 3, "translation")) {
    t[3] = glm::dvec4(node.translation[0], node.translation[1], node.translation[2], 1.0);
  }
  if (check(node.rotation, 4, "rotation")) {
    double x = node.rotation[0], y = node.rotation[1], z = node.rotation[2], w = node.rotation[3];
    const double norm = std::sqrt(x * x + y * y + z * z + w * w);
    if (!(norm > 1e-12)) diag_.fail(element + ".rotation", "is a zero quaternion");
    // Exporters round unit quaternions to float; normalising keeps the rotation a rotation.
    x /= norm, y /= norm, z /= norm, w /= norm;
    // r[column][row]
    r[0][0] = 1 - 2 * (y * y + z * z);
    r[0][1] = 2 * (x * y + z * w);
    r[0][2] = 2 * (x * z - y * w);
    r[1][0] = 2 * (x * y - z * w);
    r[1][1] = 1 - 2 * (x * x + z * z);
    r[1][2] = 2 * (y * z + x * w);
    r[2][0] = 2 * (x * z + y * w);
    r[2][1] = 2 * (y * z - x * w);
    r[2][2] = 1 - 2 * (x * x + y * y);
  }
  if (check(node.scale, 3, "scale")) {
    s[0][0] = node.scale[0];
    s[1][1] = node.scale[1];
    s[2][2] = node.scale[2];
  }
  return t * r * s;
}

void NodeForest::traverse(const std::vector<int>& roots, const Visit& visit) const {
  const size_t n = model_.nodes.size();
  std::vector<glm::dmat4> world(n);
  std::vector<char> has_world(n, 0), instanced(n, 0);
  // World transform of a listed node through its real ancestors (which the scene may not list).
  auto worldOf = [&](int node) {
    std::vector<int> chain;
    for (int c = node; c >= 0 && !has_world[size_t(c)]; c = parent_[size_t(c)]) chain.push_back(c);
    for (size_t k = chain.size(); k-- > 0;) {
      const int c = chain[k];
      const int p = parent_[size_t(c)];
      world[size_t(c)] = (p >= 0 ? world[size_t(p)] : glm::dmat4(1.0)) * localTransform(c);
      has_world[size_t(c)] = 1;
    }
  };
  std::vector<int> stack;
  for (int root : roots) {
    if (instanced[size_t(root)]) continue;
    worldOf(root);
    stack.assign(1, root);
    while (!stack.empty()) {
      const int node = stack.back();
      stack.pop_back();
      if (instanced[size_t(node)]) continue;
      instanced[size_t(node)] = 1;
      if (!has_world[size_t(node)]) {
        world[size_t(node)] = world[size_t(parent_[size_t(node)])] * localTransform(node);
        has_world[size_t(node)] = 1;
      }
      visit(node, world[size_t(node)]);
      const std::vector<int>& children = model_.nodes[size_t(node)].children;
      for (size_t k = children.size(); k-- > 0;) stack.push_back(children[k]);
    }
  }
}

}  // namespace dayflux::gltf
