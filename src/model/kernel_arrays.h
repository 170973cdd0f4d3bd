// The arrays the kernel reads that the cells do not hold as they are: the float copies
// (the double kernel points into CellSet itself), and w a per control point and the
// faces' control-point boxes for the vectorised kernel (CellView::attrW, faceBoxes). They are
// derived from the cells on first use and kept with the model, so that every frame after the first
// only points into them (as the hulls, ensureHulls): on turbine_full, w a alone took 56 ms per
// frame, outside the frame's timed total, before it was kept here (the float copies were not
// measured).
//
// A model's cells do not change after preprocess(); a copy of a model starts with an
// empty cache (it may be changed), and get() is safe to call from several threads on
// one model.
#pragma once

#include <mutex>
#include <vector>

#include "model/big_array.h"

namespace igacast {

struct CellSet;

template <class T>
struct AttributeArrays {
  BigVector<T> attr;      // the control values in T (empty for double: CellSet::attr)
  std::vector<T> bounds;  // (min, max) per cell in T (empty for double: CellSet::bounds)
  std::vector<T> attrW;   // w a per control point, kAttrWPadding more; empty until asked
};

template <class T>
struct KernelArrays {
  BigVector<T> ctrl;                           // empty for double (CellSet::ctrl)
  std::vector<T> size, lo, hi;                 // per cell, lo and hi 3 values each
  std::vector<AttributeArrays<T>> attributes;  // per attribute of the cells
  // kFaceBoxValues per cell: its faces' control-point boxes in T (faceControlBox), for
  // the vectorised kernel (CellView::faceBoxes); empty until asked.
  std::vector<T> faceBoxes;
  // The boxes of the curved faces' quarters (faceQuarterBoxes, kFaceQuarterBoxValues per
  // face listed), made with faceBoxes; faceQuarterIndex: 6 per cell, the face's place in
  // them or -1 (CellView::faceQuarterIndex).
  std::vector<int32_t> faceQuarterIndex;
  std::vector<T> faceQuarterBoxes;
  bool converted = false;  // ctrl, size, lo, hi filled (float)
};

class KernelArraysCache {
 public:
  KernelArraysCache() = default;
  KernelArraysCache(const KernelArraysCache&) {}
  KernelArraysCache& operator=(const KernelArraysCache&);

  // The arrays of `cells` in T with what a frame of `attribute` (< 0: none) needs, w a
  // and the face boxes when `weighted` (the vectorised kernel's); made where missing. `ms` (if
  // given) gets the time spent making them (0 when every one was there). The reference stays valid
  // for the model's life.
  template <class T>
  const KernelArrays<T>& get(const CellSet& cells, int attribute, bool weighted,
                             double* ms = nullptr);

  // The bytes of every array made so far, of both precisions (the stats' memory).
  size_t bytes();

 private:
  std::mutex mutex_;
  KernelArrays<float> float_;
  KernelArrays<double> double_;
};

extern template const KernelArrays<float>& KernelArraysCache::get<float>(const CellSet&, int, bool,
                                                                         double*);
extern template const KernelArrays<double>& KernelArraysCache::get<double>(const CellSet&, int,
                                                                           bool, double*);

}  // namespace igacast
