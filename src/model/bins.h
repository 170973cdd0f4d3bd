// Attribute bins (paper 6.1.1): the model's attribute range cut into equal subranges,
// each listing the cells whose attribute bounds overlap it, so that a render finds
// the cells that may hold an isovalue without scanning all of them.
#pragma once

#include <cstdint>
#include <vector>

#include "model/cells.h"

namespace igacast {

struct AttributeBins {
  double lo = 0.0, hi = 0.0;
  int count = 0;
  std::vector<uint32_t> begin;  // count + 1 offsets into cells
  std::vector<uint32_t> cells;

  int binOf(double v) const;  // -1 outside [lo, hi]
};

void buildBins(const CellSet& cells, int attribute, int count, AttributeBins& bins);

// Cells whose bounds hold v exactly (the bin narrows the search, the bounds decide).
std::vector<uint32_t> cellsContaining(const CellSet& cells, int attribute,
                                      const AttributeBins& bins, double v);

}  // namespace igacast
