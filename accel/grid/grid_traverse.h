// 3D-DDA through the grid (Amanatides and Woo 1987), front to back: the traverser of
// the single-pass caster (accel/common/single_pass.h).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "accel/grid/grid_build.h"

namespace igacast {

struct GridTraverser {
  const Grid* grid = nullptr;

  template <class Visit>
  void traverse(const glm::dvec3& o, const glm::dvec3& d, double tStart, Visit&& visit,
                uint64_t& nodes) const {
    const Grid& g = *grid;
    // The ray's interval in the grid's bounds.
    double t0 = tStart, t1 = HUGE_VAL;
    for (int k = 0; k < 3; ++k) {
      if (d[k] == 0.0) {
        if (o[k] < g.lo[k] || o[k] > g.hi[k]) return;
        continue;
      }
      double a = (g.lo[k] - o[k]) / d[k], b = (g.hi[k] - o[k]) / d[k];
      if (a > b) std::swap(a, b);
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
    }
    if (!(t0 <= t1)) return;
    const glm::dvec3 p = o + t0 * d;
    glm::ivec3 cell, step;
    glm::dvec3 tMax, tDelta;
    for (int k = 0; k < 3; ++k) {
      cell[k] =
          std::clamp(static_cast<int>(std::floor((p[k] - g.lo[k]) / g.cell[k])), 0, g.res[k] - 1);
      if (d[k] > 0) {
        step[k] = 1;
        tMax[k] = (g.lo[k] + (cell[k] + 1) * g.cell[k] - o[k]) / d[k];
        tDelta[k] = g.cell[k] / d[k];
      } else if (d[k] < 0) {
        step[k] = -1;
        tMax[k] = (g.lo[k] + cell[k] * g.cell[k] - o[k]) / d[k];
        tDelta[k] = -g.cell[k] / d[k];
      } else {
        step[k] = 0;
        tMax[k] = HUGE_VAL;
        tDelta[k] = HUGE_VAL;
      }
    }
    for (;;) {
      ++nodes;
      const int axis = tMax.x < tMax.y ? (tMax.x < tMax.z ? 0 : 2) : (tMax.y < tMax.z ? 1 : 2);
      const double tExit = std::min(tMax[axis], t1);
      const size_t c = g.index(cell.x, cell.y, cell.z);
      const uint64_t b = g.begin[c], e = g.begin[c + 1];
      if (!visit(g.items.data() + b, static_cast<uint32_t>(e - b), tExit)) return;
      if (tMax[axis] >= t1) return;
      cell[axis] += step[axis];
      if (cell[axis] < 0 || cell[axis] >= g.res[axis]) return;
      tMax[axis] += tDelta[axis];
    }
  }
};

}  // namespace igacast
