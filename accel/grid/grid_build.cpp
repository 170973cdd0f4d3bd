#include "accel/grid/grid_build.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include <tbb/parallel_for.h>

#include "accel/common/parallelepipeds.h"

namespace igacast {

int autoGridResolution(const glm::dvec3& lo, const glm::dvec3& hi, size_t parallelepipeds) {
  const glm::dvec3 ext = hi - lo;
  const double longest = std::max({ext.x, ext.y, ext.z});
  if (!(longest > 0) || parallelepipeds == 0) return 1;
  // Flat models: a side of at least 1/64 of the longest keeps the volume meaningful.
  const glm::dvec3 e = glm::max(ext, glm::dvec3(longest / 64));
  const double h = std::cbrt(e.x * e.y * e.z / (kGridCellsPerBox * double(parallelepipeds)));
  return std::clamp(static_cast<int>(std::ceil(longest / h)), 1, 1024);
}

glm::ivec3 gridResolution(const glm::dvec3& lo, const glm::dvec3& hi, int longest) {
  const glm::dvec3 ext = hi - lo;
  const double side = std::max({ext.x, ext.y, ext.z}) / std::max(1, longest);
  glm::ivec3 res;
  for (int k = 0; k < 3; ++k)
    res[k] = side > 0 ? std::max(1, static_cast<int>(std::ceil(ext[k] / side - 1e-9))) : 1;
  return res;
}

void buildGrid(const std::vector<Parallelepiped>& parallelepipeds, const glm::dvec3& lo,
               const glm::dvec3& hi, int longest, double eps, Grid& g) {
  g.lo = lo;
  g.hi = hi;
  const glm::dvec3 ext = hi - lo;
  g.res = gridResolution(lo, hi, longest);
  for (int k = 0; k < 3; ++k) g.cell[k] = ext[k] > 0 ? ext[k] / g.res[k] : 1.0;
  // The range of grid cells a box's bounds touch, clamped to the grid.
  auto range = [&](const Parallelepiped& b, glm::ivec3& a, glm::ivec3& z) {
    glm::dvec3 blo, bhi;
    parallelepipedBounds(b, blo, bhi);
    for (int k = 0; k < 3; ++k) {
      a[k] = std::clamp(static_cast<int>(std::floor((blo[k] - eps - lo[k]) / g.cell[k])), 0,
                        g.res[k] - 1);
      z[k] = std::clamp(static_cast<int>(std::floor((bhi[k] + eps - lo[k]) / g.cell[k])), 0,
                        g.res[k] - 1);
    }
  };
  auto cellBox = [&](int x, int y, int z, glm::dvec3& clo, glm::dvec3& chi) {
    clo = lo + glm::dvec3(x, y, z) * g.cell;
    chi = clo + g.cell;
  };
  // Count, prefix sum, fill, then sort each cell's list (the fill order depends on
  // the threads; the lists must not).
  const size_t n = g.cellCount();
  std::vector<std::atomic<uint32_t>> count(n);
  for (auto& c : count) c.store(0, std::memory_order_relaxed);
  auto forEachCell = [&](const Parallelepiped& b, auto&& f) {
    glm::ivec3 a, z;
    range(b, a, z);
    glm::dvec3 clo, chi;
    for (int zz = a.z; zz <= z.z; ++zz)
      for (int yy = a.y; yy <= z.y; ++yy)
        for (int xx = a.x; xx <= z.x; ++xx) {
          cellBox(xx, yy, zz, clo, chi);
          if (parallelepipedOverlapsBox(b, clo, chi, eps)) f(g.index(xx, yy, zz));
        }
  };
  tbb::parallel_for(size_t(0), parallelepipeds.size(), [&](size_t i) {
    forEachCell(parallelepipeds[i],
                [&](size_t c) { count[c].fetch_add(1, std::memory_order_relaxed); });
  });
  g.begin.assign(n + 1, 0);
  for (size_t c = 0; c < n; ++c) g.begin[c + 1] = g.begin[c] + count[c].load();
  g.items.assign(g.begin[n], 0);
  std::vector<std::atomic<uint64_t>> cursor(n);
  for (size_t c = 0; c < n; ++c) cursor[c].store(g.begin[c], std::memory_order_relaxed);
  tbb::parallel_for(size_t(0), parallelepipeds.size(), [&](size_t i) {
    forEachCell(parallelepipeds[i], [&](size_t c) {
      g.items[cursor[c].fetch_add(1, std::memory_order_relaxed)] = static_cast<uint32_t>(i);
    });
  });
  tbb::parallel_for(size_t(0), n, [&](size_t c) {
    std::sort(g.items.begin() + static_cast<std::ptrdiff_t>(g.begin[c]),
              g.items.begin() + static_cast<std::ptrdiff_t>(g.begin[c + 1]));
  });
}

Occupancy gridOccupancy(const Grid& g) {
  Occupancy o;
  for (size_t c = 0; c < g.cellCount(); ++c) o.add(g.begin[c + 1] - g.begin[c]);
  o.finish(g.items.size());
  return o;
}

}  // namespace igacast
