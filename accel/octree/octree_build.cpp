#include "accel/octree/octree_build.h"

#include <algorithm>
#include <numeric>

#include <tbb/parallel_for.h>

#include "accel/common/parallelepipeds.h"

namespace igacast {

namespace {

struct Pending {
  glm::dvec3 lo, hi;
  std::vector<uint32_t> items;
  uint32_t node;  // index in Octree::nodes
};

}  // namespace

void buildOctree(const std::vector<Parallelepiped>& parallelepipeds, const glm::dvec3& lo,
                 const glm::dvec3& hi, int maxDepth, int leafSize, double eps, Octree& tree) {
  tree.lo = lo;
  tree.hi = hi;
  tree.nodes.assign(1, OctreeNode{});
  tree.items.clear();
  tree.depth = 0;
  // Level by level: the nodes of one level are split in parallel, then numbered in
  // order (so the tree does not depend on the threads).
  std::vector<Pending> level(1);
  level[0] = {lo, hi, std::vector<uint32_t>(parallelepipeds.size()), 0};
  std::iota(level[0].items.begin(), level[0].items.end(), 0u);
  for (int depth = 0; !level.empty(); ++depth) {
    std::vector<std::array<std::vector<uint32_t>, 8>> split(level.size());
    std::vector<uint8_t> isLeaf(level.size(), 1);
    tbb::parallel_for(size_t(0), level.size(), [&](size_t i) {
      const Pending& p = level[i];
      if (p.items.size() <= static_cast<size_t>(leafSize) || depth >= maxDepth) return;
      const glm::dvec3 mid = 0.5 * (p.lo + p.hi);
      size_t fewest = p.items.size();
      for (int k = 0; k < 8; ++k) {
        glm::dvec3 clo, chi;
        for (int a = 0; a < 3; ++a) {
          const bool upper = (k >> a) & 1;
          clo[a] = upper ? mid[a] : p.lo[a];
          chi[a] = upper ? p.hi[a] : mid[a];
        }
        for (uint32_t b : p.items)
          if (parallelepipedOverlapsBox(parallelepipeds[b], clo, chi, eps))
            split[i][k].push_back(b);
        fewest = std::min(fewest, split[i][k].size());
      }
      if (fewest < p.items.size())
        isLeaf[i] = 0;
      else
        for (auto& s : split[i]) std::vector<uint32_t>().swap(s);  // nothing gained
    });
    std::vector<Pending> next;
    for (size_t i = 0; i < level.size(); ++i) {
      Pending& p = level[i];
      OctreeNode& n = tree.nodes[p.node];
      if (isLeaf[i]) {
        n.leaf = true;
        n.first = static_cast<uint32_t>(tree.items.size());
        n.count = static_cast<uint32_t>(p.items.size());
        tree.items.insert(tree.items.end(), p.items.begin(), p.items.end());
        tree.depth = std::max(tree.depth, depth);
        continue;
      }
      const uint32_t first = static_cast<uint32_t>(tree.nodes.size());
      tree.nodes[p.node].leaf = false;
      tree.nodes[p.node].first = first;
      tree.nodes[p.node].count = 0;
      tree.nodes.resize(tree.nodes.size() + 8);
      const glm::dvec3 mid = 0.5 * (p.lo + p.hi);
      for (int k = 0; k < 8; ++k) {
        Pending c;
        for (int a = 0; a < 3; ++a) {
          const bool upper = (k >> a) & 1;
          c.lo[a] = upper ? mid[a] : p.lo[a];
          c.hi[a] = upper ? p.hi[a] : mid[a];
        }
        c.items = std::move(split[i][k]);
        c.node = first + k;
        next.push_back(std::move(c));
      }
    }
    level = std::move(next);
  }
}

Occupancy octreeOccupancy(const Octree& tree) {
  Occupancy o;
  for (const OctreeNode& n : tree.nodes)
    if (n.leaf) o.add(n.count);
  o.finish(tree.items.size());
  return o;
}

}  // namespace igacast
