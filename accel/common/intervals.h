// The sort pass of the lists front end (paper 6.2): a pixel's fragments become
// intervals (front and back fragment of one hull), sorted by entry depth.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "accel/accel.h"
#include "accel/common/fragment.h"
#include "kernel/scene.h"

namespace igacast {

enum class SortMethod { Insertion = 0, Std = 1, Bubble = 2 };
inline constexpr const char* kSortMethodNames[] = {"insertion", "std", "bubble"};
SortMethod sortMethod(const std::string& name);  // throws std::invalid_argument

// Pairs fragments of one hull into an interval: the nearest front fragment and the
// farthest back one. A hull seen edge-on may give only a front fragment (interval of
// zero length at it), one cut by the near plane only a back one (the interval starts
// at tNear); a flat hull (a polygon) gives [t, t].
// `scratch` is the caller's per-thread buffer; intervals are appended to `out`.
void fragmentsToIntervals(std::vector<Fragment>& scratch, float tNear, SortMethod sort,
                          std::vector<Interval>& out);

// Sorts by entry depth, ties by surface (deterministic).
void sortIntervals(Interval* iv, size_t n, SortMethod method);

// The sort pass of one tile, for every front end that collects fragments: for each
// of `pixels` pixels (row-major in the tile) gather(p, scratch) appends its fragments
// to scratch; they become intervals in depth order, appended to `intervals`, pixel p
// owning [begin[p], begin[p + 1]) (begin is rewritten). Returns the most fragments a
// pixel had.
template <class Gather>
size_t sortTile(size_t pixels, Gather&& gather, float tNear, SortMethod sort,
                std::vector<Interval>& intervals, std::vector<uint32_t>& begin) {
  std::vector<Fragment> scratch;
  size_t most = 0;
  begin.assign(1, 0);
  for (size_t p = 0; p < pixels; ++p) {
    scratch.clear();
    gather(p, scratch);
    most = std::max(most, scratch.size());
    if (!scratch.empty()) fragmentsToIntervals(scratch, tNear, sort, intervals);
    begin.push_back(static_cast<uint32_t>(intervals.size()));
  }
  return most;
}

// The cast pass of a multi-pass front end over one tile [row0, row1) x [col0, col1):
// pixel p (row-major in the tile) has the sorted intervals [begin[p], begin[p + 1]),
// handed to the walker front to back until it is done; pixels without any stay misses.
void castTile(PixelWalker& w, int row0, int row1, int col0, int col1,
              const std::vector<uint32_t>& begin, const std::vector<Interval>& intervals);

}  // namespace igacast
