// Front-to-back octree traversal: the traverser of the single-pass caster
// (accel/common/single_pass.h). A stack of nodes with their parallelepipeds and ray intervals;
// an inner node pushes the octants the ray crosses so that they pop in order of entry
// (octants are disjoint, so leaves come in ray order).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "accel/octree/octree_build.h"

namespace igacast {

struct OctreeTraverser {
  const Octree* tree = nullptr;

  // The ray's interval in [lo, hi], clipped to [t0, t1]; false if empty.
  static bool slabs(const glm::dvec3& o, const glm::dvec3& inv, const glm::dvec3& lo,
                    const glm::dvec3& hi, double& t0, double& t1) {
    for (int k = 0; k < 3; ++k) {
      double a = (lo[k] - o[k]) * inv[k], b = (hi[k] - o[k]) * inv[k];
      if (std::isnan(a) || std::isnan(b)) {  // d_k = 0 and o_k on a slab plane
        a = -HUGE_VAL;
        b = HUGE_VAL;
      }
      if (a > b) std::swap(a, b);
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
    }
    return t0 <= t1;
  }

  template <class Visit>
  void traverse(const glm::dvec3& o, const glm::dvec3& d, double tStart, Visit&& visit,
                uint64_t& nodes) const {
    const Octree& T = *tree;
    const glm::dvec3 inv(1.0 / d.x, 1.0 / d.y, 1.0 / d.z);
    struct Entry {
      uint32_t node;
      glm::dvec3 lo, hi;
      double t0, t1;
    };
    Entry stack[8 * 25];
    int top = 0;
    double t0 = tStart, t1 = HUGE_VAL;
    if (!slabs(o, inv, T.lo, T.hi, t0, t1)) return;
    stack[top++] = {0, T.lo, T.hi, t0, t1};
    while (top > 0) {
      const Entry e = stack[--top];
      ++nodes;
      const OctreeNode& n = T.nodes[e.node];
      if (n.leaf) {
        if (!visit(T.items.data() + n.first, n.count, e.t1)) return;
        continue;
      }
      const glm::dvec3 mid = 0.5 * (e.lo + e.hi);
      Entry child[8];
      int m = 0;
      for (int k = 0; k < 8; ++k) {
        Entry c;
        for (int a = 0; a < 3; ++a) {
          const bool upper = (k >> a) & 1;
          c.lo[a] = upper ? mid[a] : e.lo[a];
          c.hi[a] = upper ? e.hi[a] : mid[a];
        }
        c.t0 = e.t0;
        c.t1 = e.t1;
        if (!slabs(o, inv, c.lo, c.hi, c.t0, c.t1)) continue;
        c.node = n.first + k;
        // Keep the crossed octants sorted by entry, farthest first (popped last).
        int j = m++;
        for (; j > 0 &&
               (child[j - 1].t0 < c.t0 || (child[j - 1].t0 == c.t0 && child[j - 1].node < c.node));
             --j)
          child[j] = child[j - 1];
        child[j] = c;
      }
      for (int k = 0; k < m; ++k) stack[top++] = child[k];
    }
  }
};

}  // namespace igacast
