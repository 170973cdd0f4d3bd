#include "accel/common/intervals.h"

#include <algorithm>
#include <iterator>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

namespace igacast {

namespace {

bool fragmentLess(const Fragment& a, const Fragment& b) {
  return a.surface() < b.surface() || (a.surface() == b.surface() && a.t < b.t);
}

template <class T, class Less>
void insertionSort(T* v, size_t n, Less less) {
  for (size_t i = 1; i < n; ++i) {
    const T x = v[i];
    size_t j = i;
    for (; j > 0 && less(x, v[j - 1]); --j) v[j] = v[j - 1];
    v[j] = x;
  }
}

template <class T, class Less>
void bubbleSort(T* v, size_t n, Less less) {
  for (size_t end = n; end > 1; --end) {
    bool swapped = false;
    for (size_t i = 1; i < end; ++i)
      if (less(v[i], v[i - 1])) std::swap(v[i], v[i - 1]), swapped = true;
    if (!swapped) break;
  }
}

template <class T, class Less>
void sortWith(T* v, size_t n, SortMethod m, Less less) {
  switch (m) {
    case SortMethod::Insertion:
      // Insertion sort for the short lists of most pixels; std::sort past 32 entries.
      if (n <= 32)
        insertionSort(v, n, less);
      else
        std::sort(v, v + n, less);
      break;
    case SortMethod::Std:
      std::sort(v, v + n, less);
      break;
    case SortMethod::Bubble:
      bubbleSort(v, n, less);
      break;
  }
}

}  // namespace

SortMethod sortMethod(const std::string& name) {
  std::string valid;
  for (size_t i = 0; i < std::size(kSortMethodNames); ++i) {
    if (name == kSortMethodNames[i]) return static_cast<SortMethod>(i);
    valid += (i ? ", " : "") + std::string(kSortMethodNames[i]);
  }
  throw std::invalid_argument(fmt::format("unknown sort '{}' (valid: {})", name, valid));
}

void sortIntervals(Interval* iv, size_t n, SortMethod method) {
  sortWith(iv, n, method, intervalBefore);
}

void fragmentsToIntervals(std::vector<Fragment>& f, float tNear, SortMethod sort,
                          std::vector<Interval>& out) {
  const size_t first = out.size();
  sortWith(f.data(), f.size(), sort, fragmentLess);
  const float inf = std::numeric_limits<float>::infinity();
  for (size_t i = 0; i < f.size();) {
    size_t j = i;
    Interval iv{f[i].surface(), inf, -inf, {0, 0}, {0, 0}};
    for (; j < f.size() && f[j].surface() == f[i].surface(); ++j) {
      const Fragment& g = f[j];
      const bool front = g.flat() || !g.back();
      const bool back = g.flat() || g.back();
      if (front && g.t < iv.tIn) iv.tIn = g.t, iv.stIn[0] = g.s, iv.stIn[1] = g.u;
      if (back && g.t > iv.tOut) iv.tOut = g.t, iv.stOut[0] = g.s, iv.stOut[1] = g.u;
    }
    if (iv.tOut == -inf) {  // front only: seen edge-on at the silhouette
      iv.tOut = iv.tIn;
      iv.stOut[0] = iv.stIn[0], iv.stOut[1] = iv.stIn[1];
    }
    if (iv.tIn == inf) {  // back only: the front is behind the near plane
      iv.tIn = tNear;
      iv.stIn[0] = iv.stOut[0], iv.stIn[1] = iv.stOut[1];
    }
    out.push_back(iv);
    i = j;
  }
  sortIntervals(out.data() + first, out.size() - first, sort);
}

void castTile(PixelWalker& w, int row0, int row1, int col0, int col1,
              const std::vector<uint32_t>& begin, const std::vector<Interval>& intervals) {
  size_t p = 0;
  for (int r = row0; r < row1; ++r)
    for (int c = col0; c < col1; ++c, ++p) {
      const uint32_t b = begin[p], e = begin[p + 1];
      if (b == e) continue;  // no candidate: the pixel stays a miss
      w.begin(r, c);
      for (uint32_t i = b; i < e && !w.done(); ++i) {
        w.flush(intervals[i].tIn);
        w.add(intervals[i]);
      }
      w.end();
    }
}

}  // namespace igacast
