#include "model/bins.h"

#include <algorithm>
#include <cmath>

namespace igacast {

int AttributeBins::binOf(double v) const {
  if (!(v >= lo && v <= hi) || count <= 0) return -1;
  if (hi == lo) return 0;
  const int b = static_cast<int>(std::floor((v - lo) / (hi - lo) * count));
  return std::clamp(b, 0, count - 1);
}

void buildBins(const CellSet& cells, int a, int count, AttributeBins& bins) {
  const auto& bounds = cells.bounds[a];
  bins.count = count;
  bins.lo = 1e300;
  bins.hi = -1e300;
  for (const auto& b : bounds) bins.lo = std::min(bins.lo, b.x), bins.hi = std::max(bins.hi, b.y);
  // Two passes (count, fill): a compact CSR layout without per-bin vectors.
  std::vector<uint32_t> n(count + 1, 0);
  for (const auto& b : bounds)
    for (int k = bins.binOf(b.x); k <= bins.binOf(b.y); ++k) ++n[k + 1];
  for (int k = 0; k < count; ++k) n[k + 1] += n[k];
  bins.begin = n;
  bins.cells.resize(n[count]);
  for (size_t c = 0; c < bounds.size(); ++c)
    for (int k = bins.binOf(bounds[c].x); k <= bins.binOf(bounds[c].y); ++k)
      bins.cells[n[k]++] = static_cast<uint32_t>(c);
}

std::vector<uint32_t> cellsContaining(const CellSet& cells, int a, const AttributeBins& bins,
                                      double v) {
  std::vector<uint32_t> out;
  const int k = bins.binOf(v);
  if (k < 0) return out;
  for (uint32_t i = bins.begin[k]; i < bins.begin[k + 1]; ++i) {
    const uint32_t c = bins.cells[i];
    if (cells.bounds[a][c].x <= v && v <= cells.bounds[a][c].y) out.push_back(c);
  }
  return out;
}

}  // namespace igacast
