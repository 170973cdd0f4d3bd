// Boxes per bucket of a spatial structure (grid cell, octree leaf): max, mean, and a
// histogram in powers of two (bucket k counts the buckets with [2^(k-1), 2^k) parallelepipeds,
// bucket 0 the empty ones), and its counters.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "accel/accel.h"

namespace igacast {

struct Occupancy {
  uint64_t buckets = 0, max = 0;
  double mean = 0;
  std::vector<uint64_t> histogram;

  void add(uint64_t parallelepipeds) {
    ++buckets;
    max = std::max(max, parallelepipeds);
    size_t k = 0;
    while ((uint64_t(1) << k) <= parallelepipeds) ++k;  // parallelepipeds in [2^(k-1), 2^k)
    if (histogram.size() <= k) histogram.resize(k + 1, 0);
    ++histogram[k];
  }
  // The mean over the buckets added, of `entries` parallelepipeds in all.
  void finish(uint64_t entries) { mean = buckets ? double(entries) / double(buckets) : 0.0; }
};

// <per>_max, <per>_mean, and <with>_0_faces, <with>_1_to_1_faces, ... per bucket,
// e.g. per = "grid_faces_per_cell", with = "grid_cells_with".
void reportOccupancy(const Occupancy& o, const std::string& per, const std::string& with,
                     FrontEndReport& report);

}  // namespace igacast
