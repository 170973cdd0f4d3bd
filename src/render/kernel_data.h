// The kernel's view of a preprocessed model for one attribute, in the kernel's scalar
// type: pointers into the model for double, converted copies for float.
#pragma once

#include <type_traits>
#include <vector>

#include "kernel/scene.h"
#include "model/model.h"

namespace igacast {

template <class T>
struct KernelData {
  BigVector<T> ctrl, attr;              // float copies (empty for double)
  std::vector<T> size, bounds, lo, hi;  // float copies (empty for double)
  std::vector<T> attrW;                 // w a per control point (--kernel simd)
  KernelScene<T> scene{};
};

// attribute < 0: no attribute (boundary in grey, no isosurfaces).
template <class T>
void makeKernelData(const Model& m, int attribute, KernelData<T>& out) {
  const CellSet& c = m.cells;
  KernelScene<T>& s = out.scene;
  if constexpr (std::is_same_v<T, double>) {
    s.ctrl = c.ctrl.data();
    s.attr = attribute >= 0 ? c.attr[attribute].data() : nullptr;
    s.cellSize = c.size.data();
    s.attrBounds = attribute >= 0 ? &c.bounds[attribute][0].x : nullptr;
    s.cellLo = &c.lo[0].x;
    s.cellHi = &c.hi[0].x;
  } else {
    out.ctrl.assign(c.ctrl.begin(), c.ctrl.end());
    out.size.assign(c.size.begin(), c.size.end());
    s.ctrl = out.ctrl.data();
    s.cellSize = out.size.data();
    for (size_t i = 0; i < c.count(); ++i)
      for (int k = 0; k < 3; ++k) {
        out.lo.push_back(static_cast<T>(c.lo[i][k]));
        out.hi.push_back(static_cast<T>(c.hi[i][k]));
      }
    s.cellLo = out.lo.data();
    s.cellHi = out.hi.data();
    s.attr = nullptr;
    s.attrBounds = nullptr;
    if (attribute >= 0) {
      out.attr.assign(c.attr[attribute].begin(), c.attr[attribute].end());
      out.bounds.resize(2 * c.count());
      for (size_t i = 0; i < c.count(); ++i) {
        out.bounds[2 * i] = static_cast<T>(c.bounds[attribute][i].x);
        out.bounds[2 * i + 1] = static_cast<T>(c.bounds[attribute][i].y);
      }
      s.attr = out.attr.data();
      s.attrBounds = out.bounds.data();
    }
  }
  s.cellOffset = c.offset.data();
  s.cellStride = c.stride.data()->data();
  s.cellDegree = c.degree.data()->data();
  s.cellOrientation = c.orientation.data();
  s.surfaceFace = m.faces.surfaces.data();
  s.faceKind = reinterpret_cast<const uint8_t*>(m.faces.kind.data());
  s.faceTwin = m.faces.twin.data();
  s.twinOrientation = m.faces.twinOrientation.data();
}

// The scene for the vectorised kernel (--kernel simd): its flag, and the attribute's
// control values times their weights, rounded once as the scalar kernel rounds them.
template <class T>
void useSimdKernel(const Model& m, KernelData<T>& out) {
  KernelScene<T>& s = out.scene;
  s.simd = true;
  if (!s.attr) return;
  const size_t n = m.cells.ctrl.size() / 4;
  out.attrW.resize(n + kAttrWPadding);
  weightAttribute(s.ctrl, s.attr, n, out.attrW.data());
  s.attrW = out.attrW.data();
}

}  // namespace igacast
