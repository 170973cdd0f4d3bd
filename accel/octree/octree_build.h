// The octree of the octree front end: the same parallelepipeds as the grid's, in an
// octree over the model's bounding box. A node is split into its eight octants while
// it holds more than `leafSize` parallelepipeds, is above `maxDepth`, and splitting helps (some
// octant holds fewer parallelepipeds than the node); a box goes to every octant it overlaps (an
// exact separating-axis test). The builder sees only parallelepipeds.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "accel/common/occupancy.h"
#include "model/proxies.h"

namespace igacast {

struct OctreeNode {
  // Inner node: its eight children are nodes[first .. first + 7], octant k at first +
  // k (bit 0: upper half in x, bit 1: in y, bit 2: in z). Leaf: items[first .. first +
  // count).
  uint32_t first = 0;
  uint32_t count = 0;
  bool leaf = true;
};

struct Octree {
  glm::dvec3 lo{0.0}, hi{0.0};    // the root's box
  std::vector<OctreeNode> nodes;  // nodes[0] is the root
  std::vector<uint32_t> items;    // box indices, ascending within a leaf
  int depth = 0;                  // of the deepest leaf

  size_t bytes() const {
    return nodes.size() * sizeof(OctreeNode) + items.size() * sizeof(uint32_t);
  }
};

void buildOctree(const std::vector<Parallelepiped>& parallelepipeds, const glm::dvec3& lo,
                 const glm::dvec3& hi, int maxDepth, int leafSize, double eps, Octree& tree);

// Boxes per leaf (accel/common/occupancy.h; buckets = leaves).
Occupancy octreeOccupancy(const Octree& tree);

}  // namespace igacast
