// What the kernel reads of the preprocessed model: flat arrays, as the GPU port's
// storage buffers will hold them. The host fills the pointers (render/kernel_data).
#pragma once

#include <algorithm>
#include <cstdint>

#include "kernel/cell.h"
#include "kernel/face.h"

namespace igacast {

// A candidate interval from a front end: the ray is inside the proxy of `surface`
// between tIn and tOut; stIn/stOut are face-parameter guesses at entry and exit (of
// the surface's primary face).
struct Interval {
  uint32_t surface;
  float tIn, tOut;
  float stIn[2], stOut[2];
};

// The order in which every front end hands a ray's intervals to the kernel: by entry
// depth, ties by surface, so that the walk is deterministic whatever order the
// intervals were found in (GPU fragment lists included).
inline bool intervalBefore(const Interval& a, const Interval& b) {
  return a.tIn < b.tIn || (a.tIn == b.tIn && a.surface < b.surface);
}

// The kernel's face kinds: model/faces.h's FaceKind (the same values), and
// kKindPartialContact for an outer face partly covered by faces of another patch (a beam
// under a column's foot): outer boundary except where the ray crosses, at the same point,
// a transition without a twin of another cell (walk.h coveredContact).
inline constexpr uint8_t kKindOuter = 0, kKindInner = 1, kKindDegenerate = 2,
                         kKindPartialContact = 3;

template <class T>
struct KernelScene {
  // Cells.
  const T* ctrl;                  // homogeneous control points, 4 values per point
  const T* attr;                  // control values of the shown attribute (or nullptr)
  const uint64_t* cellOffset;     // first control point of each cell
  const int32_t* cellStride;      // 2 per cell
  const uint8_t* cellDegree;      // 3 per cell
  const T* cellSize;              // S: control-net bounding-box diagonal
  const T* attrBounds;            // 2 per cell: min, max of the attribute's control values
  const int8_t* cellOrientation;  // sign of det J inside the cell
  const T* cellLo;                // 3 per cell: bounding box of the control net
  const T* cellHi;
  // Faces (id = 6 cell + local) and surfaces (one per geometric face).
  const uint32_t* surfaceFace;  // primary face of each surface
  const uint8_t* faceKind;      // kKindOuter / kKindInner / kKindDegenerate / kKindPartialContact
  const int32_t* faceTwin;      // the same surface seen from the neighbour, or -1
  const uint8_t* twinOrientation;             // maps our face parameters to the twin's
  bool simd = false;                          // evaluate with the vectorised twin (CellView::simd)
  const T* attrW = nullptr;                   // w a per control point for it (CellView::attrW)
  const T* faceBoxes = nullptr;               // kFaceBoxValues per cell (CellView::faceBoxes)
  const int32_t* faceQuarterIndex = nullptr;  // 6 per cell (CellView::faceQuarterIndex)
  const T* faceQuarterBoxes = nullptr;        // kFaceQuarterBoxValues per face listed

  CellView<T> cell(uint32_t c) const {
    CellView<T> v;
    for (int d = 0; d < 3; ++d) v.degree[d] = cellDegree[3 * c + d];
    v.stride[0] = cellStride[2 * c];
    v.stride[1] = cellStride[2 * c + 1];
    v.ctrl = ctrl + 4 * cellOffset[c];
    v.attr = attr ? attr + cellOffset[c] : nullptr;
    v.orientation = cellOrientation ? cellOrientation[c] : 0;
    v.simd = simd;
    v.attrW = attrW ? attrW + cellOffset[c] : nullptr;
    v.faceBoxes = faceBoxes ? faceBoxes + size_t(kFaceBoxValues) * c : nullptr;
    v.faceQuarterIndex = faceQuarterIndex ? faceQuarterIndex + size_t(kFacesPerCell) * c : nullptr;
    v.faceQuarterBoxes = faceQuarterBoxes;
    return v;
  }
};

// Where the ray is inside an axis-aligned box: [t0, t1], empty if t0 > t1.
template <class T>
inline void rayBoxInterval(const Vec3<T>& o, const Vec3<T>& d, const T* lo, const T* hi, T& t0,
                           T& t1) {
  t0 = T(0);
  t1 = T(1e30);
  for (int k = 0; k < 3; ++k) {
    if (d[k] == T(0)) {
      if (o[k] < lo[k] || o[k] > hi[k]) t0 = T(1e30);
      continue;
    }
    T a = (lo[k] - o[k]) / d[k], b = (hi[k] - o[k]) / d[k];
    if (a > b) {
      const T x = a;
      a = b;
      b = x;
    }
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
}

// Face parameters of the twin face for our parameters st (FaceSet::twinOrientation).
template <class T>
inline Vec2<T> toTwinFace(uint8_t o, Vec2<T> st) {
  if (o & 1) st = Vec2<T>(st.y, st.x);
  if (o & 2) st.x = T(1) - st.x;
  if (o & 4) st.y = T(1) - st.y;
  return st;
}

}  // namespace igacast
