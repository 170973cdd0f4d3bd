// A rational Bezier cell as the kernel sees it: a view into flat arrays.
#pragma once

#include <cstddef>

#include "kernel/types.h"

namespace igacast {

// Neighbouring cells of a patch share their boundary control points, so the points
// live in the patch's Bezier net (the net after knot insertion) and a cell addresses
// its (p0+1)(p1+1)(p2+1) points by strides: point (i, j, k), i along the cell's local
// u, is at index i + j stride[0] + k stride[1] from its first point.
// Control points are homogeneous (w x, w y, w z, w), 4 values per index. Attribute
// control values are plain (not times w), one per index:
// a(u) = sum B_I w_I a_I / sum B_I w_I (rational with the geometry's weights).
// Local parameters are in [0,1]^3; the cell's box in its patch maps them to knots.
template <class T>
struct CellView {
  int degree[3];
  int stride[2];
  const T* ctrl;    // the cell's first control point (4 values per index)
  const T* attr;    // the cell's first value of one attribute, or nullptr
  int orientation;  // sign of det J inside the cell (+1, -1), 0 if not known
  // Evaluate with the vectorised twin (--kernel simd, kernel/simd/): the same
  // contraction with multiply-adds fused, within 1e-9 x the cell size of the scalar
  // reference in double. The GLSL twin has no such field: the GPU mirrors scalar.
  bool simd = false;
  // The attribute's control values times their weights (w a, one per index, as attr),
  // which the vectorised twin loads a row at a time; nullptr: it multiplies per point.
  const T* attrW = nullptr;
  // The control-point boxes of the cell's six faces (lo, hi: 6 values each), as
  // faceControlBox makes them, made once with the model's kernel arrays for the
  // vectorised kernel (KernelArrays::faceBoxes); nullptr: rayFaceBounds makes the box
  // (the GLSL twin has no such field, and makes it).
  const T* faceBoxes = nullptr;
  // The control-point boxes of the four quarters of its curved faces (faceQuarterBoxes,
  // 24 values each), made with faceBoxes: face f's at faceQuarterBoxes + 24
  // faceQuarterIndex[f], none where that is < 0; nullptr: findFaceHits clips the
  // candidate interval by the face's box only (the scalar reference and the GLSL twin).
  const int32_t* faceQuarterIndex = nullptr;
  const T* faceQuarterBoxes = nullptr;
};

// Values of CellView::faceBoxes per cell.
inline constexpr int kFaceBoxValues = 36;
// Values of CellView::faceQuarterBoxes per face that has them: 4 boxes (lo, hi).
inline constexpr int kFaceQuarterBoxValues = 4 * 6;
// The faces that have them: those whose control net bulges from the bilinear patch of
// its corners by more than this much of the face's box diagonal (faceBulges). Flatter
// faces' quarter boxes hardly shorten a ray's interval, and kept for every face they
// took 813 MB on turbine_full (705,600 cells; its control points 196 MB).
inline constexpr double kQuarterBoxBulge = 0.05;

// The vectorised twin loads 4 of a row's attrW values from the row's first, so an
// attrW array holds this many (zero) values past its last control point's.
inline constexpr int kAttrWPadding = 3;

// attrW of control points [i0, i1): out[i] = w_i a_i, rounded once as the scalar
// kernel rounds the product.
template <class T>
inline void weightAttributeRange(const T* ctrl, const T* attr, size_t i0, size_t i1, T* out) {
  for (size_t i = i0; i < i1; ++i) out[i] = ctrl[4 * i + 3] * attr[i];
}

// The kAttrWPadding zeros past the last of n control points' attrW values.
template <class T>
inline void padAttrW(size_t n, T* out) {
  for (int i = 0; i < kAttrWPadding; ++i) out[n + i] = T(0);
}

// attrW of n control points, then its padding (out holds n + kAttrWPadding values).
template <class T>
inline void weightAttribute(const T* ctrl, const T* attr, size_t n, T* out) {
  weightAttributeRange(ctrl, attr, size_t(0), n, out);
  padAttrW(n, out);
}

template <class T>
inline int controlIndex(const CellView<T>& c, int i, int j, int k) {
  return i + j * c.stride[0] + k * c.stride[1];
}

}  // namespace igacast
