#pragma once
// The node hierarchy: checked to be a forest of bounded depth, the nodes the scene lists, and
// the order and world transform in which each reachable node is visited. glTF requires strict
// trees; accepting a node with two parents would let a small file expand exponentially, so the
// hierarchy is checked as a whole before any node is instanced.
#include <tiny_gltf.h>

#include <functional>
#include <glm/glm.hpp>
#include <vector>

#include "scene/gltf_diagnostics.h"

namespace dayflux::gltf {

class NodeForest {
 public:
  // Checks the hierarchy: children exist, each node has at most one parent, there is no cycle
  // and no more than kMaxDepth (1024) levels.
  NodeForest(const tinygltf::Model& model, Diagnostics& diag);

  // The nodes to load: those of `scene`, else of scenes[0] (with a warning when there are
  // several), else every root node (with a warning); each checked to exist.
  std::vector<int> sceneRoots() const;

  using Visit = std::function<void(int node, const glm::dmat4& world)>;
  // Calls `visit` once for each node the roots reach, depth first in the order of `children`,
  // with its full parent chain applied even where a root is not a root of the forest.
  void traverse(const std::vector<int>& roots, const Visit& visit) const;

 private:
  glm::dmat4 localTransform(int node) const;

  const tinygltf::Model& model_;
  Diagnostics& diag_;
  std::vector<int> parent_;  // by node; -1: a root
};

}  // namespace dayflux::gltf
