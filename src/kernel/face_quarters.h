// The boxes of a curved face's quarters, for the vectorised kernel's interval clip
// (findFaceHits): which faces have them (faceBulges), the boxes (faceQuarterBoxes, made
// once per model with KernelArrays::faceBoxes) and the ray's stretch inside them
// (rayQuarterBounds). The scalar reference and the GLSL twin clip by the face's box
// only, so these have no GLSL twin.
#pragma once

#include <algorithm>
#include <limits>
#include <utility>

#include "kernel/cell.h"
#include "kernel/face.h"
#include "kernel/face_miss.h"
#include "kernel/ray.h"

namespace igacast {

// The control-point boxes of face f's four quarters (quarterNets' order: bit 0 the half
// along s, bit 1 along t), each grown by the rounding of its coordinates as
// rayFaceBounds grows the face's: 4 x (lo, hi) at out[24 * ...]. A quarter's net is
// the face's halved by de Casteljau, homogeneous, so its points, divided by their
// weights, hold that quarter of the face (convex-hull property); the four boxes hold
// the face and lie in its box. Curved faces' quarters hug them more closely than the
// face's box: made once per model (KernelArrays::faceQuarterBoxes).
template <class T>
inline void faceQuarterBoxes(const CellView<T>& cell, int f, T* out) {
  const int ns = cell.degree[faceAxisS(f)], nt = cell.degree[faceAxisT(f)];
  const int count = (ns + 1) * (nt + 1);
  T net[kMaxOrder * kMaxOrder * 4];
  T quarters[4 * kMaxOrder * kMaxOrder * 4];
  for (int b = 0; b <= nt; ++b)
    for (int a = 0; a <= ns; ++a) {
      int ijk[3];
      faceControlPoint(cell.degree, f, a, b, ijk);
      const T* q = cell.ctrl + 4 * controlIndex(cell, ijk[0], ijk[1], ijk[2]);
      for (int j = 0; j < 4; ++j) net[4 * (a + b * (ns + 1)) + j] = q[j];
    }
  quarterNets<4>(net, ns, nt, quarters);
  for (int k = 0; k < 4; ++k) {
    Vec3<T> lo(std::numeric_limits<T>::max()), hi(-std::numeric_limits<T>::max());
    for (int i = 0; i < count; ++i) {
      const T* v = quarters + 4 * (count * k + i);
      const Vec3<T> x = Vec3<T>(v[0], v[1], v[2]) / v[3];
      lo = glm::min(lo, x);
      hi = glm::max(hi, x);
    }
    const T pad = T(64) * std::numeric_limits<T>::epsilon() *
                  (glm::length(hi - lo) + glm::length(glm::abs(lo) + glm::abs(hi)));
    for (int d = 0; d < 3; ++d) {
      out[6 * k + d] = lo[d] - pad;
      out[6 * k + 3 + d] = hi[d] + pad;
    }
  }
}

// Whether face f's control net bulges from the bilinear patch of its four corner points
// (cartesian) by more than `bulge` times the diagonal of the face's control-point box
// [lo, hi] (faceControlBox): some control point that far from that patch at its
// Greville parameters (a / ns, b / nt). Bilinear faces (planar parallelograms, twisted
// quads) bulge by 0 and get no quarter boxes; the tricubic generator's faces bulge by 0.2
// to 0.5 diagonals, a quadratic quarter circle's by 0.3.
template <class T>
inline Vec3<T> faceCartesianPoint(const CellView<T>& cell, int f, int a, int b) {
  int ijk[3];
  faceControlPoint(cell.degree, f, a, b, ijk);
  const T* q = cell.ctrl + 4 * controlIndex(cell, ijk[0], ijk[1], ijk[2]);
  return Vec3<T>(q[0], q[1], q[2]) / q[3];
}
template <class T>
inline bool faceBulges(const CellView<T>& cell, int f, const Vec3<T>& lo, const Vec3<T>& hi,
                       T bulge) {
  const int ns = cell.degree[faceAxisS(f)], nt = cell.degree[faceAxisT(f)];
  const Vec3<T> c00 = faceCartesianPoint(cell, f, 0, 0), c10 = faceCartesianPoint(cell, f, ns, 0),
                c01 = faceCartesianPoint(cell, f, 0, nt), c11 = faceCartesianPoint(cell, f, ns, nt);
  const Vec3<T> e = hi - lo;
  const T far2 = bulge * bulge * glm::dot(e, e);
  for (int b = 0; b <= nt; ++b)
    for (int a = 0; a <= ns; ++a) {
      const T s = ns > 0 ? T(a) / T(ns) : T(0), t = nt > 0 ? T(b) / T(nt) : T(0);
      const Vec3<T> x =
          faceCartesianPoint(cell, f, a, b) -
          ((T(1) - t) * ((T(1) - s) * c00 + s * c10) + t * ((T(1) - s) * c01 + s * c11));
      if (glm::dot(x, x) > far2 && far2 > T(0)) return true;
    }
  return false;
}

// Where the ray is inside any of face f's quarter boxes (faceQuarterBoxes, at q), grown
// by pad: [t0, t1] from the first entry to the last exit, empty (t0 > t1) if it meets
// none. Products by the direction's inverse, made once per call, and no square root: the test
// costs little where rays hit.
template <class T>
inline void rayQuarterBounds(const T* q, const Ray<T>& ray, T pad, T& t0, T& t1) {
  Vec3<T> inv(T(0));
  for (int d = 0; d < 3; ++d)
    if (ray.d[d] != T(0)) inv[d] = T(1) / ray.d[d];
  t0 = std::numeric_limits<T>::infinity();
  t1 = -t0;
  for (int k = 0; k < 4; ++k) {
    T b0 = T(0), b1 = std::numeric_limits<T>::infinity();
    for (int d = 0; d < 3; ++d) {
      const T lo = q[6 * k + d] - pad, hi = q[6 * k + 3 + d] + pad;
      if (ray.d[d] == T(0)) {
        if (ray.o[d] < lo || ray.o[d] > hi) b0 = std::numeric_limits<T>::infinity();
        continue;
      }
      T a = (lo - ray.o[d]) * inv[d], b = (hi - ray.o[d]) * inv[d];
      if (a > b) std::swap(a, b);
      b0 = std::max(b0, a);
      b1 = std::min(b1, b);
    }
    if (b0 <= b1) {
      t0 = std::min(t0, b0);
      t1 = std::max(t1, b1);
    }
  }
}

}  // namespace igacast
