#include "model/kernel_arrays.h"

#include <algorithm>
#include <chrono>
#include <type_traits>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "kernel/cell.h"
#include "kernel/face_hits.h"
#include "model/cells.h"

namespace igacast {

namespace {

// A loop of get() on every core, run while get() holds mutex_: isolated, so that a
// thread waiting in it takes no task from outside it (a task that could call get() and
// wait on the mutex that thread holds).
template <class F>
void parallelFor(size_t n, const F& f) {
  tbb::this_task_arena::isolate([&] { tbb::parallel_for(size_t(0), n, f); });
}

}  // namespace

KernelArraysCache& KernelArraysCache::operator=(const KernelArraysCache&) {
  std::lock_guard<std::mutex> lock(mutex_);
  float_ = {};
  double_ = {};
  return *this;
}

namespace {
template <class T>
size_t arrayBytes(const KernelArrays<T>& k) {
  size_t n = k.ctrl.size() + k.size.size() + k.lo.size() + k.hi.size() + k.faceBoxes.size() +
             k.faceQuarterBoxes.size() + k.faceQuarterIndex.size() * sizeof(int32_t) / sizeof(T);
  for (const AttributeArrays<T>& a : k.attributes)
    n += a.attr.size() + a.bounds.size() + a.attrW.size();
  return n * sizeof(T);
}
}  // namespace

size_t KernelArraysCache::bytes() {
  std::lock_guard<std::mutex> lock(mutex_);
  return arrayBytes(float_) + arrayBytes(double_);
}

template <class T>
const KernelArrays<T>& KernelArraysCache::get(const CellSet& c, int attribute, bool weighted,
                                              double* ms) {
  const auto t0 = std::chrono::steady_clock::now();
  std::lock_guard<std::mutex> lock(mutex_);
  KernelArrays<T>* arrays;
  if constexpr (std::is_same_v<T, float>)
    arrays = &float_;
  else
    arrays = &double_;
  KernelArrays<T>& k = *arrays;
  if (k.attributes.size() != c.attr.size()) k.attributes.resize(c.attr.size());
  constexpr bool kCopy = !std::is_same_v<T, double>;
  if (kCopy && !k.converted) {
    k.ctrl.assign(c.ctrl.begin(), c.ctrl.end());
    k.size.assign(c.size.begin(), c.size.end());
    k.lo.resize(3 * c.count());
    k.hi.resize(3 * c.count());
    parallelFor(c.count(), [&](size_t i) {
      for (int d = 0; d < 3; ++d) {
        k.lo[3 * i + d] = static_cast<T>(c.lo[i][d]);
        k.hi[3 * i + d] = static_cast<T>(c.hi[i][d]);
      }
    });
    k.converted = true;
  }
  if (weighted && k.faceBoxes.empty()) {
    const T* ctrl;
    if constexpr (kCopy)
      ctrl = k.ctrl.data();
    else
      ctrl = c.ctrl.data();
    k.faceBoxes.resize(size_t(kFaceBoxValues) * c.count());
    k.faceQuarterIndex.resize(size_t(kFacesPerCell) * c.count());
    // Per cell on every core (each box its own, so the same bits in any order): with the
    // loops below, turbine_full's kernel_arrays_ms 247-260 -> 183-195 ms on 2 cores.
    parallelFor(c.count(), [&](size_t i) {
      const CellView<T> v = c.viewIn(ctrl, i);
      for (int f = 0; f < kFacesPerCell; ++f) {
        Vec3<T> lo, hi;
        faceControlBox(v, f, lo, hi);
        T* b = &k.faceBoxes[size_t(kFaceBoxValues) * i + 6 * f];
        for (int d = 0; d < 3; ++d) b[d] = lo[d], b[3 + d] = hi[d];
        k.faceQuarterIndex[size_t(kFacesPerCell) * i + f] =
            faceBulges(v, f, lo, hi, T(kQuarterBoxBulge)) ? 1 : -1;
      }
    });
    // The curved faces' places in order, then their quarters' boxes.
    int32_t listed = 0;
    for (int32_t& x : k.faceQuarterIndex) x = x > 0 ? listed++ : -1;
    k.faceQuarterBoxes.resize(size_t(kFaceQuarterBoxValues) * listed);
    parallelFor(c.count(), [&](size_t i) {
      const CellView<T> v = c.viewIn(ctrl, i);
      for (int f = 0; f < kFacesPerCell; ++f) {
        const int32_t x = k.faceQuarterIndex[size_t(kFacesPerCell) * i + f];
        if (x >= 0) faceQuarterBoxes(v, f, &k.faceQuarterBoxes[size_t(kFaceQuarterBoxValues) * x]);
      }
    });
  }
  if (attribute >= 0) {
    AttributeArrays<T>& a = k.attributes[attribute];
    const BigVector<double>& values = c.attr[attribute];
    if (kCopy && a.attr.empty() && !values.empty()) {
      a.attr.assign(values.begin(), values.end());
      a.bounds.resize(2 * c.count());
      parallelFor(c.count(), [&](size_t i) {
        a.bounds[2 * i] = static_cast<T>(c.bounds[attribute][i].x);
        a.bounds[2 * i + 1] = static_cast<T>(c.bounds[attribute][i].y);
      });
    }
    if (weighted && a.attrW.empty()) {
      const T* ctrl;
      const T* attr;
      if constexpr (kCopy) {
        ctrl = k.ctrl.data();
        attr = a.attr.data();
      } else {
        ctrl = c.ctrl.data();
        attr = values.data();
      }
      const size_t n = c.pointCount();
      a.attrW.resize(n + kAttrWPadding);
      // weightAttribute in blocks on every core: the same values.
      constexpr size_t kBlock = size_t(1) << 16;
      T* out = a.attrW.data();
      parallelFor((n + kBlock - 1) / kBlock, [&](size_t b) {
        weightAttributeRange(ctrl, attr, b * kBlock, std::min(n, (b + 1) * kBlock), out);
      });
      padAttrW(n, out);
    }
  }
  if (ms)
    *ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return k;
}

template const KernelArrays<float>& KernelArraysCache::get<float>(const CellSet&, int, bool,
                                                                  double*);
template const KernelArrays<double>& KernelArraysCache::get<double>(const CellSet&, int, bool,
                                                                    double*);

}  // namespace igacast
