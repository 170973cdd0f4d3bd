// The kernel's view of a preprocessed model for one attribute, in the kernel's scalar
// type: pointers into the model, its cells for double, its kept float copies for float.
#pragma once

#include <type_traits>

#include "kernel/scene.h"
#include "model/model.h"

namespace igacast {

template <class T>
struct KernelData {
  KernelScene<T> scene{};
  double arraysMs = 0.0;  // time spent making the model's kernel arrays (0 once made)
};

// attribute < 0: no attribute (boundary in grey, no isosurfaces). The double kernel
// reads the cells' arrays, the float one the model's float copies (Model::kernelArrays,
// made on the first frame that needs them).
template <class T>
void makeKernelData(const Model& m, int attribute, KernelData<T>& out) {
  const CellSet& c = m.cells;
  KernelScene<T>& s = out.scene;
  const KernelArrays<T>& k = m.kernelArrays.get<T>(c, attribute, false, &out.arraysMs);
  if constexpr (std::is_same_v<T, double>) {
    s.ctrl = c.ctrl.data();
    s.attr = attribute >= 0 ? c.attr[attribute].data() : nullptr;
    s.cellSize = c.size.data();
    s.attrBounds = attribute >= 0 ? &c.bounds[attribute][0].x : nullptr;
    s.cellLo = &c.lo[0].x;
    s.cellHi = &c.hi[0].x;
  } else {
    s.ctrl = k.ctrl.data();
    s.cellSize = k.size.data();
    s.cellLo = k.lo.data();
    s.cellHi = k.hi.data();
    s.attr = attribute >= 0 ? k.attributes[attribute].attr.data() : nullptr;
    s.attrBounds = attribute >= 0 ? k.attributes[attribute].bounds.data() : nullptr;
  }
  s.cellOffset = c.offset.data();
  s.cellStride = c.stride.data()->data();
  s.cellDegree = c.degree.data()->data();
  s.cellOrientation = c.orientation.data();
  s.surfaceFace = m.faces.surfaces.data();
  s.faceKind = m.faces.kernelKind.data();
  s.faceTwin = m.faces.twin.data();
  s.twinOrientation = m.faces.twinOrientation.data();
}

// The scene for the vectorised kernel (--kernel simd): its flag, the attribute's
// control values times their weights, rounded once as the scalar kernel rounds them,
// and the faces' control-point boxes and their quarters' (the model's, made on first
// use).
template <class T>
void useSimdKernel(const Model& m, int attribute, KernelData<T>& out) {
  KernelScene<T>& s = out.scene;
  s.simd = true;
  double ms = 0.0;
  const KernelArrays<T>& k = m.kernelArrays.get<T>(m.cells, attribute, true, &ms);
  s.faceBoxes = k.faceBoxes.data();
  s.faceQuarterIndex = k.faceQuarterIndex.data();
  s.faceQuarterBoxes = k.faceQuarterBoxes.data();
  if (attribute >= 0) s.attrW = k.attributes[attribute].attrW.data();
  out.arraysMs += ms;
}

}  // namespace igacast
