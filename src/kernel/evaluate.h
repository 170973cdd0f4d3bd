// Point evaluation of a rational Bezier cell (paper section 4 and eq. 13):
// position, Jacobian, and optionally one attribute with its parameter gradient.
//
// The control net is contracted one direction at a time (u, then v, then w), which
// costs O(n^3) multiply-adds for degree n, like the paper's trivariate Horner scheme.
// Free functions over plain structs, no allocation; evaluate.glsl mirrors them.
#pragma once

#include "kernel/bernstein.h"
#include "kernel/cell.h"
#include "kernel/face.h"

namespace igacast {

template <class T>
struct CellPoint {
  Vec3<T> x;  // world point C(u)
  Mat3<T> J;  // J[c] = d C / d u_c (column c), eq. (13)
  T w;        // rational weight sum at u (> 0 for valid cells)
};

template <class T>
struct CellSample {
  Vec3<T> x;
  Mat3<T> J;
  T w;
  T a;         // attribute value Psi(u)
  Vec3<T> da;  // d Psi / d u_c, eq. (12)
};

// A point of face f (face.h) and its two tangents: the cell's net restricted to the
// face's (n_s+1)(n_t+1) control points and contracted in s, then t, so O(n^2) instead
// of the O(n^3) of evaluateCell at faceToCell(f, st). The Bernstein values of the fixed
// parameter (0 or 1) are exact unit vectors, so both give bit-identical results.
template <class T>
struct FacePoint {
  Vec3<T> x;   // C(s, t)
  Vec3<T> Cs;  // d C / d s
  Vec3<T> Ct;  // d C / d t
  T w;
};

namespace detail {

// Homogeneous sums H = sum B w P (4 comps) and A = sum B w a with their three
// parameter derivatives. withAttr selects whether the attribute is accumulated.
// N0..N2 >= 0 fix the degrees at compile time (fully unrolled loops for the common
// tri-quadratic and tri-cubic cells, same operations in the same order), -1 reads them
// from the cell.
template <class T, bool withAttr, int N0, int N1, int N2>
inline void contractCellN(const CellView<T>& cell, const Vec3<T>& uvw, Vec4<T> H[4], T A[4]) {
  const int n0 = N0 >= 0 ? N0 : cell.degree[0];
  const int n1 = N1 >= 0 ? N1 : cell.degree[1];
  const int n2 = N2 >= 0 ? N2 : cell.degree[2];
  T bu[kMaxOrder], du[kMaxOrder], bv[kMaxOrder], dv[kMaxOrder], bw[kMaxOrder], dw[kMaxOrder];
  bernsteinBasis(n0, uvw.x, bu, du);
  bernsteinBasis(n1, uvw.y, bv, dv);
  bernsteinBasis(n2, uvw.z, bw, dw);
  for (int q = 0; q < 4; ++q) {
    H[q] = Vec4<T>(T(0));
    A[q] = T(0);
  }
  const T* P = cell.ctrl;
  const T* a = cell.attr;
  for (int k = 0; k <= n2; ++k) {
    Vec4<T> hk(T(0)), huk(T(0)), hvk(T(0));
    T ak = T(0), auk = T(0), avk = T(0);
    for (int j = 0; j <= n1; ++j) {
      Vec4<T> hj(T(0)), huj(T(0));
      T aj = T(0), auj = T(0);
      const int row = j * cell.stride[0] + k * cell.stride[1];
      for (int i = 0; i <= n0; ++i) {
        const int idx = row + i;
        const Vec4<T> p(P[4 * idx], P[4 * idx + 1], P[4 * idx + 2], P[4 * idx + 3]);
        hj += bu[i] * p;
        huj += du[i] * p;
        if constexpr (withAttr) {
          const T wa = p.w * a[idx];
          aj += bu[i] * wa;
          auj += du[i] * wa;
        }
      }
      hk += bv[j] * hj;
      huk += bv[j] * huj;
      hvk += dv[j] * hj;
      if constexpr (withAttr) {
        ak += bv[j] * aj;
        auk += bv[j] * auj;
        avk += dv[j] * aj;
      }
    }
    H[0] += bw[k] * hk;
    H[1] += bw[k] * huk;
    H[2] += bw[k] * hvk;
    H[3] += dw[k] * hk;
    if constexpr (withAttr) {
      A[0] += bw[k] * ak;
      A[1] += bw[k] * auk;
      A[2] += bw[k] * avk;
      A[3] += dw[k] * ak;
    }
  }
}

template <class T, bool withAttr>
inline void contractCell(const CellView<T>& cell, const Vec3<T>& uvw, Vec4<T> H[4], T A[4]) {
  const int* n = cell.degree;
  if (n[0] == 2 && n[1] == 2 && n[2] == 2)
    contractCellN<T, withAttr, 2, 2, 2>(cell, uvw, H, A);
  else if (n[0] == 3 && n[1] == 3 && n[2] == 3)
    contractCellN<T, withAttr, 3, 3, 3>(cell, uvw, H, A);
  else
    contractCellN<T, withAttr, -1, -1, -1>(cell, uvw, H, A);
}

// The face's net contracted in s, then t (see evaluateFace); degrees as above.
template <class T, int NA, int NB>
inline void contractFace(const CellView<T>& cell, int f, const Vec2<T>& st, Vec4<T>& h, Vec4<T>& hs,
                         Vec4<T>& ht) {
  const int a = faceAxisS(f), b = faceAxisT(f), d = faceDirection(f);
  const int na = NA >= 0 ? NA : cell.degree[a];
  const int nb = NB >= 0 ? NB : cell.degree[b];
  T bs[kMaxOrder], ds[kMaxOrder], bt[kMaxOrder], dt[kMaxOrder];
  bernsteinBasis(na, st.x, bs, ds);
  bernsteinBasis(nb, st.y, bt, dt);
  // Index strides of the net along the cell's three local directions.
  const int strides[3] = {1, cell.stride[0], cell.stride[1]};
  const int sa = strides[a], sb = strides[b];
  const T* P = cell.ctrl + 4 * (faceSide(f) * cell.degree[d] * strides[d]);
  h = hs = ht = Vec4<T>(T(0));
  for (int j = 0; j <= nb; ++j) {
    Vec4<T> hj(T(0)), hsj(T(0));
    for (int i = 0; i <= na; ++i) {
      const T* q = P + 4 * (i * sa + j * sb);
      const Vec4<T> p(q[0], q[1], q[2], q[3]);
      hj += bs[i] * p;
      hsj += ds[i] * p;
    }
    h += bt[j] * hj;
    hs += bt[j] * hsj;
    ht += dt[j] * hj;
  }
}

// The quotient rule d(h/w) = (dh - x dw) / w on the homogeneous sums: shared by the
// scalar reference and its vectorised twin (kernel/simd/), which differ only in how
// they contract the net.
template <class T>
inline CellPoint<T> cellPointFrom(const Vec4<T> H[4]) {
  CellPoint<T> r;
  r.w = H[0].w;
  const T inv = T(1) / r.w;
  r.x = Vec3<T>(H[0]) * inv;
  for (int c = 0; c < 3; ++c) r.J[c] = (Vec3<T>(H[c + 1]) - r.x * H[c + 1].w) * inv;
  return r;
}

template <class T>
inline CellSample<T> cellSampleFrom(const Vec4<T> H[4], const T A[4]) {
  CellSample<T> r;
  r.w = H[0].w;
  const T inv = T(1) / r.w;
  r.x = Vec3<T>(H[0]) * inv;
  r.a = A[0] * inv;
  for (int c = 0; c < 3; ++c) {
    r.J[c] = (Vec3<T>(H[c + 1]) - r.x * H[c + 1].w) * inv;
    r.da[c] = (A[c + 1] - r.a * H[c + 1].w) * inv;
  }
  return r;
}

template <class T>
inline FacePoint<T> facePointFrom(const Vec4<T>& h, const Vec4<T>& hs, const Vec4<T>& ht) {
  FacePoint<T> r;
  r.w = h.w;
  const T inv = T(1) / r.w;
  r.x = Vec3<T>(h) * inv;
  r.Cs = (Vec3<T>(hs) - r.x * hs.w) * inv;
  r.Ct = (Vec3<T>(ht) - r.x * ht.w) * inv;
  return r;
}

}  // namespace detail

// The vectorised twins (kernel/simd/evaluate_simd.cpp, chosen at run time for the CPU
// by Highway's dynamic dispatch): reached where cell.simd is set.
namespace simd {
CellPoint<float> evaluateCell(const CellView<float>& cell, const Vec3<float>& uvw);
CellPoint<double> evaluateCell(const CellView<double>& cell, const Vec3<double>& uvw);
CellSample<float> evaluateCellWithAttribute(const CellView<float>& cell, const Vec3<float>& uvw);
CellSample<double> evaluateCellWithAttribute(const CellView<double>& cell, const Vec3<double>& uvw);
FacePoint<float> evaluateFace(const CellView<float>& cell, int f, const Vec2<float>& st);
FacePoint<double> evaluateFace(const CellView<double>& cell, int f, const Vec2<double>& st);
}  // namespace simd

// Position and Jacobian at local parameters uvw in [0,1]^3 (extrapolates outside).
template <class T>
inline CellPoint<T> evaluateCell(const CellView<T>& cell, const Vec3<T>& uvw) {
  if (cell.simd) return simd::evaluateCell(cell, uvw);
  Vec4<T> H[4];
  T A[4];
  detail::contractCell<T, false>(cell, uvw, H, A);
  return detail::cellPointFrom(H);
}

// Position, Jacobian, attribute value and its parameter gradient (cell.attr set).
template <class T>
inline CellSample<T> evaluateCellWithAttribute(const CellView<T>& cell, const Vec3<T>& uvw) {
  if (cell.simd) return simd::evaluateCellWithAttribute(cell, uvw);
  Vec4<T> H[4];
  T A[4];
  detail::contractCell<T, true>(cell, uvw, H, A);
  return detail::cellSampleFrom(H, A);
}

template <class T>
inline FacePoint<T> evaluateFace(const CellView<T>& cell, int f, const Vec2<T>& st) {
  if (cell.simd) return simd::evaluateFace(cell, f, st);
  const int na = cell.degree[faceAxisS(f)], nb = cell.degree[faceAxisT(f)];
  Vec4<T> h, hs, ht;
  if (na == 2 && nb == 2)
    detail::contractFace<T, 2, 2>(cell, f, st, h, hs, ht);
  else if (na == 3 && nb == 3)
    detail::contractFace<T, 3, 3>(cell, f, st, h, hs, ht);
  else
    detail::contractFace<T, -1, -1>(cell, f, st, h, hs, ht);
  return detail::facePointFrom(h, hs, ht);
}

}  // namespace igacast
